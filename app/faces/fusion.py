"""A probe photo fused with witness descriptions into one ranking.

Each ranking's scores are put on one scale, z-scores over the record photos ranked (a person a
description method filters out takes the lowest description score), and summed with the description's
weight (``DESCRIPTION_WEIGHTS``, per description method; measured on ORL with simulated witnesses:
docs/faces.md). The description is ranked by ``witness_model`` when its model is ready, else by
``query`` (which never waits), whose weaker rankings get the smaller weight.
"""

from __future__ import annotations

from typing import Any

import numpy as np

DESCRIPTION_WEIGHT = 0.5
# query ranks the true person first 42 % of the time on ORL's records, witness_model 95 %: at 0.5 query
# pulls a right face down (docs/faces.md). 0.25 was picked from the same table (no held-out check).
DESCRIPTION_WEIGHTS = {"witness_model": DESCRIPTION_WEIGHT, "query": 0.25}
DESCRIPTION_METHODS = ("witness_model", "query")


def zscore(values: np.ndarray) -> np.ndarray:
    values = np.asarray(values, dtype=float)
    spread = float(values.std())
    return (values - values.mean()) / spread if spread > 0 else np.zeros_like(values)


def fuse(face: np.ndarray, description: np.ndarray, weight: float = DESCRIPTION_WEIGHT) -> np.ndarray:
    """z(face) + weight * z(description), per record photo (higher is more alike)."""
    return zscore(face) + weight * zscore(description)


def description_scores(gallery_ids: np.ndarray, ranking: Any, person_ids: np.ndarray) -> np.ndarray:
    """The description ranking's score of each photo's person (the lowest for one it did not rank)."""
    by_person = {int(gallery_ids[i]): float(s) for i, s in zip(ranking.indices, ranking.scores, strict=True)}
    floor = min(by_person.values(), default=0.0)
    return np.array([by_person.get(int(p), floor) for p in person_ids])


def with_description(reader: Any, faces: Any, face_scores: np.ndarray,
                     descriptions: list[dict[str, Any]]) -> tuple[np.ndarray, dict[int, dict[str, Any]]]:
    """(fused scores, {gallery row: what each side gave}) for the photos of ``faces``; several witnesses'
    descriptions are fused among themselves first, as ``/api/search`` does."""
    from app.errors import ModelTraining
    from app.search.gallery import encode_description
    from app.search.service import ENGINE

    for name in DESCRIPTION_METHODS:
        try:
            model, gallery, _current = ENGINE.for_search(reader, name)
            break
        except ModelTraining:
            continue
    rows = gallery.index_of(np.unique(faces.person_ids))
    subset = gallery.subset(rows[rows >= 0])
    ranking = model.method.rank(subset, [encode_description(d) for d in descriptions], limit=max(len(subset), 1))
    desc = description_scores(subset.ids, ranking, faces.person_ids)
    weight = DESCRIPTION_WEIGHTS[name]
    fused = fuse(face_scores, desc, weight)
    # The fused z-sum mapped back into (0, 1) for display: the logistic of the sum.
    shown = 1.0 / (1.0 + np.exp(-fused))
    detail = {row: {"face_score": round(float(f), 4), "description_score": round(float(d), 4),
                    "description_method": name, "description_weight": weight, "witnesses": len(descriptions)}
              for row, (f, d) in enumerate(zip(face_scores, desc, strict=True))}
    return shown, detail
