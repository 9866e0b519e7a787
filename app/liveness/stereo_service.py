"""`POST /api/liveness/stereo`: section 6.3 on an uploaded rectified pair.

Landmarks on the left image give the nine vertices of Figure 6.3.5; the disparity (SGBM) gives the eight
summed gradients from the nose tip; the Fisher direction (LDA, eqs. 6.5-6.12) and the nearest projected
training sample decide. Nothing trained ships and no real stereo faces exist offline: the classifier is
fitted on the SYNTHETIC rendered pairs of `stereo.synthetic_dataset` (30 real, 90 fake; seeded, so
`data/stereo_lda.json` is that fit, written by `python -m app.liveness.stereo_service`), and the answer
says so."""

from __future__ import annotations

import json
import threading
from functools import lru_cache
from pathlib import Path

import numpy as np
from sqlalchemy.orm import Session

from app.audit.service import record
from app.auth.principal import Principal
from app.common.images import decode
from app.errors import InvalidInput
from app.liveness import stereo
from app.liveness.schemas import StereoFeatures, StereoOut

TRAINED_ON = "SYNTHETIC rendered pairs (30 textured 3-D faces, 90 flat or bent photos; 10 cm baseline)"
_FIT_LOCK = threading.Lock()


FITTED = Path(__file__).with_name("data") / "stereo_lda.json"


def fit() -> dict:
    """The Fisher direction and the projected training samples, from the seeded synthetic pairs (about a
    minute: 120 renderings and SGBM runs). `python -m app.liveness.stereo_service` writes it to FITTED."""
    feats, _, labels = stereo.synthetic_dataset()
    w = stereo.lda_direction(feats[labels == 0], feats[labels == 1])  # fake minus real: real projects lower
    return {"direction": w.tolist(), "projected": (feats @ w).tolist(), "labels": labels.tolist(),
            "trained_on": TRAINED_ON}


@lru_cache(maxsize=1)
def _classifier() -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
    fitted = json.loads(FITTED.read_text()) if FITTED.is_file() else fit()
    w, projected, labels = (np.asarray(fitted[k]) for k in ("direction", "projected", "labels"))
    midpoint = float((projected[labels == 0].mean() + projected[labels == 1].mean()) / 2)
    return w, projected, labels, midpoint


def classifier() -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
    with _FIT_LOCK:  # fitted once, by whichever request comes first
        return _classifier()


def vertices_from_landmarks(p: np.ndarray) -> dict[str, tuple[float, float]]:
    """Figure 6.3.5's vertices from the 68 points, image left/right as the thesis draws them."""
    left_eye, right_eye = p[36:42].mean(axis=0), p[42:48].mean(axis=0)
    eyes = (left_eye + right_eye) / 2
    across = right_eye - left_eye
    up = np.array([across[1], -across[0]])  # perpendicular to the eye line, toward the forehead
    forehead = eyes + 0.625 * up  # as the rendered head: 4 cm above the eyes, 6.4 cm apart
    named = {"nose": p[30], "left_eye": left_eye, "forehead": forehead, "right_eye": right_eye,
             "right_cheek": p[14], "right_mouth": p[54], "chin": p[8], "left_mouth": p[48], "left_cheek": p[2]}
    return {k: (float(v[0]), float(v[1])) for k, v in named.items()}


def check(session: Session, left_bytes: bytes, right_bytes: bytes, principal: Principal) -> StereoOut:
    from app.liveness.analysis import default_tracker

    left, right = decode(left_bytes, "left"), decode(right_bytes, "right")
    if left.shape != right.shape:
        raise InvalidInput(f"right: a rectified pair has images of one size (left {left.shape[1]}x{left.shape[0]}, "
                           f"right {right.shape[1]}x{right.shape[0]}).", {"field": "right"})
    face = default_tracker().track([left])[0]
    if face is None:
        raise InvalidInput("left: no face found in the left image.", {"field": "left"})
    vertices = vertices_from_landmarks(face.landmarks)
    disp = stereo.disparity(left, right, num_disparities=160, block=9, method="sgbm")
    x, y, w, h = face.box
    box = disp[max(0, y): y + h, max(0, x): x + w]
    coverage = float(np.mean(~np.isnan(box))) if box.size else 0.0
    gradients = stereo.neighbour_gradients(disp, vertices)
    direction, projected, labels, midpoint = classifier()
    value = float(gradients @ direction)
    nearest = int(labels[np.argmin(np.abs(projected - value))])  # section 6.3.2.1 E
    reasons = [] if nearest == 1 else ["the disparity is that of a flat or bent sheet, not of a face"]
    if coverage < 0.3:
        reasons.append(f"the matcher found a disparity for only {coverage:.0%} of the face")
    live = nearest == 1 and coverage >= 0.3
    record(session, principal.actor, "liveness.stereo", object_type="liveness_stereo",
           outcome="live" if live else "not_live", detail={"score": round(midpoint - value, 4), "coverage": coverage})
    return StereoOut(live=live, method="lda", score=round(midpoint - value, 4),
                     features=StereoFeatures(vertices={k: list(v) for k, v in vertices.items()},
                                             gradients=[round(float(g), 3) for g in gradients],
                                             disparity_coverage=round(coverage, 3)),
                     trained_on=TRAINED_ON, reasons=reasons)


if __name__ == "__main__":
    FITTED.write_text(json.dumps(fit(), indent=1) + "\n")
    print(f"wrote {FITTED}")
