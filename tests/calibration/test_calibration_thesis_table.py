"""Every method on the thesis's Table 4.3.1 pairs (board z = K = 0 unless stated)."""

from __future__ import annotations

import numpy as np
import pytest

from app.calibration import METHODS, calibrate, error_table
from app.calibration.thesis_data import (
    TABLE_4_3_1_CM,
    THESIS_ERROR_TABLES_CM,
    THESIS_SAMPLE_COUNT,
    table_4_3_1,
)


def test_table_has_sixteen_rows_with_row_five_twice():
    board, robot = table_4_3_1()
    assert board.shape == robot.shape == (16, 3)
    assert len({tuple(p) for p in board[:, :2]}) == 16  # all distinct board points
    assert np.all(board[:, 2] == 0.0)
    assert robot[0] == pytest.approx([0.1343, -0.0605, 0.3173])


@pytest.mark.parametrize("method", sorted(METHODS))
def test_every_method_fits_the_table_with_finite_per_axis_errors(method):
    board, robot = table_4_3_1()
    cal = calibrate(method, board, robot)
    assert cal.matrix.shape == (4, 4) and np.all(np.isfinite(cal.matrix))
    assert abs(np.linalg.det(cal.matrix)) > 1e-6
    for figures in (cal.residuals.mean_abs, cal.residuals.rmse, cal.loo_mean_abs):
        assert figures.shape == (3,) and np.all(np.isfinite(figures))
    assert np.all(cal.residuals.rmse >= cal.residuals.mean_abs - 1e-15)
    # The hand positions are measured to millimetres; no method should be off by a centimetre.
    assert np.all(cal.loo_mean_abs < 0.01)


@pytest.mark.parametrize("method", sorted(METHODS))
def test_predictions_on_the_board_do_not_depend_on_k(method):
    b0, robot = table_4_3_1(0.0)
    b1, _ = table_4_3_1(0.25)
    c0 = calibrate(method, b0, robot, loo=False)
    c1 = calibrate(method, b1, robot, loo=False)
    assert np.allclose(c0.transform(b0), c1.transform(b1), atol=1e-9)


def test_least_squares_is_best_in_sample_among_the_affine_fits():
    board, robot = table_4_3_1()
    ls = calibrate("least_squares", board, robot)
    for other in ("rigid", "four_point"):
        # rigid and four_point are affine maps too, so none can have a smaller sum of squares.
        assert np.sum(calibrate(other, board, robot).residuals.rmse ** 2) >= np.sum(ls.residuals.rmse ** 2)


def test_ann_fit_is_reproducible_on_the_table():
    board, robot = table_4_3_1()
    a = calibrate("ann", board, robot, seed=7)
    b = calibrate("ann", board, robot, seed=7)
    assert np.array_equal(a.errors, b.errors) and np.array_equal(a.loo_errors, b.loo_errors)


@pytest.mark.parametrize("name", sorted(THESIS_ERROR_TABLES_CM))
def test_thesis_mse_rows_are_true_means_of_squares_over_sixty(name):
    # Checks the claim in thesis_data.py: MSE = mean^2 + variance * (n - 1) / n with n = 60,
    # i.e. a mean of squared errors, not eq. 4.32's sqrt(sum e^2) (which would be ~8x the RMS).
    t = THESIS_ERROR_TABLES_CM[name]
    n = THESIS_SAMPLE_COUNT
    for mean, var, mse in zip(t["mean"], t["variance"], t["mse"]):
        assert mean**2 + var * (n - 1) / n == pytest.approx(mse, rel=0.02, abs=2e-4)


def test_error_table_matches_the_thesis_row_definitions():
    board, robot = table_4_3_1()
    cal = calibrate("rigid", board, robot, loo=False)
    n = len(board)
    for signed in (False, True):
        rows = error_table(cal.errors, signed=signed)
        assert np.allclose(rows["mse"], rows["mean"] ** 2 + rows["variance"] * (n - 1) / n)
        assert np.allclose(rows["std"] ** 2, rows["variance"])
    assert np.allclose(error_table(cal.errors)["mean"], cal.residuals.mean_abs)
    assert np.allclose(np.sqrt(error_table(cal.errors)["mse"]), cal.residuals.rmse)


def test_raw_table_values_match_the_thesis_text():
    # Spot checks against the printed table (cm): first row, the duplicated row 5, last row.
    assert TABLE_4_3_1_CM[0].tolist() == [13.43, -6.05, 31.73, 21, 10]
    assert TABLE_4_3_1_CM[5].tolist() == [12.97, -17.02, 31.65, 32, 11]
    assert TABLE_4_3_1_CM[-1].tolist() == [18.53, -7.13, 31.70, 21, 15]
