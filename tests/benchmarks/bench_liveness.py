"""Liveness decision time on a 10 s 640x360 video (goal: <= 3 s on this machine, issue 22).

The video: 300 real frames (the Pexels clip, frames 229-471 and back) written as a 30 fps MP4 and as the
VP8 WebM a browser sends. Measured in the same run, so machine load hits all alike: the named baseline
`decode only` (read_video: every frame decoded and kept), then `decide` (decode + face tracking +
per-frame measures + events + identity samples + the verdict), then `route path` (the response route's
own work on the WebM bytes: app.liveness.service.analyse_upload, then decide). Median of --repeats runs; wall and CPU seconds. The models are loaded before timing (once per
server process, ~2.5 s).

Run: python tests/benchmarks/bench_liveness.py [--repeats N]
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))

from app.liveness import analyse, decide, read_video  # noqa: E402
from app.liveness.analysis import default_tracker  # noqa: E402
from app.liveness.evaluation import DATASETS  # noqa: E402
from app.liveness.video import write_video  # noqa: E402


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    src = read_video(DATASETS / "video" / "WolfgangLanger_Pexels.mp4").frames[229:]
    frames = (src + src[::-1])[:300]
    path = Path(tempfile.mkdtemp()) / "ten_seconds.mp4"
    write_video(path, frames, 30.0)
    import cv2

    webm_path = path.with_suffix(".webm")
    writer = cv2.VideoWriter(str(webm_path), cv2.VideoWriter_fourcc(*"VP80"), 30.0, frames[0].shape[1::-1])
    for frame in frames:
        writer.write(frame)
    writer.release()
    webm = webm_path.read_bytes()
    from app.config import get_settings
    from app.liveness.service import analyse_upload

    default_tracker().track(frames[:1])  # load the models
    rows: dict[str, list[tuple[float, float]]] = {"decode only (baseline)": [], "decide (decode + analysis)": [],
                                                  "route path (WebM upload)": []}
    verdict = None
    for _ in range(args.repeats):
        w, c = time.perf_counter(), time.process_time()
        video = read_video(path)
        rows["decode only (baseline)"].append((time.perf_counter() - w, time.process_time() - c))
        w, c = time.perf_counter(), time.process_time()
        video = read_video(path)
        analysis = analyse(video)
        verdict = decide(analysis, ("blink", "open_mouth", "blink"))
        rows["decide (decode + analysis)"].append((time.perf_counter() - w, time.process_time() - c))
        w, c = time.perf_counter(), time.process_time()
        decide(analyse_upload(webm, get_settings()), ("blink", "open_mouth", "blink"))
        rows["route path (WebM upload)"].append((time.perf_counter() - w, time.process_time() - c))
    print(f"video: {len(video.frames)} frames {video.frames[0].shape[1]}x{video.frames[0].shape[0]} at "
          f"{video.fps:.0f} fps = {video.duration_s:.1f} s; {len(analysis.encoded_frames)} identity samples; "
          f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    for name, values in rows.items():
        wall = statistics.median(v[0] for v in values)
        cpu = statistics.median(v[1] for v in values)
        print(f"{name:30s} wall {wall:6.2f} s   cpu {cpu:6.2f} s   (median of {len(values)})")
    base = statistics.median(v[0] for v in rows["decode only (baseline)"])
    full = statistics.median(v[0] for v in rows["decide (decode + analysis)"])
    route = statistics.median(v[0] for v in rows["route path (WebM upload)"])
    print(f"decide / baseline = {full / base:.1f}x; route / baseline = {route / base:.1f}x; goal <= 3 s wall: "
          f"{'met' if route <= 3.0 else 'NOT met'} ({route:.2f} s on the route path); verdict live={verdict.live} "
          f"(the back-and-forth clip answers no challenge: timing only)")


if __name__ == "__main__":
    main()
