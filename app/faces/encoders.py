"""A photo's faces and the features each face method stores (enrolment), and the same for a probe.

Faces: dlib's HOG detector on the photo, then on the photo with a replicated border (tight crops); a
photo at most ``CROP_SIDE`` px on its longer side in which neither finds a face is taken as an
already cropped face (ORL, a CCTV crop), placed as ``locate.locate_face`` places it. A larger photo
with no face found has none. Photos are worked on at most ``WORK_SIDE`` px on their longer side (HOG
upsampled on a 12-megapixel photo costs seconds); boxes are given back in the photo's own pixels.

Features (``FEATURES``), one matrix per photo and feature, its rows named by ``parts``:
- ``embedding``: the dlib ResNet templates of ``embedding.Templates`` (clean and each condition), 128-D;
- ``roi``: the eye-placed 64 x 80 ROI of section 5.2 (uint8), which ``pca`` and ``half_pca`` fit on;
- ``sift``: the SIFT descriptors of the eyes, nose and mouth windows of the eye-aligned face (5.3).
"""

from __future__ import annotations

from dataclasses import dataclass
from importlib.metadata import PackageNotFoundError, version

import cv2
import numpy as np

from . import components, dlib_models, embedding, half_face
from .locate import FaceLocation, detect_faces, eyes_from_landmarks, landmarks, locate_face

CROP_SIDE = 256
WORK_SIDE = 1000
CROP_MARGIN = 0.5  # the enrolment templates' crop: the face box and half a box side each way


def _package_version(name: str) -> str:
    try:
        return version(name)
    except PackageNotFoundError:
        return "absent"


def model_versions() -> dict[str, tuple[str, str]]:
    """(model name, version) per feature: a stored encoding of another version is re-encoded."""
    return {
        "embedding": (f"dlib_face_recognition_resnet_model_v1, {len(embedding.TEMPLATE_CONDITIONS)} matched templates",
                      f"{_package_version('face_recognition_models')}+dlib{_package_version('dlib-bin')}+t1"),
        "roi": (f"eye-placed ROI {half_face.CROP[0]}x{half_face.CROP[1]}, {half_face.ROI_WIDTH} eye distances",
                "1"),
        "sift": ("OpenCV SIFT on eyes/nose/mouth windows of the eye-aligned 200x200 face",
                 f"opencv{cv2.__version__}+w1"),
    }


FEATURES = ("embedding", "roi", "sift")


@dataclass(frozen=True)
class Encoded:
    parts: list[list]  # [[name, rows], ...]
    matrix: np.ndarray  # (rows, dim)


@dataclass(frozen=True)
class FoundFaces:
    """Every face found in a photo (working-image coordinates), largest first, and how."""

    work: np.ndarray  # the grey working image
    scale: float  # working pixels per photo pixel
    locations: list[FaceLocation]

    def box_in_photo(self, k: int) -> list[int]:
        x, y, w, h = self.locations[k].box
        height, width = self.work.shape
        x0, y0 = max(0, x), max(0, y)
        x1, y1 = min(width, x + w), min(height, y + h)
        return [int(round(v / self.scale)) for v in (x0, y0, x1 - x0, y1 - y0)]

    def boxes(self) -> list[list[int]]:
        return [self.box_in_photo(k) for k in range(len(self.locations))]


def working_image(grey: np.ndarray) -> tuple[np.ndarray, float]:
    side = max(grey.shape)
    if side <= WORK_SIDE:
        return grey, 1.0
    scale = WORK_SIDE / side
    size = (max(1, round(grey.shape[1] * scale)), max(1, round(grey.shape[0] * scale)))
    return cv2.resize(grey, size, interpolation=cv2.INTER_AREA), scale


def _at_box(image: np.ndarray, box: tuple[int, int, int, int], found_by: str) -> FaceLocation:
    if not dlib_models.available():
        return locate_face(image)
    points = landmarks(image, box)
    return FaceLocation(tuple(int(v) for v in box), eyes_from_landmarks(points), points, found_by)


def find_faces(grey: np.ndarray) -> FoundFaces:
    """Every face of a grey photo (see the module docstring for the order of attempts)."""
    work, scale = working_image(grey)
    boxes = detect_faces(work)
    found_by = "detector"
    if not boxes:
        h, w = work.shape
        pad = int(round(0.25 * max(h, w)))
        padded = cv2.copyMakeBorder(work, pad, pad, pad, pad, cv2.BORDER_REPLICATE)
        boxes = [(x - pad, y - pad, bw, bh) for x, y, bw, bh in detect_faces(padded)]
        found_by = "detector_padded"
    if boxes:
        return FoundFaces(work, scale, [_at_box(work, box, found_by) for box in boxes])
    if max(grey.shape) <= CROP_SIDE:
        return FoundFaces(work, scale, [locate_face(work)])
    return FoundFaces(work, scale, [])


PENDING = "+pending"  # a model version's suffix: the embedding holds its clean template only, so far


def encode(work: np.ndarray, location: FaceLocation, features: tuple[str, ...] = FEATURES,
           templates: bool = True) -> dict[str, Encoded]:
    """The stored features of one face (``work`` as ``find_faces`` gave it); ``templates=False``: the
    embedding's clean template only (the condition templates follow, ``service.complete_templates``)."""
    out: dict[str, Encoded] = {}
    if "embedding" in features and embedding.available() and not templates:
        out["embedding"] = Encoded([["clean", 1]], embedding.embed(work, location)[None, :].astype(np.float32))
    elif "embedding" in features and embedding.available():
        # On the face and a margin only: each degraded template is located again, and HOG over a whole
        # 640 x 360 frame costs 0.4 s a time on this machine, over the crop a few ms.
        crop, shifted = face_crop(work, location)
        templates = embedding.Templates.enrol(crop, shifted)
        names = list(embedding.TEMPLATE_CONDITIONS)
        out["embedding"] = Encoded([[n, 1] for n in names],
                                   np.stack([templates.vectors[n] for n in names]).astype(np.float32))
    if "roi" in features:
        roi, _ = half_face.crop_face(work, location)
        out["roi"] = Encoded([["whole", 1]], roi.reshape(1, -1).astype(np.uint8))
    if "sift" in features:
        descriptors = sift_windows(work, location)
        out["sift"] = Encoded([[n, len(d)] for n, d in descriptors.items()],
                              np.concatenate(list(descriptors.values())).astype(np.float32))
    return out


def face_crop(work: np.ndarray, location: FaceLocation, margin: float = CROP_MARGIN) -> tuple[np.ndarray, FaceLocation]:
    """The face's box widened by ``margin`` box sides each way (inside the image), and the location in it."""
    x, y, w, h = location.box
    height, width = work.shape[:2]
    x0, y0 = max(0, int(x - margin * w)), max(0, int(y - margin * h))
    x1, y1 = min(width, int(x + w + margin * w)), min(height, int(y + h + margin * h))
    offset = np.array([x0, y0], dtype=float)
    moved = FaceLocation((x - x0, y - y0, w, h), location.eyes - offset,
                         None if location.landmarks is None else location.landmarks - offset, location.found_by)
    return work[y0:y1, x0:x1], moved


def sift_windows(work: np.ndarray, location: FaceLocation) -> dict[str, np.ndarray]:
    aligned = components.align_face(work, location.eyes)
    return {name: components.sift_descriptors(components.component(aligned, name))
            for name in components.COMPONENTS}


def probe_features(work: np.ndarray, location: FaceLocation):  # noqa: ANN201 - matching.ProbeFeatures
    """A probe face's features for every method, with its conditions estimated from the probe alone."""
    from .matching import ProbeFeatures

    conditions = embedding.conditions_of(work, location)
    vector = embedding.embed(work, location) if location.landmarks is not None else None
    roi, _ = half_face.crop_face(work, location)
    probe = embedding.Probe(vector, conditions, location) if vector is not None else None
    return ProbeFeatures(probe, roi.reshape(-1), sift_windows(work, location), conditions)
