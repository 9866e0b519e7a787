"""Pen-up travel and time of app.drawing.pathplan.plan against vpype, on the same drawings, same run.

Baseline: vpype 1.15 ``linemerge -t T1 linesimplify -t T2 linesort`` (its Python API,
``vpype_cli.execute`` on a Document holding the same strokes), and as a second row
``linesort --two-opt``. Units: the drawings are in millimetres (the 200 x 260 face frame taken as
mm); vpype reads bare numbers in its own unit, so the same numbers are the same tolerances.
Drawings: composites of several descriptions, and the strokes traced from the test face photo.

Figures per drawing: strokes, pen-down and pen-up length (mm), pen-up counted both between strokes
only (vpype's ``pen_up_length``) and from the origin (0, 0) (how the arm starts), and time.
Goal: our pen-up <= vpype's (ratio <= 1).

Run: python tests/benchmarks/bench_pathplan.py [--repeats N]
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))

from app.drawing.composite import composite_strokes  # noqa: E402
from app.drawing.pathplan import plan, stats  # noqa: E402

MERGE_TOL = 0.5     # mm
SIMPLIFY_TOL = 0.2  # mm
PHOTO = Path(__file__).resolve().parents[1] / "drawing" / "data" / "astronaut.jpg"

DESCRIPTIONS = {
    "composite A (oblong, tone 3)": {"face_type": 1, "face_tone": 3, "eye_shape": 5, "eyebrow": 2, "lip": 3,
                                     "nose": 5, "special_mark": 2},
    "composite B (round, tone 5)": {"face_type": 3, "face_tone": 5, "eye_shape": 4, "eyebrow": 1, "lip": 6,
                                    "nose": 3, "special_mark": 12},
    "composite C (diamond, tone 2)": {"face_type": 6, "face_tone": 2, "eye_shape": 7, "eyebrow": 4, "lip": 1,
                                      "nose": 4, "special_mark": 10},
    "composite D (square, tone 6)": {"face_type": 5, "face_tone": 6, "eye_shape": 8, "eyebrow": 5, "lip": 4,
                                     "nose": 6},
    "composite E (no tone)": {"face_type": 7, "eye_shape": 3, "eyebrow": 3, "lip": 5, "nose": 2,
                              "special_mark": 6},
}


def drawings(full: bool) -> dict[str, list[np.ndarray]]:
    out = {name: composite_strokes(d)[0] for name, d in DESCRIPTIONS.items()}
    if not full:
        out = dict(list(out.items())[:1])
    if PHOTO.exists():
        from app.drawing.photo import photo_strokes
        out["photo (astronaut)"] = photo_strokes(PHOTO.read_bytes()).strokes
    return out


def run_vpype(strokes: list[np.ndarray], pipeline: str) -> tuple[list[np.ndarray], float]:
    import vpype as vp
    import vpype_cli

    document = vp.Document()
    document.add(vp.LineCollection([s[:, 0] + 1j * s[:, 1] for s in strokes]), 1)
    t0 = time.perf_counter()
    result = vpype_cli.execute(pipeline, document)
    seconds = time.perf_counter() - t0
    lines = [np.column_stack([line.real, line.imag]) for line in result.layers[1]]
    return lines, seconds


def best_of(repeats: int, fn):
    best, value = float("inf"), None
    for _ in range(repeats):
        t0 = time.perf_counter()
        value = fn()
        best = min(best, time.perf_counter() - t0)
    return value, best


def measure(strokes: list[np.ndarray], repeats: int, kicks: int) -> dict[str, dict[str, float]]:
    rows = {}
    given = stats(strokes)
    rows["given"] = given.as_dict() | {"seconds": 0.0}
    result, seconds = best_of(repeats, lambda: plan(strokes, merge_tol=MERGE_TOL, simplify_tol=SIMPLIFY_TOL,
                                                          kicks=kicks))
    rows["ours"] = result.after.as_dict() | {"seconds": seconds, "greedy_pen_up": result.greedy_pen_up}
    free, seconds = best_of(repeats, lambda: plan(strokes, merge_tol=MERGE_TOL, simplify_tol=SIMPLIFY_TOL,
                                                  start=None, kicks=kicks))
    rows["ours free"] = stats(free.strokes).as_dict() | {"seconds": seconds}
    for name, pipeline in (("vpype", f"linemerge -t {MERGE_TOL} linesimplify -t {SIMPLIFY_TOL} linesort"),
                           ("vpype 2-opt", f"linemerge -t {MERGE_TOL} linesimplify -t {SIMPLIFY_TOL} "
                                           "linesort --two-opt")):
        lines, seconds = min((run_vpype(strokes, pipeline) for _ in range(repeats)), key=lambda r: r[1])
        rows[name] = stats(lines).as_dict() | {"seconds": seconds}
    return rows


def report(all_rows: dict[str, dict[str, dict[str, float]]]) -> None:
    header = f"{'drawing':32} {'planner':12} {'strokes':>7} {'pen-down':>9} {'pen-up':>9} {'between':>9} {'time s':>7}"
    print(header)
    print("-" * len(header))
    for drawing, rows in all_rows.items():
        for name, r in rows.items():
            print(f"{drawing:32} {name:12} {r['strokes']:7d} {r['pen_down']:9.1f} {r['pen_up']:9.1f} "
                  f"{r['pen_up_between']:9.1f} {r['seconds']:7.3f}")
        ours, free, vp_, vp2 = rows["ours"], rows["ours free"], rows["vpype"], rows["vpype 2-opt"]
        print(f"{'':32} from origin, ours/vpype {ours['pen_up'] / vp_['pen_up']:.3f}, ours/vpype 2-opt "
              f"{ours['pen_up'] / vp2['pen_up']:.3f}; between strokes, ours free/vpype "
              f"{free['pen_up_between'] / vp_['pen_up_between']:.3f}, ours free/vpype 2-opt "
              f"{free['pen_up_between'] / vp2['pen_up_between']:.3f}; time ours/vpype "
              f"{ours['seconds'] / max(vp_['seconds'], 1e-9):.2f}")
    names = ("ours", "ours free", "vpype", "vpype 2-opt")
    origin = {name: sum(rows[name]["pen_up"] for rows in all_rows.values()) for name in names}
    between = {name: sum(rows[name]["pen_up_between"] for rows in all_rows.values()) for name in names}
    print(f"\nall drawings, pen-up from the origin: ours {origin['ours']:.1f} mm, vpype {origin['vpype']:.1f} mm "
          f"(ratio {origin['ours'] / origin['vpype']:.3f}), vpype 2-opt {origin['vpype 2-opt']:.1f} mm "
          f"(ratio {origin['ours'] / origin['vpype 2-opt']:.3f})")
    print(f"all drawings, pen-up between strokes: ours free {between['ours free']:.1f} mm, vpype "
          f"{between['vpype']:.1f} mm (ratio {between['ours free'] / between['vpype']:.3f}), vpype 2-opt "
          f"{between['vpype 2-opt']:.1f} mm (ratio {between['ours free'] / between['vpype 2-opt']:.3f})")


def main(full: bool = True, repeats: int = 3, kicks: int = 30) -> dict:
    print(f"tolerances: merge {MERGE_TOL} mm, simplify {SIMPLIFY_TOL} mm; our planner: 2 s limit, {kicks} kicks")
    all_rows = {name: measure(strokes, repeats, kicks) for name, strokes in drawings(full).items()}
    report(all_rows)
    return all_rows


def test_bench_pathplan_small():
    rows = main(full=False, repeats=1, kicks=1)
    for drawing in rows.values():
        for r in drawing.values():
            assert all(np.isfinite(v) for v in r.values())
        assert drawing["ours"]["pen_up"] <= drawing["given"]["pen_up"]
        assert drawing["ours"]["pen_up"] <= drawing["ours"]["greedy_pen_up"] + 1e-9
        assert drawing["vpype"]["strokes"] > 0


if __name__ == "__main__":
    parser = argparse.ArgumentParser()
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--kicks", type=int, default=30)
    args = parser.parse_args()
    main(full=True, repeats=args.repeats, kicks=args.kicks)
