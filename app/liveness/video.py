"""Decoding: a video file (MP4, WebM, GIF: whatever OpenCV's FFmpeg reads) into BGR frames and a frame rate."""

from __future__ import annotations

import os
import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np


class VideoError(ValueError):
    """The bytes are not a video OpenCV can read, or it has no frames."""


@dataclass(frozen=True, slots=True)
class Video:
    frames: list[np.ndarray]
    fps: float

    @property
    def duration_s(self) -> float:
        return len(self.frames) / self.fps

    def times(self) -> np.ndarray:
        return np.arange(len(self.frames)) / self.fps


def read_video(path: str | Path, max_width: int = 640, max_frames: int = 1800, default_fps: float = 30.0,
               max_fps: float | None = None) -> Video:
    """Every frame, scaled down to `max_width` (the analysis needs no more; a 1080p upload costs 9x less);
    with `max_fps`, frames closer than 1/max_fps to the last kept one are dropped (memory: 640x360 is 0.7 MB a frame)."""
    import cv2

    capture = cv2.VideoCapture(str(path))
    if not capture.isOpened():
        raise VideoError("not a readable video")
    fps = capture.get(cv2.CAP_PROP_FPS)
    # MediaRecorder's WebM often declares no rate (0) or a nonsense one (1000): fall back to the timestamps
    frames: list[np.ndarray] = []
    stamps: list[float] = []
    # by the frames' own timestamps, whatever the file declares; a frame without a later stamp is kept
    min_gap = 0.9 / max_fps if max_fps else 0.0
    dropped = False
    try:
        while len(frames) < max_frames:
            ok, frame = capture.read()
            if not ok:
                break
            stamp = capture.get(cv2.CAP_PROP_POS_MSEC) / 1000.0
            if min_gap and stamps and stamps[-1] < stamp < stamps[-1] + min_gap:
                dropped = True
                continue
            stamps.append(stamp)
            if frame.shape[1] > max_width:
                scale = max_width / frame.shape[1]
                frame = cv2.resize(frame, None, fx=scale, fy=scale, interpolation=cv2.INTER_AREA)
            frames.append(frame)
    finally:
        capture.release()
    if not frames:
        raise VideoError("the video has no frames")
    if dropped or not 1.0 <= fps <= 120.0:
        span = stamps[-1] - stamps[0] if len(stamps) > 1 else 0.0
        fps = (len(stamps) - 1) / span if span > 0 else default_fps
    return Video(frames, float(fps))


def read_video_bytes(data: bytes, suffix: str = ".webm", **kwargs) -> Video:  # noqa: ANN003
    """OpenCV reads files, not buffers: the upload goes through a private temporary file."""
    fd, name = tempfile.mkstemp(suffix=suffix)
    try:
        with os.fdopen(fd, "wb") as handle:
            handle.write(data)
        return read_video(name, **kwargs)
    finally:
        os.unlink(name)


def write_video(path: str | Path, frames: list[np.ndarray], fps: float) -> None:
    """MP4 (mp4v), for attack material and tests."""
    import cv2

    h, w = frames[0].shape[:2]
    writer = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*"mp4v"), fps, (w, h))
    for frame in frames:
        writer.write(frame if frame.ndim == 3 else cv2.cvtColor(frame, cv2.COLOR_GRAY2BGR))
    writer.release()
