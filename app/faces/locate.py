"""Face finding and eye location (Algorithm 1 steps 1-2; the eye line of section 5.3).

The thesis uses OpenCV's Haar cascades. OpenCV 5 (pinned here) no longer has them in the main
package (``CascadeClassifier`` moved to contrib, and no wheel ships the cascade files), so faces are
found by dlib's HOG frontal-face detector and the eyes by its 5-point landmark model. ORL images are
already tight crops in which the detector misses 12 of 400 faces: the image is then tried again with
a replicated border (finds 8 more), and after that the whole image is taken as the face, with the eyes
at their mean ORL positions. Without dlib every image takes that last path (``found_by`` says which).
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from . import dlib_models as models

# Mean eye centres over ORL (dlib landmarks, 388 faces), as fractions of the width and height of the
# whole image and of a detector box; used when no face or no landmarks are found.
EYES_IN_IMAGE = ((0.302, 0.469), (0.666, 0.473))
EYES_IN_BOX = ((0.295, 0.302), (0.723, 0.308))
BOX_WIDTH_IN_IMAGE = 0.858  # a detector box's side over the ORL image width
PAD = 0.25  # border added, as a fraction of the image side, for a second detection on tight crops


@dataclass(frozen=True)
class FaceLocation:
    box: tuple[int, int, int, int]  # x, y, w, h in the image
    eyes: np.ndarray  # (2, 2): the image-left eye centre, then the image-right one (x, y)
    landmarks: np.ndarray | None  # dlib's 5 points (x, y) when found
    found_by: str  # "detector" | "detector_padded" | "whole_image"

    @property
    def eye_midpoint(self) -> np.ndarray:
        return self.eyes.mean(axis=0)


def _rgb(image: np.ndarray) -> np.ndarray:
    return cv2.cvtColor(image, cv2.COLOR_GRAY2RGB) if image.ndim == 2 else image


def _grey(image: np.ndarray) -> np.ndarray:
    return cv2.cvtColor(image, cv2.COLOR_BGR2GRAY) if image.ndim == 3 else image


def detect_faces(image: np.ndarray) -> list[tuple[int, int, int, int]]:
    """Every face dlib's HOG detector finds (upsampled once: faces down to about 40 px), largest first."""
    if not models.available():
        return []
    found = models.detector()(_grey(image), 1)
    boxes = [(d.left(), d.top(), d.width(), d.height()) for d in found]
    return sorted(boxes, key=lambda b: -b[2] * b[3])


def landmarks(image: np.ndarray, box: tuple[int, int, int, int]) -> np.ndarray:
    """dlib's 5 points inside ``box``: two corners of each eye, then the base of the nose."""
    import dlib

    x, y, w, h = box
    shape = models.landmarks5()(_grey(image), dlib.rectangle(int(x), int(y), int(x + w), int(y + h)))
    return np.array([[shape.part(k).x, shape.part(k).y] for k in range(5)], dtype=float)


def eyes_from_landmarks(points: np.ndarray) -> np.ndarray:
    centres = np.array([points[0:2].mean(axis=0), points[2:4].mean(axis=0)])
    return centres[np.argsort(centres[:, 0])]


def locate_face(image: np.ndarray) -> FaceLocation:
    """The largest face and its eyes; a tightly cropped face (ORL) falls back as the module says."""
    grey = _grey(image)
    h, w = grey.shape
    boxes = detect_faces(grey)
    found_by = "detector"
    if not boxes:
        pad = int(round(PAD * max(h, w)))
        padded = cv2.copyMakeBorder(grey, pad, pad, pad, pad, cv2.BORDER_REPLICATE)
        boxes = [(x - pad, y - pad, bw, bh) for x, y, bw, bh in detect_faces(padded)]
        found_by = "detector_padded"
    if boxes:
        box = boxes[0]
        points = landmarks(grey, box)
        return FaceLocation(box, eyes_from_landmarks(points), points, found_by)
    # The whole image is the face: a detector-like box placed from the mean eye positions, in which
    # the landmark model still finds this face's own eyes.
    eyes = np.array(EYES_IN_IMAGE) * [w, h]
    side = BOX_WIDTH_IN_IMAGE * w
    left = eyes[0, 0] - EYES_IN_BOX[0][0] * side
    top = eyes[:, 1].mean() - EYES_IN_BOX[0][1] * side
    box = (int(round(left)), int(round(top)), int(round(side)), int(round(side)))
    if not models.available():
        return FaceLocation(box, eyes, None, "whole_image")
    points = landmarks(grey, box)
    return FaceLocation(box, eyes_from_landmarks(points), points, "whole_image")
