"""Decoding caps: an upload above 30 frames a second keeps at most 30 (by its frames' timestamps), its
duration unchanged."""

from __future__ import annotations

import tempfile
from pathlib import Path

import numpy as np

from app.liveness.video import read_video


def test_a_60_fps_webm_keeps_30_frames_a_second_and_its_duration() -> None:
    import cv2

    path = Path(tempfile.mkdtemp()) / "sixty.webm"
    writer = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*"VP80"), 60, (320, 240))
    for i in range(120):
        writer.write(np.full((240, 320, 3), (i * 2) % 255, np.uint8))
    writer.release()
    full, capped = read_video(path), read_video(path, max_fps=30)
    assert len(full.frames) == 120 and abs(full.duration_s - 2.0) < 0.05
    assert len(capped.frames) == 60 and abs(capped.fps - 30) < 0.5 and abs(capped.duration_s - 2.0) < 0.05
    # the kept frames are every other one, in order
    assert [int(f[0, 0, 0]) for f in capped.frames[:3]] == [int(f[0, 0, 0]) for f in full.frames[0:6:2]]
