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


def fit(reals: int = 30, fakes: int = 90, seed: int = 7) -> dict:
    """The Fisher direction and the projected training samples, from seeded synthetic pairs in the thesis's
    proportions (as `stereo.synthetic_dataset`), each put through `features` exactly as an upload is (the
    landmarks' vertices, the two-pass disparity). A few minutes; `python -m app.liveness.stereo_service`
    writes it to FITTED."""
    rng = np.random.default_rng(seed)
    textures = stereo._textures(reals + fakes)
    kinds = ["real"] * reals + ["flat"] * (fakes // 2) + ["bent"] * (fakes - fakes // 2)
    rows, labels = [], []
    for texture, kind in zip(textures, kinds, strict=True):
        left, right, _ = stereo.render_pair(texture, kind, distance_m=rng.uniform(0.5, 0.8),
                                            yaw_deg=rng.uniform(-10, 10), bend=rng.uniform(0.01, 0.03), rng=rng)
        found = features(left, right)
        if found is not None:
            rows.append(found[0])
            labels.append(1 if kind == "real" else 0)
    x, y = np.array(rows), np.array(labels)
    w = stereo.lda_direction(x[y == 0], x[y == 1])  # fake minus real: real projects lower
    return {"direction": w.tolist(), "projected": (x @ w).tolist(), "labels": y.tolist(), "trained_on": TRAINED_ON}


def features(left: np.ndarray, right: np.ndarray) -> tuple[np.ndarray, dict, float] | None:
    """(the eight gradients, the vertices, the share of the face box matched), or None without a face. The
    disparity runs twice: over a wide range to find the face's median, then over 0.6-2x of it (+16 px),
    the window the matcher is given when the distance is known (stereo.synthetic_dataset)."""
    from app.liveness.analysis import default_tracker

    face = default_tracker().track([left])[0]
    if face is None:
        return None
    vertices = vertices_from_landmarks(face.landmarks)
    x, y, w, h = face.box
    wide = stereo.disparity(left, right, num_disparities=160, block=9, method="sgbm")
    box = wide[max(0, y): y + h, max(0, x): x + w]
    median = float(np.nanmedian(box)) if box.size and np.any(~np.isnan(box)) else 0.0
    disp = (stereo.disparity(left, right, num_disparities=int(median * 1.4) + 16, block=9, method="sgbm",
                             min_disparity=int(median * 0.6)) if median >= 4 else wide)
    box = disp[max(0, y): y + h, max(0, x): x + w]
    coverage = float(np.mean(~np.isnan(box))) if box.size else 0.0
    return stereo.neighbour_gradients(disp, vertices), vertices, coverage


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
    left, right = decode(left_bytes, "left"), decode(right_bytes, "right")
    if left.shape != right.shape:
        raise InvalidInput(f"right: a rectified pair has images of one size (left {left.shape[1]}x{left.shape[0]}, "
                           f"right {right.shape[1]}x{right.shape[0]}).", {"field": "right"})
    found = features(left, right)
    if found is None:
        raise InvalidInput("left: no face found in the left image.", {"field": "left"})
    gradients, vertices, coverage = found
    direction, projected, labels, midpoint = classifier()
    value = float(gradients @ direction)
    nearest = int(labels[np.argmin(np.abs(projected - value))])  # section 6.3.2.1 E
    reasons = [] if nearest == 1 else ["the disparity is that of a flat or bent sheet, not of a face"]
    if coverage < 0.3:
        reasons.append(f"the matcher found a disparity for only {coverage:.0%} of the face")
    live = nearest == 1 and coverage >= 0.3
    score = round(midpoint - value, 4)
    record(session, principal.actor, "liveness.stereo", object_type="liveness_stereo",
           outcome="live" if live else "not_live", detail={"score": score, "coverage": round(coverage, 3)})
    return StereoOut(live=live, method="lda", score=score,
                     features=StereoFeatures(vertices={k: list(v) for k, v in vertices.items()},
                                             gradients=[round(float(g), 3) for g in gradients],
                                             disparity_coverage=round(coverage, 3)),
                     trained_on=TRAINED_ON, reasons=reasons)

if __name__ == "__main__":
    FITTED.write_text(json.dumps(fit(), indent=1) + "\n")
    print(f"wrote {FITTED}")
