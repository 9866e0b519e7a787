"""Real answers for the API and browser tests: head_turns.gif's segments (a real woman turning her head),
put together in a challenge's order, written as a browser would send them (WebM VP8) or as MP4."""

from __future__ import annotations

import tempfile
from pathlib import Path

import numpy as np

from app.liveness import evaluation

TURNS = "head_turns.gif"
ORDER = ("turn_left", "turn_right", "turn_left", "turn_right")  # a challenge the rules allow with turns alone
AVAILABLE = (evaluation.DATASETS / "video" / TURNS).exists()


def frames(actions: tuple[str, ...] = ORDER) -> tuple[list[np.ndarray], float]:
    return evaluation._assemble(TURNS, actions), evaluation._source(TURNS).fps


def encode(video_frames: list[np.ndarray], fps: float, kind: str = "webm") -> bytes:
    import cv2

    path = Path(tempfile.mkdtemp()) / f"answer.{kind}"
    fourcc = cv2.VideoWriter_fourcc(*("VP80" if kind == "webm" else "mp4v"))
    h, w = video_frames[0].shape[:2]
    writer = cv2.VideoWriter(str(path), fourcc, fps, (w, h))
    for frame in video_frames:
        writer.write(frame)
    writer.release()
    data = path.read_bytes()
    path.unlink()
    return data


def still_jpeg(index: int = 30) -> bytes:
    """One real frame of the same woman, as a record's photo."""
    import cv2

    ok, buf = cv2.imencode(".jpg", evaluation._source(TURNS).frames[index], [cv2.IMWRITE_JPEG_QUALITY, 92])
    assert ok
    return buf.tobytes()
