"""Board placement: the largest drawing the numeric IK reaches everywhere."""

import numpy as np
import pytest

from app.kinematics import DEFAULT_BOARD, Board, place_drawing, reachable_region, solve_ik
from app.kinematics.placement import BODY_CLEARANCE


def _grid(pl, n=25):
    u = np.linspace(pl.drawing_min[0], pl.drawing_min[0] + pl.extent[0], n)
    v = np.linspace(pl.drawing_min[1], pl.drawing_min[1] + pl.extent[1], n)
    U, V = np.meshgrid(u, v)
    return np.column_stack([U.ravel(), V.ravel()])


def test_board_frames():
    table = Board.table(0.02)
    np.testing.assert_allclose(table.normal, [0, 0, 1])
    np.testing.assert_allclose(table.to_torso([[0.01, 0.15]]), [[0.15, -0.01, 0.02]])
    np.testing.assert_allclose(table.to_board(table.to_torso([[0.03, -0.02]])), [[0.03, -0.02]])
    easel = Board.easel(distance=0.15, tilt=0.0)
    np.testing.assert_allclose(easel.normal, [-1, 0, 0], atol=1e-12)  # faces the robot
    with pytest.raises(ValueError):
        Board((0, 0, 0), (1, 0, 0), (1, 0, 0))


def test_default_placement_is_reachable_and_large():
    pl = place_drawing((3.0, 4.0))
    assert pl.size[1] / pl.size[0] == pytest.approx(4 / 3)
    assert pl.size[0] > 0.05  # a few centimetres at least on the default table
    targets = pl.to_torso(_grid(pl))
    assert np.all(targets[:, 0] >= BODY_CLEARANCE) and np.allclose(targets[:, 2], 0.0)
    assert solve_ik(targets, warm_start=False).reachable.all()
    # The 4x4 matrix does the same as to_torso.
    uv = _grid(pl, 5)
    homog = np.column_stack([uv, np.zeros(len(uv)), np.ones(len(uv))])
    np.testing.assert_allclose((pl.matrix @ homog.T).T[:, :3], pl.to_torso(uv), atol=1e-12)


def test_placement_is_close_to_the_largest():
    pl = place_drawing((1.0, 1.0))
    bigger = pl.board.to_torso(_probe_around(pl, 1.15))
    # 15 % larger about the same centre no longer fits everywhere.
    assert not solve_ik(bigger, warm_start=False).reachable.all() or np.any(bigger[:, 0] < BODY_CLEARANCE)


def _probe_around(pl, factor, n=30, grow=0.0):
    centre = pl.offset + pl.size / 2
    half = pl.size * factor / 2 + grow
    u = np.linspace(centre[0] - half[0], centre[0] + half[0], n)
    v = np.linspace(centre[1] - half[1], centre[1] + half[1], n)
    U, V = np.meshgrid(u, v)
    return np.column_stack([U.ravel(), V.ravel()])


def test_drawing_points_and_margin():
    t = np.linspace(0, 2 * np.pi, 300)
    pts = np.column_stack([100 + 40 * np.cos(t), 200 + 60 * np.sin(t)])  # pixels, any offset
    pl = place_drawing(pts)
    targets = pl.to_torso(pts)
    assert solve_ik(targets).reachable.all()
    tight = place_drawing(pts, margin=0.01)
    assert tight.scale < pl.scale
    grown = tight.board.to_torso(_probe_around(tight, 1.0, grow=0.01))
    assert solve_ik(grown, warm_start=False).reachable.all()  # the margin ring is reachable too


def test_easel_placement():
    board = Board.easel(distance=0.15, height=0.0, tilt=0.3)
    pl = place_drawing((1.0, 1.0), board=board)
    targets = pl.to_torso(_grid(pl))
    assert solve_ik(targets, warm_start=False).reachable.all()
    dist = (targets - np.asarray(board.origin)) @ board.normal
    np.testing.assert_allclose(dist, 0.0, atol=1e-12)  # on the easel plane


def test_region_and_out_of_reach_board():
    region = reachable_region(DEFAULT_BOARD)
    assert region.mask.any() and not region.mask.all()
    with pytest.raises(ValueError):
        place_drawing((1.0, 1.0), board=Board.table(-0.5))  # 60 cm below the shoulder
    with pytest.raises(ValueError):
        place_drawing((0.0, 0.0))


# Thesis Table 4.3.1, NAO end-effector points (cm), all 16 rows.
THESIS_POINTS = np.array([
    [13.43, -6.05, 31.73], [13.41, -7.11, 31.69], [13.26, -8.13, 31.73], [13.08, -9.11, 31.72],
    [13.16, -10.24, 31.67], [12.97, -17.02, 31.65], [13.19, -16.05, 31.65], [13.39, -15.28, 31.65],
    [13.49, -14.33, 31.64], [13.69, -13.33, 31.61], [15.95, -6.77, 31.39], [15.79, -7.76, 31.50],
    [15.55, -8.90, 31.54], [15.38, -9.80, 31.56], [15.26, -10.72, 31.57], [18.53, -7.13, 31.70]]) / 100


def test_thesis_points_are_not_torso_frame_but_fit_a_table_at_torso_height():
    assert not solve_ik(THESIS_POINTS, warm_start=False).reachable.any()  # 26-27 cm from the shoulder
    lowered = THESIS_POINTS - [0.0, 0.0, 0.317]  # FRAME_ROBOT -> torso, NAO in StandInit
    assert solve_ik(lowered, warm_start=False).reachable.all()
    assert np.all(np.abs(lowered[:, 2] - DEFAULT_BOARD.origin[2]) < 0.005)
