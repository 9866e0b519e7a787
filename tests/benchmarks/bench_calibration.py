"""Calibration fit time and error per method, against the thesis's figures (section 4.3.7).

Baseline row: the thesis's average CPU time to establish the matrix (50 runs, Core i5 2.5 GHz,
Windows 7): four point 0.3441 s, fundamental 0.3559 s, ANN 1.1256 s. Measured here: the median
wall time of ``calibrate(..., loo=False)`` (the matrix only, like the thesis) on Table 4.3.1
(16 pairs) and on 60 synthetic pairs (the thesis's sample count), plus the leave-one-out
evaluation time. Errors are printed in cm next to Tables 4.3.3 (fundamental), 4.3.4 (four point)
and 4.3.6 (ANN); those are on the thesis's 60 unpublished points, ours on the 16 published ones.

Run: python tests/benchmarks/bench_calibration.py [--repeats N]
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))

from app.calibration import METHODS, apply_matrix, calibrate, error_table  # noqa: E402
from app.calibration.thesis_data import THESIS_ERROR_TABLES_CM, THESIS_FIT_TIME_S, table_4_3_1  # noqa: E402

SIGMA = 0.001  # synthetic measurement noise, m


def synthetic(n: int = 60, seed: int = 0) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """n board points over 20 x 15 cm at z = 0, mapped by a known rigid transform plus noise."""
    rng = np.random.default_rng(seed)
    board = np.column_stack([rng.uniform(0.05, 0.25, n), rng.uniform(0.02, 0.17, n), np.zeros(n)])
    q, r = np.linalg.qr(rng.normal(size=(3, 3)))
    q = q @ np.diag(np.sign(np.diag(r)))
    truth = np.eye(4)
    truth[:3, :3] = q if np.linalg.det(q) > 0 else -q
    truth[:3, 3] = rng.uniform(-0.2, 0.2, 3)
    return board, apply_matrix(truth, board) + rng.normal(0.0, SIGMA, (n, 3)), truth


def time_fit(method: str, board: np.ndarray, robot: np.ndarray, repeats: int) -> float:
    runs = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        calibrate(method, board, robot, loo=False)
        runs.append(time.perf_counter() - t0)
    return statistics.median(runs)


def time_loo(method: str, board: np.ndarray, robot: np.ndarray) -> float:
    t0 = time.perf_counter()
    calibrate(method, board, robot)
    return time.perf_counter() - t0


def run(repeats: int) -> dict:
    table_b, table_r = table_4_3_1(0.0)
    syn_b, syn_r, truth = synthetic()
    rows = {}
    for method in METHODS:
        rows[method] = {
            "table_fit_s": time_fit(method, table_b, table_r, repeats),
            "syn60_fit_s": time_fit(method, syn_b, syn_r, repeats),
            "table_loo_s": time_loo(method, table_b, table_r),
            "table": calibrate(method, table_b, table_r),
            "syn60": calibrate(method, syn_b, syn_r),
        }
    corners = np.array([[0.05, 0.02, 0.0], [0.25, 0.02, 0.0], [0.05, 0.17, 0.0], [0.25, 0.17, 0.0]])
    for method, row in rows.items():
        cal = row["syn60"]
        # error against the noise-free truth: at the pairs (interpolation) and at the area's corners
        row["syn60_truth_err_m"] = np.mean(np.abs(cal.transform(syn_b) - apply_matrix(truth, syn_b)), axis=0)
        corner_err = cal.transform(corners) - apply_matrix(truth, corners)
        row["syn60_corner_err_m"] = float(np.max(np.abs(corner_err)))
    return rows


def report(rows: dict, repeats: int) -> None:
    print(f"Fit time (median of {repeats}, loo=False) vs the thesis's baseline; ratio = thesis / ours")
    print(f"{'method':<14}{'thesis s':>10}{'16 pairs s':>13}{'ratio':>10}"
          f"{'60 pairs s':>13}{'ratio':>10}{'LOO(16) s':>12}")
    for method, row in rows.items():
        base = THESIS_FIT_TIME_S.get(method)
        ratio16 = f"{base / row['table_fit_s']:.0f}x" if base else "-"
        ratio60 = f"{base / row['syn60_fit_s']:.0f}x" if base else "-"
        print(f"{method:<14}{base if base else '-':>10}{row['table_fit_s']:>13.5f}{ratio16:>10}"
              f"{row['syn60_fit_s']:>13.5f}{ratio60:>10}{row['table_loo_s']:>12.4f}")

    print("\nTable 4.3.1 (16 pairs, K = 0), cm: residuals on the fitted pairs and leave-one-out, "
          "per axis x y z")
    for method, row in rows.items():
        cal = row["table"]
        signed = method == "ann"  # Table 4.3.6 reports signed errors
        ours = error_table(cal.errors * 100, signed=signed)
        loo = error_table(cal.loo_errors * 100, signed=signed)
        print(f"\n  {method}  (rmse {np.round(cal.residuals.rmse * 100, 3)} cm, "
              f"LOO mean |e| {np.round(cal.loo_mean_abs * 100, 3)} cm)")
        thesis = THESIS_ERROR_TABLES_CM.get(method)
        for key in ("mean", "std", "variance", "mse"):
            line = f"    {key:<9} ours {_fmt(ours[key])}   LOO {_fmt(loo[key])}"
            if thesis:
                line += f"   thesis {_fmt(thesis[key])}"
            print(line)

    print(f"\n60 synthetic pairs (rigid truth + {SIGMA * 1000:.0f} mm noise), mm per axis: rmse |"
          " LOO mean |e| | mean |error vs truth| at the pairs | max error vs truth at the 4 corners")
    for method, row in rows.items():
        cal = row["syn60"]
        print(f"  {method:<14}{_fmt(cal.residuals.rmse * 1000)} |{_fmt(cal.loo_mean_abs * 1000)} |"
              f"{_fmt(row['syn60_truth_err_m'] * 1000)} | {row['syn60_corner_err_m'] * 1000:.3f}")


def _fmt(v: object) -> str:
    return " ".join(f"{x:8.4f}" for x in np.asarray(v, dtype=float))


def test_bench_calibration_small():
    rows = run(repeats=1)
    for method, row in rows.items():
        for key in ("table_fit_s", "syn60_fit_s", "table_loo_s"):
            assert np.isfinite(row[key]) and row[key] > 0
        assert np.all(np.isfinite(row["table"].loo_mean_abs))
        # every method must land within the noise level of the true map where it has data
        assert np.all(row["syn60_truth_err_m"] < 2 * SIGMA), method
        if method != "ann":  # the network is not linear and may extrapolate worse at the corners
            assert row["syn60_corner_err_m"] < 5 * SIGMA, method


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=20)
    args = parser.parse_args()
    report(run(args.repeats), args.repeats)
