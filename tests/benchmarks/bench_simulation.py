"""Cost of simulating a face drawing on the MuJoCo arm, against a fine-timestep baseline (same run).

Drawing: a witness composite (app.drawing.composite, oval face, every feature) ordered by the path
planner (app.drawing.pathplan), scaled into the default drawing area (app.simulation.board: a
7.8 x 10.14 cm face area on the table at torso z = 4.9 cm).

Timed, each once (the machine is shared; --repeats for best-of):
* pen-tip IK of every target (app.simulation.plan.pen_ik: app.kinematics.solve_ik with the pen's
  tool offset) and the time parameterisation;
* the physics at the shipped timestep, 2 ms (implicitfast), and the baseline: the same trajectory at
  a naive 0.5 ms (what one picks without checking that 2 ms is as accurate), plus 1 ms;
  wall time, wall / simulated time, microseconds per step, and the trace metrics at each step size
  (so the speed-up is shown to cost no accuracy);
* the outputs: drawing.svg, PNG, trajectory.json, and the recorded 3-D view (HTML size).
Budget (brief): the whole sketch job, IK and planning included, within ~15 s on 2 cores.
Run: python tests/benchmarks/bench_simulation.py [--repeats 1]
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))

from app.simulation.board import DEFAULT_DRAWING_AREA, BoardPlacement  # noqa: E402
from app.simulation.mjcf import Pen, build_model  # noqa: E402
from app.simulation.output import drawing_png, drawing_svg  # noqa: E402
from app.simulation.plan import plan_drawing  # noqa: E402
from app.simulation.simulate import simulate  # noqa: E402
from app.simulation.trajectory import time_parameterize, to_naoqi  # noqa: E402
from app.viewer.scene import record_scene  # noqa: E402
from tests.simulation.shapes import fit_to_area, square  # noqa: E402

SHIPPED_TIMESTEP = 0.002
BASELINE_TIMESTEP = 0.0005


def face_strokes() -> list[np.ndarray]:
    from app.drawing.composite import composite_strokes
    from app.drawing.pathplan import plan

    strokes, _ = composite_strokes({"face_type": 4, "face_tone": 1, "eye_shape": 1, "eyebrow": 2,
                                    "lip": 3, "nose": 5, "special_mark": 2})
    return fit_to_area(plan(strokes).strokes)


def best_of(repeats: int, fn):
    best, out = np.inf, None
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
    return best, out


def run(strokes: list[np.ndarray], timesteps=(SHIPPED_TIMESTEP, 0.001, BASELINE_TIMESTEP), repeats: int = 1,
        viewer: bool = True) -> dict:
    board, pen = BoardPlacement(), Pen()
    figures: dict = {"points": int(sum(len(s) for s in strokes)), "strokes": len(strokes)}
    t_model, model = best_of(repeats, lambda: build_model(board, pen))
    t_ik, plan = best_of(repeats, lambda: plan_drawing(strokes, board, pen))
    t_time, traj = best_of(repeats, lambda: time_parameterize(plan.moves))
    figures.update(model_s=t_model, ik_s=t_ik, ik_targets=len(plan.ik_error),
                   ik_max_error_mm=float(plan.ik_error.max() * 1e3), timing_s=t_time,
                   keyframes=len(traj.times), simulated_s=traj.duration)
    sims = {}
    for dt in timesteps:
        m = build_model(board, pen, timestep=dt)
        wall, res = best_of(repeats, lambda: simulate(m, traj, board, plan.strokes))
        sims[dt] = res
        figures[f"sim_{dt * 1e3:g}ms"] = {
            "wall_s": wall, "steps": len(res.times), "us_per_step": wall / len(res.times) * 1e6,
            "wall_per_simulated_s": wall / traj.duration,
            "trace_mean_error_mm": res.metrics["trace_mean_error_mm"],
            "trace_max_error_mm": res.metrics["trace_max_error_mm"],
            "coverage": res.metrics["coverage"], "contact_runs": res.metrics["strokes"],
            "spurious_contact_s": res.metrics["spurious_contact_s"],
        }
    shipped = sims[timesteps[0]]
    t_out, outs = best_of(repeats, lambda: (drawing_svg(shipped, board), drawing_png(shipped, board),
                                            json.dumps(to_naoqi(traj))))
    figures.update(outputs_s=t_out, svg_bytes=len(outs[0]), png_bytes=len(outs[1]), json_bytes=len(outs[2]))
    if viewer:
        t_view, html = best_of(repeats, lambda: record_scene(shipped, board, pen))
        figures.update(viewer_s=t_view, viewer_html_bytes=len(html.encode()))
    base = figures[f"sim_{timesteps[-1] * 1e3:g}ms"]["wall_s"]
    figures["speedup_vs_baseline"] = base / figures[f"sim_{timesteps[0] * 1e3:g}ms"]["wall_s"]
    figures["job_s"] = (t_model + t_ik + t_time + figures[f"sim_{timesteps[0] * 1e3:g}ms"]["wall_s"] + t_out
                        + figures.get("viewer_s", 0.0))
    return figures


def report(f: dict) -> None:
    print(f"face drawing: {f['strokes']} strokes, {f['points']} points, {f['ik_targets']} pen-tip targets, "
          f"{f['keyframes']} keyframes, {f['simulated_s']:.1f} s of drawing")
    print(f"model build {f['model_s'] * 1e3:.1f} ms | pen IK {f['ik_s'] * 1e3:.1f} ms "
          f"(max error {f['ik_max_error_mm']:.4f} mm) | timing {f['timing_s'] * 1e3:.1f} ms")
    print(f"{'timestep':>9} {'wall s':>8} {'steps':>7} {'us/step':>8} {'wall/sim':>9} {'mean mm':>8} "
          f"{'max mm':>7} {'cover':>6} {'runs':>5}")
    for key, s in f.items():
        if key.startswith("sim_"):
            print(f"{key[4:]:>9} {s['wall_s']:8.3f} {s['steps']:7d} {s['us_per_step']:8.1f} "
                  f"{s['wall_per_simulated_s']:9.4f} {s['trace_mean_error_mm']:8.3f} "
                  f"{s['trace_max_error_mm']:7.3f} "
                  f"{s['coverage']:6.3f} {s['contact_runs']:5d}")
    print(f"shipped 2 ms vs baseline 0.5 ms: {f['speedup_vs_baseline']:.2f}x faster")
    print(f"outputs (svg {f['svg_bytes']} B, png {f['png_bytes']} B, json {f['json_bytes']} B) "
          f"{f['outputs_s'] * 1e3:.1f} ms")
    if "viewer_s" in f:
        print(f"3-D view recording {f['viewer_s']:.2f} s, {f['viewer_html_bytes'] / 1e6:.2f} MB")
    print(f"whole simulated sketch job (model, IK, timing, physics, outputs, view): {f['job_s']:.2f} s "
          f"(budget ~15 s)")


def test_bench_simulation_small():
    x0, y0, x1, y1 = DEFAULT_DRAWING_AREA
    strokes = [square(((x0 + x1) / 2, (y0 + y1) / 2), 0.02, per_edge=8)]
    f = run(strokes, timesteps=(SHIPPED_TIMESTEP, 0.001), viewer=False)
    for key in ("sim_2ms", "sim_1ms"):
        s = f[key]
        assert np.isfinite(s["wall_s"]) and s["wall_s"] > 0 and s["steps"] > 100
        assert s["trace_mean_error_mm"] < 1.0 and s["coverage"] > 0.9 and s["spurious_contact_s"] == 0
    assert f["sim_1ms"]["steps"] > 1.9 * f["sim_2ms"]["steps"]
    assert np.isfinite(f["speedup_vs_baseline"]) and np.isfinite(f["job_s"])


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=1)
    args = parser.parse_args()
    report(run(face_strokes(), repeats=args.repeats))
