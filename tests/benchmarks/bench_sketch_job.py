"""A whole sketch job, end to end, for a description and for a real photo (goal: <= 15 s each here).

Baseline in the same run: the same pipeline with the 3-D view recorded at 60 fps instead of 20 (the
costliest optional stage), so the ratio shows what the recording costs. Prints per-stage figures:
strokes, pen-down / pen-up mm, IK and trace errors, simulated drawing time, wall time.

    python tests/benchmarks/bench_sketch_job.py
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

DESCRIPTION = {"face_type": 6, "face_tone": 3, "eye_shape": 5, "eyebrow": 2, "lip": 4, "nose": 6, "special_mark": 9}
KEYS = ("strokes", "pen_down_mm", "pen_up_mm", "ik_max_error_mm", "trace_mean_error_mm", "trace_max_error_mm",
        "draw_time_s", "ik_unreachable")


def run_job(kind: str, **options):
    from app.sketches import pipeline

    inputs = {"description": DESCRIPTION} if kind == "composite" else {
        "photo": (ROOT / "tests/drawing/data/astronaut.jpg").read_bytes()}
    started = time.perf_counter()
    out = pipeline.run(**inputs, **options)
    return time.perf_counter() - started, out


def main(scene_fps_baseline: float = 60.0) -> dict:
    from app.sketches import pipeline

    figures = {}
    for kind in ("composite", "photo"):
        wall, out = run_job(kind)
        figures[kind] = wall
        print(f"{kind:9s} job: {wall:6.2f} s wall (goal <= 15 s)  " +
              "  ".join(f"{k}={out.metrics[k]:.3g}" for k in KEYS) +
              f"  files={sorted(out.files)}  scene={len(out.files['scene.html'][1]) / 1e6:.2f} MB")
        assert out.metrics["ik_unreachable"] == 0 and out.metrics["trace_mean_error_mm"] <= 1.0
    default_fps = pipeline.SCENE_FPS
    pipeline.SCENE_FPS = scene_fps_baseline
    try:
        wall, out = run_job("composite")
    finally:
        pipeline.SCENE_FPS = default_fps
    print(f"baseline: composite with the 3-D view at {scene_fps_baseline:g} fps: {wall:6.2f} s "
          f"(ratio shipped/baseline {figures['composite'] / wall:.2f})")
    return figures


def test_sketch_job_end_to_end_smoke():
    from app.sketches import pipeline

    out = pipeline.run(description={"face_type": 3, "nose": 7}, with_scene=False)
    assert out.metrics["strokes"] > 5 and out.metrics["trace_mean_error_mm"] <= 1.0
    assert {"strokes.svg", "drawing.svg", "drawing.png", "trajectory.json"} <= set(out.files)


if __name__ == "__main__":
    main()
