"""Image -> board placement (eqs. 4.2, 4.4-4.5), aspect ratio kept by default."""

from __future__ import annotations

import numpy as np
import pytest

from app.calibration import board_rect_from_corners, image_to_board, image_to_board_matrix

BOARD = (0.21, 0.10, 0.32, 0.15)  # the span of Table 4.3.1's board points, metres


def pairwise(p: np.ndarray) -> np.ndarray:
    return np.linalg.norm(p[:, None, :] - p[None, :, :], axis=-1)


def test_keep_aspect_is_a_similarity_centred_in_the_rectangle():
    rng = np.random.default_rng(0)
    px = rng.uniform(0, [640, 480], (30, 2))
    image = (0, 0, 640, 480)
    out = image_to_board(px, BOARD, image_rect=image, z=0.01)
    d_img, d_board = pairwise(px), pairwise(out[:, :2])
    mask = d_img > 0
    ratio = d_board[mask] / d_img[mask]
    assert np.ptp(ratio) < 1e-12  # one scale: no distortion
    corners = image_to_board(np.array([[0, 0], [640, 480]]), BOARD, image_rect=image)
    # 640 x 480 (4:3) in 11 x 5 cm: height-limited, width 6.67 cm centred on x = 0.265
    assert corners[:, 1].min() == pytest.approx(0.10) and corners[:, 1].max() == pytest.approx(0.15)
    assert corners[:, 0].mean() == pytest.approx(0.265)
    assert np.ptp(corners[:, 0]) == pytest.approx(0.05 * 640 / 480)
    assert np.all(out[:, 2] == 0.01)


def test_flip_puts_the_image_top_at_the_board_far_edge():
    top, bottom = np.array([[320, 0]]), np.array([[320, 480]])
    image = (0, 0, 640, 480)
    assert image_to_board(top, BOARD, image_rect=image)[0, 1] == pytest.approx(0.15)
    assert image_to_board(bottom, BOARD, image_rect=image)[0, 1] == pytest.approx(0.10)
    assert image_to_board(top, BOARD, image_rect=image, flip_y=False)[0, 1] == pytest.approx(0.10)


def test_independent_scaling_reproduces_eqs_4_4_and_4_5():
    rng = np.random.default_rng(1)
    px = rng.uniform(0, [640, 480], (20, 2))
    image = (10.0, 20.0, 600.0, 470.0)
    out = image_to_board(px, BOARD, image_rect=image, keep_aspect=False, flip_y=False)
    bx = BOARD[0] + (px[:, 0] - image[0]) / (image[2] - image[0]) * (BOARD[2] - BOARD[0])  # eq. 4.4
    by = BOARD[1] + (px[:, 1] - image[1]) / (image[3] - image[1]) * (BOARD[3] - BOARD[1])  # eq. 4.5
    assert np.allclose(out[:, 0], bx) and np.allclose(out[:, 1], by)


def test_matrix_is_t1_of_eq_4_2():
    t1 = image_to_board_matrix((0, 0, 100, 50), BOARD, z=0.02)
    assert t1.shape == (3, 3) and t1[2].tolist() == [0.0, 0.0, 0.02]
    px = np.array([[10.0, 5.0], [90.0, 45.0]])
    expected = image_to_board(px, BOARD, image_rect=(0, 0, 100, 50), z=0.02)
    assert np.allclose(np.column_stack([px, np.ones(2)]) @ t1.T, expected)


def test_default_image_rect_is_the_points_bounding_box():
    px = np.array([[100.0, 100.0], [300.0, 100.0], [300.0, 200.0]])
    out = image_to_board(px, BOARD)
    assert out[:, 0].min() >= BOARD[0] - 1e-15 and out[:, 0].max() <= BOARD[2] + 1e-15
    # a 200 x 100 px (2:1) box in 11 x 5 cm (2.2:1) is height-limited: 10 x 5 cm, centred
    assert np.ptp(out[:, 1]) == pytest.approx(BOARD[3] - BOARD[1])
    assert np.ptp(out[:, 0]) == pytest.approx(0.10)
    assert out[:, 0].min() == pytest.approx(0.215)


def test_a_straight_line_keeps_its_length_ratio_and_centres_vertically():
    px = np.array([[0.0, 7.0], [50.0, 7.0], [100.0, 7.0]])
    out = image_to_board(px, BOARD)
    assert np.allclose(out[:, 1], 0.125)
    assert np.allclose(out[:, 0], [0.21, 0.265, 0.32])
    with pytest.raises(ValueError, match="non-zero width and height"):
        image_to_board(px, BOARD, keep_aspect=False)


def test_bad_inputs_rejected():
    with pytest.raises(ValueError, match="zero width and height"):
        image_to_board(np.array([[5.0, 5.0]]), BOARD)
    with pytest.raises(ValueError, match="NaN"):
        image_to_board(np.array([[np.nan, 5.0], [1.0, 2.0]]), BOARD)
    with pytest.raises(ValueError, match=r"\(N, 2\)"):
        image_to_board(np.zeros((3, 3)), BOARD)
    with pytest.raises(ValueError, match="max < min"):
        image_to_board(np.zeros((2, 2)) + [[0, 0], [1, 1]], (0.3, 0.1, 0.2, 0.15))


def test_board_rectangle_from_measured_corners():
    corners = np.array([[0.20, 0.10], [0.33, 0.09], [0.31, 0.16], [0.22, 0.15]])
    assert board_rect_from_corners(corners) == pytest.approx((0.20, 0.09, 0.33, 0.16))
    inner = board_rect_from_corners(corners, inscribed=True)
    assert inner == pytest.approx((0.22, 0.10, 0.31, 0.15))
    # a dart (reflex corner at (5, 1)): the inner rectangle x = 5, y in [0, 1] leaves the region
    dart = np.array([[0.0, 0.0], [10.0, 0.0], [5.0, 1.0], [5.0, 10.0]])
    with pytest.raises(ValueError, match="inscribed"):
        board_rect_from_corners(dart, inscribed=True)
