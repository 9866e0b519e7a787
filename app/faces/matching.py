"""Ranking enrolled record photos against a probe face, per method, with each component's share.

Pure numpy: ``FaceGallery`` holds every enrolled photo's stored features (``encoders``); the thesis
methods fit on it as their training set (``fit``, done once per gallery and cached by the service).

Scores lie in (0, 1]. A distance d becomes 1 / (1 + d / m), m the median distance of the probe to
the gallery's photos: 0.5 is "as far as a typical record photo". SIFT scores are vote shares (the
share of the window's probe descriptors whose nearest gallery descriptor is on that photo). A record
person's score is that of its best photo.

What each method does with a partial probe (the probe's condition is estimated from the probe alone,
``embedding.conditions_of``):
- ``dlib_resnet_matched``: the mean of the distances to the clean and the condition-matched templates;
- ``half_pca``: the visible half only when one half is hidden, else the mean of both halves' scores;
- ``component_sift``: hidden windows abstain (eyes under a band, mouth under a scarf), and the
  weights of the windows that vote are renormalised (0.5 eyes, 0.25 nose, 0.25 mouth, section 5.3.4);
- ``pca``: the whole ROI as it is.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from . import components as comp
from .embedding import TEMPLATE_CONDITIONS, Probe
from .subspace import Eigenfaces

HALF = 32  # columns of each half of the 64 x 80 ROI
ROI_SHAPE = (80, 64)


@dataclass
class FaceGallery:
    photo_ids: np.ndarray  # (n,)
    person_ids: np.ndarray  # (n,)
    embeddings: np.ndarray  # (n, len(TEMPLATE_CONDITIONS), 128) float32
    rois: np.ndarray  # (n, 80 * 64) uint8
    sift: dict[str, comp.DescriptorGallery]  # per window, labelled by photo row
    _fitted: dict[str, Any] = field(default_factory=dict, repr=False)

    def __len__(self) -> int:
        return len(self.photo_ids)

    @classmethod
    def build(cls, photo_ids: list[int], person_ids: list[int], embeddings: list[np.ndarray],
              rois: list[np.ndarray], sift: list[dict[str, np.ndarray]]) -> FaceGallery:
        n = len(photo_ids)
        rows = np.arange(n)
        per_window = {name: comp.DescriptorGallery.build([s[name] for s in sift], rows) if n else
                      comp.DescriptorGallery(np.zeros((0, 128), np.float32), np.zeros(0, int))
                      for name in comp.COMPONENTS}
        return cls(np.asarray(photo_ids, dtype=np.int64), np.asarray(person_ids, dtype=np.int64),
                   np.stack(embeddings).astype(np.float32) if n else np.zeros((0, len(TEMPLATE_CONDITIONS), 128),
                                                                              np.float32),
                   np.stack(rois).astype(np.uint8) if n else np.zeros((0, 80 * 64), np.uint8), per_window)

    def template_norms(self) -> np.ndarray:
        """(n, templates) squared norms of the embeddings, computed once per gallery."""
        if "norms" not in self._fitted:
            self._fitted["norms"] = (self.embeddings.astype(np.float64) ** 2).sum(axis=2).astype(np.float32)
        return self._fitted["norms"]

    # --- the thesis methods' training on the gallery --------------------------------------------------

    def subspace(self, part: str) -> tuple[Eigenfaces, np.ndarray]:
        """Eigenfaces of ``part`` (whole / left / right ROI) fitted on the gallery, and its projection."""
        if part not in self._fitted:
            rows = _part_rows(self.rois, part)
            model = Eigenfaces(0.95).fit(rows) if len(rows) > 1 else None
            projected = model.transform(rows) if model is not None else rows
            self._fitted[part] = (model, projected)
        return self._fitted[part]


def _part_rows(rois: np.ndarray, part: str) -> np.ndarray:
    images = rois.reshape(-1, *ROI_SHAPE).astype(float)
    if part == "left":
        images = images[:, :, :HALF]
    elif part == "right":
        images = images[:, :, HALF:]
    return images.reshape(len(images), -1)


def similarity(distances: np.ndarray) -> np.ndarray:
    """1 / (1 + d / median d): 0.5 at the probe's median distance to the gallery."""
    if len(distances) == 0:
        return distances
    median = float(np.median(distances)) or 1.0
    return 1.0 / (1.0 + distances / median)


@dataclass(frozen=True)
class ProbeFeatures:
    embedding: Probe | None
    roi: np.ndarray  # (80 * 64,) uint8
    sift: dict[str, np.ndarray]
    conditions: tuple[str, ...]


def subspace_scores(gallery: FaceGallery, probe: ProbeFeatures, part: str) -> tuple[np.ndarray, np.ndarray]:
    """(similarity, distance) of every gallery photo in the eigenspace of ``part``."""
    model, projected = gallery.subspace(part)
    row = _part_rows(probe.roi[None, :], part)
    point = model.transform(row) if model is not None else row
    distance = np.linalg.norm(projected - point, axis=1)
    return similarity(distance), distance


def embedding_scores(gallery: FaceGallery, probe: ProbeFeatures) -> tuple[np.ndarray, np.ndarray]:
    """(similarity, fused distance): mean distance to the clean and condition-matched templates."""
    vector = probe.embedding.vector.astype(np.float32)
    used = [0] + [TEMPLATE_CONDITIONS.index(c) for c in probe.conditions if c in TEMPLATE_CONDITIONS]
    # |g - q|^2 = |g|^2 - 2 g.q + |q|^2 from one matrix product per template (bench_faces.py: 4-5 x
    # faster than subtracting, at half the memory).
    norms = gallery.template_norms()
    fused = np.zeros(len(gallery))
    for t in used:
        d2 = norms[:, t] - 2.0 * (gallery.embeddings[:, t, :] @ vector) + float(vector @ vector)
        fused += np.sqrt(np.maximum(d2, 0.0))
    fused /= len(used)
    return similarity(fused), fused


def hidden_windows(conditions: tuple[str, ...]) -> set[str]:
    hidden = set()
    if "eyes_hidden" in conditions:
        hidden.add("eyes")
    if "lower_hidden" in conditions:
        hidden.add("mouth")
    return hidden


def sift_scores(gallery: FaceGallery, probe: ProbeFeatures) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    """(weighted vote share, per-window vote shares) of every gallery photo."""
    n = len(gallery)
    shares: dict[str, np.ndarray] = {}
    total = np.zeros(n)
    weight = 0.0
    hidden = hidden_windows(probe.conditions)
    for name, w in comp.WEIGHTS.items():
        descriptors = probe.sift.get(name, np.zeros((0, 128), np.float32))
        if name in hidden or len(descriptors) == 0 or len(gallery.sift[name].descriptors) == 0:
            shares[name] = np.full(n, np.nan)
            continue
        index, _ = comp.nearest(gallery.sift[name].descriptors, descriptors)
        votes = np.bincount(gallery.sift[name].labels[index], minlength=n).astype(float)
        shares[name] = votes / len(descriptors)
        total += w * shares[name]
        weight += w
    return (total / weight if weight else total), shares


def half_scores(gallery: FaceGallery, probe: ProbeFeatures) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    left, _ = subspace_scores(gallery, probe, "left")
    right, _ = subspace_scores(gallery, probe, "right")
    if "left_hidden" in probe.conditions:
        return right, {"left": np.full(len(gallery), np.nan), "right": right}
    if "right_hidden" in probe.conditions:
        return left, {"left": left, "right": np.full(len(gallery), np.nan)}
    return (left + right) / 2, {"left": left, "right": right}


def method_scores(gallery: FaceGallery, probe: ProbeFeatures, method: str) -> np.ndarray:
    """Every gallery photo's score under ``method`` (higher is more alike)."""
    if method == "pca":
        return subspace_scores(gallery, probe, "whole")[0]
    if method == "half_pca":
        return half_scores(gallery, probe)[0]
    if method == "component_sift":
        return sift_scores(gallery, probe)[0]
    if method == "dlib_resnet_matched":
        return embedding_scores(gallery, probe)[0]
    raise ValueError(method)


def contributions(gallery: FaceGallery, probe: ProbeFeatures, rows: np.ndarray) -> list[dict[str, Any]]:
    """What each component says of each photo in ``rows``: the half faces' and windows' scores (None
    where the probe's part is hidden), and the embedding's distance (dlib: same person below 0.6)."""
    _, halves = half_scores(gallery, probe)
    _, windows = sift_scores(gallery, probe)
    whole = subspace_scores(gallery, probe, "whole")[0]
    embedded = embedding_scores(gallery, probe)[1] if probe.embedding is not None else None

    def value(array: np.ndarray, row: int) -> float | None:
        v = float(array[row])
        return None if np.isnan(v) else round(v, 4)

    out = []
    for row in rows:
        out.append({
            "left_half": value(halves["left"], row), "right_half": value(halves["right"], row),
            "whole_face": value(whole, row),
            "eyes": value(windows["eyes"], row), "nose": value(windows["nose"], row),
            "mouth": value(windows["mouth"], row),
            "embedding_distance": None if embedded is None else round(float(embedded[row]), 4),
        })
    return out


def rank_persons(gallery: FaceGallery, scores: np.ndarray, limit: int) -> list[tuple[int, int, float, int]]:
    """(person id, photo id, score, gallery row) of the best photo of each person, best first."""
    order = np.argsort(-scores, kind="stable")
    seen: set[int] = set()
    out = []
    for row in order:
        person = int(gallery.person_ids[row])
        if person in seen:
            continue
        seen.add(person)
        out.append((person, int(gallery.photo_ids[row]), float(scores[row]), int(row)))
        if len(out) >= limit:
            break
    return out
