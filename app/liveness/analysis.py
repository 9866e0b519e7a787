"""From frames to per-frame measures, action events and identity samples (section 6.2's "response calculation",
done with landmarks). Thresholds and their sources: docs/liveness.md."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from app.liveness import measures
from app.liveness.tracker import DlibFaceTracker, FaceObservation, FaceTracker
from app.liveness.video import Video

ACTIONS = ("blink", "open_mouth", "turn_left", "turn_right")


@dataclass(frozen=True, slots=True)
class Thresholds:
    blink_depth: float = 0.28  # EAR below (1 - depth) x its local median (+-0.4 s): eyes closing
    blink_max_s: float = 0.5  # longer closures are not blinks
    scale_tolerance: float = 0.12  # nose-length/eye-width may change this much at a blink or mouth opening
    mouth_rise: float = 0.12  # inner-lip gap / width above the video's closed-mouth level (10th percentile)
    mouth_min: float = 0.18  # and above this absolute level
    mouth_hold_s: float = 0.1
    turn_rise: float = 0.45  # nose offset (-1..1) away from the video's median pose
    turn_min: float = 0.5  # and beyond this absolute offset (about 30 degrees)
    turn_hold_s: float = 0.1
    # back near the median pose this long (>= 3 frames) before a turn ends: prompts come seconds apart, so a
    # shorter return is a tracking glitch inside one turn, not two turns
    turn_back_s: float = 0.25
    turn_parallax: float = 0.04  # homography RMS (eye-corner distances) at a turn's peak: not a plane
    encode_every_s: float = 2.0
    cut_jump: float = 0.35  # landmark centroid jump between frames, in eye-corner distances: a cut


@dataclass(frozen=True, slots=True)
class Event:
    action: str
    at_s: float  # onset
    frame: int  # the peak frame
    strength: float


@dataclass
class VideoAnalysis:
    fps: float
    n_frames: int
    frame_size: tuple[int, int]
    faces: list[FaceObservation | None]
    ear: np.ndarray
    mouth: np.ndarray
    nose: np.ndarray
    yaw_deg: np.ndarray
    vscale: np.ndarray
    events: list[Event]
    cuts: list[int]
    encoded_frames: list[int] = field(default_factory=list)
    encodings: np.ndarray | None = None
    face_distances: np.ndarray | None = None  # each sample's distance to the reference (the first samples' mean)
    same_person_distance: float = 0.6

    @property
    def duration_s(self) -> float:
        return self.n_frames / self.fps

    @property
    def face_fraction(self) -> float:
        return sum(f is not None for f in self.faces) / max(self.n_frames, 1)

    def longest_gap_s(self) -> float:
        longest = run = 0
        for face in self.faces:
            run = run + 1 if face is None else 0
            longest = max(longest, run)
        return longest / self.fps

    @property
    def same_face(self) -> bool:
        return self.face_distances is not None and len(self.face_distances) > 0 and bool(
            np.all(self.face_distances <= self.same_person_distance))


def _rolling_median(x: np.ndarray, half: int) -> np.ndarray:
    out = np.empty_like(x)
    for i in range(len(x)):
        window = x[max(0, i - half): i + half + 1]
        window = window[~np.isnan(window)]
        out[i] = np.median(window) if len(window) else np.nan
    return out


def _median3(x: np.ndarray) -> np.ndarray:
    if len(x) < 3:
        return x.copy()
    padded = np.concatenate([x[:1], x, x[-1:]])
    return np.nanmedian(np.stack([padded[:-2], padded[1:-1], padded[2:]]), axis=0)


def _runs(mask: np.ndarray) -> list[tuple[int, int]]:
    """[start, end) of each run of True."""
    runs, start = [], None
    for i, m in enumerate(mask):
        if m and start is None:
            start = i
        elif not m and start is not None:
            runs.append((start, i))
            start = None
    if start is not None:
        runs.append((start, len(mask)))
    return runs


def detect_events(a: VideoAnalysis, th: Thresholds = Thresholds()) -> list[Event]:
    fps = a.fps
    events: list[Event] = []
    half = max(1, int(round(0.4 * fps)))
    # blink: a short, deep dip of the EAR below its local level, the face's shape unchanged (eq. 1, S&C 2016)
    local_ear = _rolling_median(a.ear, half)
    local_scale = _rolling_median(a.vscale, half)
    shape_ok = np.abs(a.vscale / local_scale - 1.0) <= th.scale_tolerance
    closed = (a.ear < (1.0 - th.blink_depth) * local_ear) & shape_ok
    for s, e in _runs(np.nan_to_num(closed, nan=0).astype(bool)):
        if (e - s) / fps <= th.blink_max_s and s > 0 and e < a.n_frames:
            peak = s + int(np.nanargmin(a.ear[s:e]))
            events.append(Event("blink", s / fps, peak, float(1 - a.ear[peak] / local_ear[peak])))
    # open mouth: the inner-lip gap rises well above the video's closed level and stays there
    mouth = _median3(a.mouth)
    if np.any(~np.isnan(mouth)):
        closed_level = float(np.nanpercentile(mouth, 10))
        scale0 = float(np.nanmedian(a.vscale))
        open_ = (mouth > closed_level + th.mouth_rise) & (mouth > th.mouth_min) & (
            np.abs(a.vscale / scale0 - 1.0) <= th.scale_tolerance)
        release = mouth < closed_level + th.mouth_rise / 2  # hysteresis: must close before opening again
        armed = True
        run_start = None
        for i in range(a.n_frames):
            if not armed:
                if release[i]:
                    armed = True
                continue
            if open_[i]:
                run_start = i if run_start is None else run_start
                if i - run_start + 1 >= max(2, th.mouth_hold_s * fps):
                    events.append(Event("open_mouth", run_start / fps, i, float(mouth[i] - closed_level)))
                    armed, run_start = False, None
            else:
                run_start = None
    # turns: the nose moves along the eye line away from the median pose, with parallax (not a flat picture)
    nose = _median3(a.nose)
    if np.any(~np.isnan(nose)):
        pose0 = float(np.nanmedian(nose))
        settle = max(3, int(round(th.turn_back_s * fps)))
        for action, sign in (("turn_left", 1.0), ("turn_right", -1.0)):
            away = (sign * (nose - pose0) >= th.turn_rise) & (sign * nose >= th.turn_min)
            back = sign * (nose - pose0) < th.turn_rise / 3  # hysteresis: back near the median pose
            i = 0
            while i < a.n_frames:
                if not away[i]:
                    i += 1
                    continue
                # the turn ends when the nose stays back for turn_back_s: the tracker loses a turned face's
                # landmarks for a frame or two, which must not split one turn into two
                j = i
                while j < a.n_frames and not back[j: j + settle].all():
                    j += 1
                run = np.where(away[i:j])[0] + i
                if len(run) >= max(2, th.turn_hold_s * fps):
                    peak = int(run[np.nanargmax(sign * nose[run])])
                    # the reference: the last frame before the turn at the median pose
                    before = [k for k in range(i - 1, -1, -1) if a.faces[k] is not None and back[k]]
                    reference = before[0] if before else None
                    parallax = (measures.planarity_residual(a.faces[reference].landmarks, a.faces[peak].landmarks)
                                if reference is not None else float("nan"))
                    if parallax >= th.turn_parallax:
                        events.append(Event(action, i / fps, peak, float(parallax)))
                i = j + 1
    events.sort(key=lambda ev: ev.at_s)
    return events


def _cuts(faces: list[FaceObservation | None], th: Thresholds) -> list[int]:
    cuts = []
    for i in range(1, len(faces)):
        a, b = faces[i - 1], faces[i]
        if (a is None) != (b is None):
            cuts.append(i)
        elif a is not None and b is not None:
            iod = max(np.linalg.norm(b.landmarks[36] - b.landmarks[45]), 1.0)
            jump = np.linalg.norm(a.landmarks.mean(axis=0) - b.landmarks.mean(axis=0)) / iod
            size = np.linalg.norm(a.landmarks[36] - a.landmarks[45]) / iod
            if jump > th.cut_jump or not 0.8 < size < 1.25:
                cuts.append(i)
    return cuts


def _encoding_frames(a: VideoAnalysis, th: Thresholds) -> list[int]:
    """One face per `encode_every_s`, and one per stretch between cuts (the landmarks move continuously within
    a stretch, so a different person needs a cut or a slow blend, which the periodic samples catch); each
    the most frontal face the detector found there, else any face."""
    present = [i for i, f in enumerate(a.faces) if f is not None]
    if not present:
        return []
    pose0 = float(np.nanmedian(a.nose))

    def best(frames: list[int]) -> int | None:
        # a face turned away encodes poorly (dlib's encoder is trained on near-frontal faces): skip those
        found = [i for i in frames if a.faces[i].detected and abs(a.nose[i] - pose0) < 0.3]
        return min(found, key=lambda i: abs(a.nose[i] - pose0)) if found else None

    step = max(1, int(round(th.encode_every_s * a.fps)))
    bounds = sorted({0, a.n_frames, *a.cuts, *range(0, a.n_frames, step)})
    chosen = {best([i for i in present if lo <= i < hi]) for lo, hi in zip(bounds, bounds[1:], strict=False)}
    chosen.discard(None)
    return sorted(chosen) or [present[0]]


def analyse(video: Video, tracker: FaceTracker | None = None, th: Thresholds = Thresholds(),
            identity: bool = True) -> VideoAnalysis:
    tracker = tracker or default_tracker()
    faces = tracker.track(video.frames)
    n = len(video.frames)
    size = video.frames[0].shape[:2]
    ear, mouth, nose, yaw, vscale = (np.full(n, np.nan) for _ in range(5))
    for i, face in enumerate(faces):
        if face is None:
            continue
        p = face.landmarks
        ear[i] = measures.eyes_ear(p)
        mouth[i] = measures.mouth_opening(p)
        nose[i] = measures.nose_offset(p)
        yaw[i] = measures.head_yaw(p, size)
        vscale[i] = measures.vertical_scale(p)
    a = VideoAnalysis(video.fps, n, size, faces, ear, mouth, nose, yaw, vscale, [], _cuts(faces, th),
                      same_person_distance=tracker.same_person_distance)
    if any(f is not None for f in faces):
        a.events = detect_events(a, th)
    if identity:
        a.encoded_frames = _encoding_frames(a, th)
        if a.encoded_frames:
            enc = np.array([tracker.encode(video.frames[i], faces[i]) for i in a.encoded_frames])
            # the reference: the samples of the first stretch only (before any cut, at most 3), so that a
            # second person after a splice cannot pull the reference toward themselves
            first_cut = min([c for c in a.cuts if c > a.encoded_frames[0]], default=a.n_frames)
            first = [k for k, i in enumerate(a.encoded_frames) if i < first_cut][:3] or [0]
            reference = enc[first].mean(axis=0)
            a.encodings = enc
            a.face_distances = np.linalg.norm(enc - reference, axis=1)
    return a


_TRACKER: FaceTracker | None = None


def default_tracker() -> FaceTracker:
    global _TRACKER  # noqa: PLW0603 - one loaded model set per process (the 68-point model is 100 MB)
    if _TRACKER is None:
        _TRACKER = DlibFaceTracker()
    return _TRACKER
