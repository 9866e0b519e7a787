"""Board -> torso calibration methods on synthetic pairs with known answers."""

from __future__ import annotations

import itertools
import json

import numpy as np
import pytest

from app.calibration import METHODS, MIN_PAIRS, apply_matrix, calibrate
from app.calibration.methods import select_spread

LINEAR = ("least_squares", "rigid", "four_point", "fundamental")


def rotation(rng: np.random.Generator) -> np.ndarray:
    q, r = np.linalg.qr(rng.normal(size=(3, 3)))
    q = q @ np.diag(np.sign(np.diag(r)))
    return q if np.linalg.det(q) > 0 else -q


def rigid_matrix(seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    h = np.eye(4)
    h[:3, :3] = rotation(rng)
    h[:3, 3] = rng.uniform(-0.3, 0.3, 3)
    return h


def board_grid(nx: int = 10, ny: int = 6, k: float = 0.0) -> np.ndarray:
    """nx * ny points over a 20 x 15 cm drawing area at z = k (metres)."""
    x, y = np.meshgrid(np.linspace(0.05, 0.25, nx), np.linspace(0.02, 0.17, ny))
    return np.column_stack([x.ravel(), y.ravel(), np.full(x.size, k)])


def test_contract_methods_listed():
    for name in ("four_point", "fundamental", "ann", "least_squares"):
        assert METHODS[name].strip()
    assert "rigid" in METHODS


@pytest.mark.parametrize("k", [0.0, 0.05])
@pytest.mark.parametrize("method", LINEAR)
def test_exact_rigid_recovered_on_the_board_plane(method, k):
    truth = rigid_matrix(1)
    board = board_grid(k=k)
    robot = apply_matrix(truth, board)
    cal = calibrate(method, board, robot)
    assert np.max(np.abs(cal.matrix - truth)) < 1e-9
    # The completed z column must be right too: points lifted off the board.
    lifted = board + np.array([0.0, 0.0, 0.02])
    assert np.max(np.abs(cal.transform(lifted) - apply_matrix(truth, lifted))) < 1e-9
    assert np.all(cal.residuals.rmse < 1e-9)
    assert np.all(cal.loo_mean_abs < 1e-9)


@pytest.mark.parametrize("method", LINEAR)
def test_exact_rigid_recovered_from_non_coplanar_board_points(method):
    truth = rigid_matrix(2)
    rng = np.random.default_rng(3)
    board = rng.uniform(0.0, 0.2, (12, 3))
    cal = calibrate(method, board, apply_matrix(truth, board))
    assert np.max(np.abs(cal.matrix - truth)) < 1e-9


def test_four_point_with_exactly_four_non_coplanar_pairs_solves_the_4x4_system():
    truth = rigid_matrix(4)
    board = np.array([[0.0, 0.0, 0.0], [0.2, 0.0, 0.0], [0.0, 0.15, 0.0], [0.0, 0.0, 0.1]])
    cal = calibrate("four_point", board, apply_matrix(truth, board))
    assert np.max(np.abs(cal.matrix - truth)) < 1e-9
    assert cal.loo_mean_abs is None and "leave-one-out" in cal.info["loo_note"]


def test_least_squares_recovers_a_similarity_and_fits_any_affine_map_in_plane():
    truth = rigid_matrix(5)
    truth[:3, :3] *= 1.07
    board = board_grid()
    cal = calibrate("least_squares", board, apply_matrix(truth, board))
    assert np.max(np.abs(cal.matrix - truth)) < 1e-9  # normal column scaled like the plane

    shear = truth.copy()
    shear[:3, :2] = shear[:3, :2] @ np.array([[1.1, 0.2], [0.0, 0.9]])
    robot = apply_matrix(shear, board)
    cal = calibrate("least_squares", board, robot)
    assert np.all(cal.residuals.rmse < 1e-9)
    assert abs(np.linalg.det(cal.matrix[:3, :3])) > 0.5  # proper invertible completion


def test_fundamental_recovers_a_projective_map_of_the_board():
    rng = np.random.default_rng(6)
    truth = rigid_matrix(7)
    truth[3, :3] = rng.uniform(-0.5, 0.5, 3)  # perspective row
    board = board_grid()
    robot = apply_matrix(truth, board)
    cal = calibrate("fundamental", board, robot)
    assert np.all(cal.residuals.rmse < 1e-9)
    assert cal.info["perspective"] > 0.01


def test_noise_keeps_errors_at_the_noise_level():
    sigma = 0.001
    truth = rigid_matrix(8)
    board = board_grid()
    rng = np.random.default_rng(9)
    robot = apply_matrix(truth, board) + rng.normal(0.0, sigma, (len(board), 3))
    corners = board_grid(2, 2)
    bounds = {"least_squares": 1.5, "rigid": 1.5, "fundamental": 2.0, "four_point": 4.0}
    for method, bound in bounds.items():
        cal = calibrate(method, board, robot)
        if method != "four_point":  # a fit to all 60 pairs leaves about sigma per axis
            assert np.all(cal.residuals.rmse > 0.7 * sigma) and np.all(cal.residuals.rmse < 1.3 * sigma)
        err = cal.transform(corners) - apply_matrix(truth, corners)
        assert np.max(np.abs(err)) < bound * sigma, method
    rigid = calibrate("rigid", board, robot).matrix[:3, :3]
    assert np.allclose(rigid.T @ rigid, np.eye(3), atol=1e-12) and np.linalg.det(rigid) > 0


def test_least_squares_leave_one_out_never_beats_its_residual():
    # For linear least squares each held-out error is e_i / (1 - h_ii), never smaller than e_i.
    rng = np.random.default_rng(10)
    board = board_grid()
    robot = apply_matrix(rigid_matrix(11), board) + rng.normal(0.0, 0.002, (len(board), 3))
    cal = calibrate("least_squares", board, robot)
    assert np.all(np.abs(cal.loo_errors) >= np.abs(cal.errors) - 1e-15)


def test_leave_one_out_is_a_refit_without_the_pair():
    rng = np.random.default_rng(12)
    board = board_grid(5, 4)
    robot = apply_matrix(rigid_matrix(13), board) + rng.normal(0.0, 0.002, (len(board), 3))
    cal = calibrate("rigid", board, robot)
    i = 7
    without = calibrate("rigid", np.delete(board, i, 0), np.delete(robot, i, 0), loo=False)
    assert np.allclose(cal.loo_errors[i], without.transform(board[i]) - robot[i], atol=1e-15)
    assert np.allclose(cal.loo_mean_abs, np.mean(np.abs(cal.loo_errors), axis=0))


def test_rigid_turns_a_reflection_into_the_best_rotation():
    rng = np.random.default_rng(14)
    board = rng.uniform(0.0, 0.2, (10, 3))
    mirrored = board * np.array([1.0, 1.0, -1.0])
    cal = calibrate("rigid", board, mirrored)
    assert np.linalg.det(cal.matrix[:3, :3]) == pytest.approx(1.0)
    assert cal.info["reflection_corrected"] is True


def test_four_point_picks_the_d_optimal_four_and_scores_all_pairs():
    rng = np.random.default_rng(15)
    board = np.column_stack([rng.uniform(0, 0.2, 14), rng.uniform(0, 0.15, 14), np.zeros(14)])
    chosen = select_spread(board)
    design = np.column_stack([board[:, :2], np.ones(14)])

    def det(rows):
        x = design[list(rows)]
        return np.linalg.det(x.T @ x)

    best = max(itertools.combinations(range(14), 4), key=det)
    assert det(chosen) == pytest.approx(det(best), rel=1e-9)
    robot = apply_matrix(rigid_matrix(16), board) + rng.normal(0.0, 0.002, (14, 3))
    cal = calibrate("four_point", board, robot)
    assert cal.info["indices"] == chosen.tolist() and cal.errors.shape == (14, 3)
    fixed = calibrate("four_point", board, robot, indices=[0, 1, 2, 3])
    assert fixed.info["indices"] == [0, 1, 2, 3]
    assert not np.allclose(fixed.matrix, cal.matrix)


@pytest.mark.parametrize("method", sorted(METHODS))
def test_too_few_pairs_rejected(method):
    n = MIN_PAIRS[method] - 1
    board = board_grid(4, 4)[:n]
    with pytest.raises(ValueError, match="at least"):
        calibrate(method, board, board)


@pytest.mark.parametrize("method", sorted(METHODS))
def test_collinear_board_points_rejected(method):
    board = np.column_stack([np.linspace(0, 0.2, 12), np.linspace(0, 0.1, 12), np.zeros(12)])
    with pytest.raises(ValueError, match="collinear"):
        calibrate(method, board, board + 0.1)


def test_fundamental_rejects_three_collinear_of_four():
    board = np.array([[0.0, 0.0, 0.0], [0.1, 0.0, 0.0], [0.2, 0.0, 0.0], [0.0, 0.1, 0.0]])
    with pytest.raises(ValueError, match="degenerate"):
        calibrate("fundamental", board, apply_matrix(rigid_matrix(17), board))


@pytest.mark.parametrize("bad, message", [
    (np.nan, "NaN"), (np.inf, "infinite"),
])
def test_non_finite_values_rejected(bad, message):
    board = board_grid(3, 3)
    robot = board.copy()
    robot[4, 1] = bad
    with pytest.raises(ValueError, match=message):
        calibrate("least_squares", board, robot)


def test_shape_errors_and_unknown_names_rejected():
    board = board_grid(3, 3)
    with pytest.raises(ValueError, match="same number"):
        calibrate("rigid", board, board[:-1])
    with pytest.raises(ValueError, match=r"\(N, 3\)"):
        calibrate("rigid", board[:, :2], board[:, :2])
    with pytest.raises(ValueError, match="unknown calibration method"):
        calibrate("eight_point", board, board)
    with pytest.raises(ValueError, match="option"):
        calibrate("rigid", board, board, seed=1)
    with pytest.raises(ValueError, match="indices"):
        calibrate("four_point", board, board, indices=[0, 0, 1, 2])


def test_ann_is_reproducible_from_its_seed_and_learns_a_linear_map():
    truth = rigid_matrix(18)
    board = board_grid()
    robot = apply_matrix(truth, board)
    a = calibrate("ann", board, robot, seed=3, loo=False)
    b = calibrate("ann", board, robot, seed=3, loo=False)
    c = calibrate("ann", board, robot, seed=4, loo=False)
    assert np.array_equal(a.matrix, b.matrix) and np.array_equal(a.errors, b.errors)
    assert not np.array_equal(a.info["network"].w1, c.info["network"].w1)
    # A 10-neuron net fits a linear map over 20 x 15 cm to well under a millimetre.
    assert np.all(a.residuals.mean_abs < 5e-4)
    corners = board_grid(2, 2)
    assert np.max(np.abs(apply_matrix(a.matrix, corners) - apply_matrix(truth, corners))) < 1e-3


def test_ann_lifts_off_the_board_through_its_matrix_normal():
    board = board_grid()
    robot = apply_matrix(rigid_matrix(19), board)
    cal = calibrate("ann", board, robot, loo=False)
    p = board[:5]
    lift = np.array([0.0, 0.0, 0.03])
    step = cal.transform(p + lift) - cal.transform(p)
    assert np.allclose(step, np.tile(cal.matrix[:3, :3] @ lift, (5, 1)), atol=1e-12)


def test_result_dict_follows_the_contract():
    board = board_grid(4, 3)
    cal = calibrate("least_squares", board, apply_matrix(rigid_matrix(20), board))
    body = json.loads(json.dumps(cal.to_dict()))
    assert body["method"] == "least_squares"
    assert np.array(body["matrix"]).shape == (4, 4)
    assert len(body["residuals"]["mean_abs"]) == 3 and len(body["residuals"]["rmse"]) == 3
    assert len(body["loo_mean_abs"]) == 3
    assert cal.transform(board[0]).shape == (3,)


def test_ann_thesis_split_holds_out_a_test_set():
    board = board_grid()
    robot = apply_matrix(rigid_matrix(21), board)
    cal = calibrate("ann", board, robot, val_fraction=0.15, test_fraction=0.10, loo=False)
    train, val, test = (set(cal.info[k]) for k in ("train_indices", "validation_indices", "test_indices"))
    assert (len(train), len(val), len(test)) == (45, 9, 6)  # the thesis's 60-point split
    assert not (train & val or train & test or val & test)
    assert len(cal.info["test_mean_abs"]) == 3
