"""Per-frame face, 68 landmarks and a face encoding, behind one small interface.

`FaceTracker` is what the rest of app/liveness uses; `DlibFaceTracker` is the implementation that ships
today (dlib's HOG detector and ResNet face encoder as app/faces loads them, and the 68-point shape
predictor of the ``face-recognition-models`` wheel).
"""

from __future__ import annotations

import importlib.resources
from dataclasses import dataclass
from functools import cache
from typing import Protocol

import numpy as np

# 68-point (iBUG 300-W) index ranges; the analysis names points by these.
JAW = slice(0, 17)
RIGHT_EYE = slice(36, 42)  # the subject's right eye: image left in an unmirrored picture
LEFT_EYE = slice(42, 48)
MOUTH_INNER = slice(60, 68)


@dataclass(frozen=True, slots=True)
class FaceObservation:
    """One frame's face: box (x, y, w, h) in pixels, 68 x 2 landmarks, and how it was found."""

    box: tuple[int, int, int, int]
    landmarks: np.ndarray
    detected: bool  # True: the detector found it in this frame; False: carried from the last frame's landmarks


class FaceTracker(Protocol):
    def track(self, frames: list[np.ndarray]) -> list[FaceObservation | None]:
        """One observation (or None: no face) per BGR frame, in order."""

    def encode(self, frame: np.ndarray, face: FaceObservation) -> np.ndarray:
        """An identity vector; same person when the Euclidean distance is below `same_person_distance`."""

    @property
    def same_person_distance(self) -> float: ...


def _model_path(name: str) -> str:
    return str(importlib.resources.files("face_recognition_models") / "models" / name)


@cache
def _dlib_models():  # noqa: ANN202
    """The detector and the ResNet encoder are app/faces's own loaded copies (one per process, 22 MB for the
    encoder); the 68-point predictor (100 MB) is liveness's alone (app/faces uses the 5-point one)."""
    import dlib

    from app.faces import dlib_models as faces_models

    predictor = faces_models.locked(dlib.shape_predictor(_model_path("shape_predictor_68_face_landmarks.dat")))
    return faces_models.detector(), predictor, faces_models.embedder()


def _points(shape) -> np.ndarray:  # noqa: ANN001
    return np.array([(p.x, p.y) for p in shape.parts()], dtype=np.float64)


class DlibFaceTracker:
    """Detect every `detect_every` frames (on a grey frame scaled to `detect_width`), and in between place
    the shape predictor on the box the previous frame's landmarks give; a face the detector loses (a turned
    head) is carried for up to `carry_frames` frames. The encoder is dlib's 128-d ResNet (LFW 99.38 %),
    whose authors' same-person threshold is 0.6."""

    same_person_distance = 0.6

    def __init__(self, detect_every: int = 6, detect_width: int = 360, carry_frames: int = 15,
                 cut_level: float = 18.0) -> None:
        self.detect_every = detect_every
        self.cut_level = cut_level
        self.detect_width = detect_width
        self.carry_frames = carry_frames

    def _detect(self, grey: np.ndarray):  # noqa: ANN202
        import cv2
        import dlib

        detector, _, _ = _dlib_models()
        scale = min(1.0, self.detect_width / grey.shape[1])
        small = grey if scale == 1.0 else cv2.resize(grey, None, fx=scale, fy=scale, interpolation=cv2.INTER_AREA)
        # faces under ~80 px are missed by the HOG window: upsample small frames once
        upsample = 1 if small.shape[1] < 480 and scale == 1.0 and grey.shape[1] < 480 else 0
        rects = detector(small, upsample)
        if not rects:
            return None
        r = max(rects, key=lambda q: q.area())
        return dlib.rectangle(int(r.left() / scale), int(r.top() / scale), int(r.right() / scale), int(r.bottom() / scale))

    def track(self, frames: list[np.ndarray]) -> list[FaceObservation | None]:
        import cv2
        import dlib

        _, predictor, _ = _dlib_models()
        out: list[FaceObservation | None] = []
        previous: np.ndarray | None = None
        box_from_points: tuple[float, float, float, float] | None = None  # detector box relative to landmark box
        carried = 0
        thumb_before: np.ndarray | None = None
        for i, frame in enumerate(frames):
            grey = frame if frame.ndim == 2 else cv2.cvtColor(frame, cv2.COLOR_BGR2GRAY)
            thumb = cv2.resize(grey, (64, 36), interpolation=cv2.INTER_AREA).astype(np.int16)
            # a cut (spliced video, a swapped face): never carry landmarks across it
            cut = thumb_before is not None and float(np.mean(np.abs(thumb - thumb_before))) > self.cut_level
            thumb_before = thumb
            if cut:
                previous = None
            rect = None
            detected = False
            if previous is None or i % self.detect_every == 0:
                rect = self._detect(grey)
                detected = rect is not None
            if rect is None and previous is not None and box_from_points is not None and carried < self.carry_frames:
                x0, y0 = previous.min(axis=0)
                x1, y1 = previous.max(axis=0)
                w, h = x1 - x0, y1 - y0
                fx, fy, fw, fh = box_from_points
                rect = dlib.rectangle(int(x0 + fx * w), int(y0 + fy * h), int(x0 + (fx + fw) * w), int(y0 + (fy + fh) * h))
                carried += 1
            if rect is None:
                out.append(None)
                previous = None
                continue
            points = _points(predictor(grey, rect))
            if detected:
                carried = 0
                x0, y0 = points.min(axis=0)
                x1, y1 = points.max(axis=0)
                w, h = max(x1 - x0, 1.0), max(y1 - y0, 1.0)
                box_from_points = ((rect.left() - x0) / w, (rect.top() - y0) / h, rect.width() / w, rect.height() / h)
            previous = points
            out.append(FaceObservation((rect.left(), rect.top(), rect.width(), rect.height()), points, detected))
        return out

    def encode(self, frame: np.ndarray, face: FaceObservation) -> np.ndarray:
        import cv2
        import dlib

        _, predictor, encoder = _dlib_models()
        rgb = cv2.cvtColor(frame, cv2.COLOR_BGR2RGB) if frame.ndim == 3 else cv2.cvtColor(frame, cv2.COLOR_GRAY2RGB)
        x, y, w, h = face.box
        shape = predictor(rgb, dlib.rectangle(x, y, x + w, y + h))
        return np.asarray(encoder.compute_face_descriptor(rgb, shape), dtype=np.float64)
