"""The modern method: dlib's ResNet face embedding with condition-matched enrolment templates.

dlib's ``dlib_face_recognition_resnet_model_v1`` (a 29-layer ResNet, 128-D output; 99.38 % on LFW
per its author) from PyPI ``face_recognition_models`` (CC0), run by ``dlib-bin``. A face is located
(``locate_face``), aligned to a 150 x 150 chip by its 5 landmarks and embedded; faces compare by
Euclidean distance (dlib's same-person threshold is 0.6).

A network trained on whole, sharp faces meets a probe with half the face hidden, dark glasses, a scarf
or 16 pixels across. Instead of comparing that probe with the enrolled photo as it is, the enrolled
photo is degraded the same way and embedded again ("condition-matched template"; computed once per
enrolled photo and condition, at enrolment). A probe's condition is estimated from the probe itself:
``hidden_part`` finds large featureless regions (a black or flat occluder) and says which part of the
face they cover; ``effective_width`` finds the lowest resolution that explains the image. The probe's
distance to a person is the mean of its distance to the clean template and to the matched one
(``FUSION``; docs/faces.md gives the measurements behind these choices).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import cv2
import numpy as np

from . import dlib_models as models
from .locate import FaceLocation, locate_face

CHIP = 150  # dlib's input size
CHIP_PADDING = 0.25  # dlib's default margin around the 5-point alignment
OCCLUSIONS = ("left_hidden", "right_hidden", "eyes_hidden", "lower_hidden")
EYE_BAND = 0.35  # the eye band's half height in eye distances (as the test sets' sunglasses)
FLAT_STD = 1.0  # grey levels: a pixel whose 7 x 7 neighbourhood varies less is featureless
FLAT_MIN_AREA = 0.04  # of the image: smaller featureless regions are ignored
COVERED = 0.6  # a face part more than this share featureless is taken as hidden
EYE_ROWS = (0.15, 0.45)  # the eye band's rows in a face box (dlib's boxes put the eyes at 0.30)
LOWER_FROM = 0.65  # the lower face's first row in a face box (the nose base is at about 0.6)
RESOLUTION_WIDTHS = (12, 16, 24)  # face widths (pixels) a low-resolution probe is matched at
# (width, test width, change): a probe is taken as ``width`` pixels wide when resampling it through
# ``test width`` changes it by less than ``change`` grey levels on average; tried in this order.
# Measured on ORL persons 4, 8, ..., 40, images 2, 5, 8 (docs/faces.md).
RESOLUTION_TESTS = ((12, 16, 1.75), (16, 24, 1.35), (24, 48, 1.0))
FUSION = "mean"  # "mean" of clean and matched distances, or "matched" alone


def available() -> bool:
    return models.available()


def _rgb(image: np.ndarray) -> np.ndarray:
    return np.ascontiguousarray(cv2.cvtColor(image, cv2.COLOR_GRAY2RGB) if image.ndim == 2 else image)


def chip(image: np.ndarray, location: FaceLocation) -> np.ndarray:
    """The 150 x 150 RGB face chip dlib's network expects, aligned by the 5 landmarks."""
    import dlib

    x, y, w, h = location.box
    rect = dlib.rectangle(int(x), int(y), int(x + w), int(y + h))
    points = location.landmarks
    parts = [dlib.point(int(round(px)), int(round(py))) for px, py in points]
    shape = dlib.full_object_detection(rect, parts)
    return np.asarray(dlib.get_face_chip(_rgb(image), shape, CHIP, CHIP_PADDING))


def embed(image: np.ndarray, location: FaceLocation | None = None) -> np.ndarray:
    """The 128-D embedding of the face in ``image`` (located first unless ``location`` is given)."""
    location = location or locate_face(image)
    if location.landmarks is None:
        raise RuntimeError("the dlib models are not installed")
    return np.asarray(models.embedder().compute_face_descriptor(chip(image, location)), dtype=float)


# --- conditions ------------------------------------------------------------------------------------

def _nose_y(location: FaceLocation) -> float:
    if location.landmarks is not None:
        return float(location.landmarks[4, 1])
    eyes = location.eyes
    return float(eyes[:, 1].mean() + 0.6 * np.linalg.norm(eyes[1] - eyes[0]))


def part_masks(shape: tuple[int, int], location: FaceLocation) -> dict[str, np.ndarray]:
    """Where each occlusion lies on this face: image-left or -right of the eye midpoint, the band over
    the eyes, everything below the base of the nose."""
    h, w = shape
    ys, xs = np.mgrid[0:h, 0:w]
    mid_x, line = location.eye_midpoint
    distance = float(np.linalg.norm(location.eyes[1] - location.eyes[0]))
    return {
        "left_hidden": xs < mid_x,
        "right_hidden": xs >= mid_x,
        "eyes_hidden": np.abs(ys - line) <= EYE_BAND * distance,
        "lower_hidden": ys >= _nose_y(location),
    }


def occlude(image: np.ndarray, location: FaceLocation, occlusion: str) -> np.ndarray:
    out = np.array(image, copy=True)
    out[part_masks(image.shape[:2], location)[occlusion]] = 0
    return out


def at_face_width(image: np.ndarray, location: FaceLocation, face_width: float) -> np.ndarray:
    """``image`` as if its face had been ``face_width`` pixels wide, brought back to full size."""
    h, w = image.shape[:2]
    scale = min(1.0, face_width / max(location.box[2], 1))
    size = (max(2, round(w * scale)), max(2, round(h * scale)))
    small = cv2.resize(image, size, interpolation=cv2.INTER_AREA)
    return cv2.resize(small, (w, h), interpolation=cv2.INTER_CUBIC)


def featureless(image: np.ndarray) -> np.ndarray:
    """Pixels inside large regions with (almost) no texture: an occluder rather than skin or hair."""
    grey = image.astype(np.float32)
    mean = cv2.blur(grey, (7, 7))
    std = np.sqrt(np.maximum(cv2.blur(grey * grey, (7, 7)) - mean * mean, 0))
    flat = (std < FLAT_STD).astype(np.uint8)
    _, labels, stats, _ = cv2.connectedComponentsWithStats(flat, connectivity=4)
    big = np.flatnonzero(stats[:, cv2.CC_STAT_AREA] >= FLAT_MIN_AREA * flat.size)
    return np.isin(labels, big[big > 0]) & (flat > 0)


def box_parts(shape: tuple[int, int], location: FaceLocation) -> dict[str, np.ndarray]:
    """The occlusions' places by the face box alone: on a probe with half the face or the eyes hidden
    the landmarks (and so ``part_masks``) are unreliable, the box much less so."""
    h, w = shape
    ys, xs = np.mgrid[0:h, 0:w]
    x, y, bw, bh = location.box
    inside = (xs >= x) & (xs < x + bw) & (ys >= y) & (ys < y + bh)
    rel_y = (ys - y) / max(bh, 1)
    return {
        "left_hidden": inside & (xs < x + bw / 2),
        "right_hidden": inside & (xs >= x + bw / 2),
        "eyes_hidden": inside & (rel_y >= EYE_ROWS[0]) & (rel_y < EYE_ROWS[1]),
        "lower_hidden": inside & (rel_y >= LOWER_FROM),
    }


def hidden_part(image: np.ndarray, location: FaceLocation) -> str | None:
    """The face part most covered by featureless regions, if more than ``COVERED`` of it is."""
    flat = featureless(image)
    if not flat.any():
        return None
    # Each part placed two ways (by the landmarks and by the box); the better-covered place counts.
    by_marks, by_box = part_masks(image.shape[:2], location), box_parts(image.shape[:2], location)
    cover = {name: max(float(flat[m].mean()) if m.any() else 0.0 for m in (by_marks[name], by_box[name]))
             for name in OCCLUSIONS}
    best = max(cover, key=cover.get)
    return best if cover[best] > COVERED else None


def effective_width(image: np.ndarray, location: FaceLocation) -> int | None:
    """The face width in ``RESOLUTION_WIDTHS`` that the image's detail amounts to (None: sharp).

    Resampling an image through a width it already lacks the detail for changes it little.
    """
    grey = image.astype(np.float32)
    for width, test, change in RESOLUTION_TESTS:
        if test >= location.box[2]:
            continue
        if np.abs(at_face_width(image, location, test).astype(np.float32) - grey).mean() < change:
            return width
    return None


def conditions_of(image: np.ndarray, location: FaceLocation) -> tuple[str, ...]:
    """The probe's estimated conditions, as template keys ("eyes_hidden", "width16", ...)."""
    found = []
    part = hidden_part(image, location)
    if part:
        found.append(part)
    width = effective_width(image, location)
    if width:
        found.append(f"width{width}")
    return tuple(found)


TEMPLATE_CONDITIONS = ("clean", *OCCLUSIONS, *(f"width{w}" for w in RESOLUTION_WIDTHS))


def template_image(image: np.ndarray, location: FaceLocation, condition: str) -> np.ndarray:
    if condition == "clean":
        return image
    if condition in OCCLUSIONS:
        return occlude(image, location, condition)
    return at_face_width(image, location, int(condition[5:]))


@dataclass
class Templates:
    """One enrolled photo's embeddings: clean and under each condition (``TEMPLATE_CONDITIONS``)."""

    vectors: dict[str, np.ndarray] = field(default_factory=dict)

    @classmethod
    def enrol(cls, image: np.ndarray, location: FaceLocation | None = None) -> Templates:
        location = location or locate_face(image)
        vectors = {"clean": embed(image, location)}
        for condition in TEMPLATE_CONDITIONS[1:]:
            # The degraded photo is located again, as a probe in that condition will be.
            vectors[condition] = embed(template_image(image, location, condition))
        return cls(vectors)


@dataclass(frozen=True)
class Probe:
    vector: np.ndarray
    conditions: tuple[str, ...]
    location: FaceLocation


def probe(image: np.ndarray) -> Probe:
    location = locate_face(image)
    return Probe(embed(image, location), conditions_of(image, location), location)


def distance(probe_: Probe, templates: Templates, fusion: str = FUSION) -> float:
    """The probe's distance to one enrolled photo: clean, or fused with the condition-matched ones."""
    clean = float(np.linalg.norm(probe_.vector - templates.vectors["clean"]))
    matched = [float(np.linalg.norm(probe_.vector - templates.vectors[c]))
               for c in probe_.conditions if c in templates.vectors]
    if not matched:
        return clean
    if fusion == "matched":
        return float(np.mean(matched))
    return float(np.mean([clean, *matched]))
