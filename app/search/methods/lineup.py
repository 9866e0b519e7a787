"""Lineup fillers: persons who fit the witness's description but are not the suspect.

Rule (a description-matched lineup, with diversity so the lineup is not n copies of one face):
1. Eligible: not the suspect; the suspect's gender (when recorded); age within +-5 years and height
   within +-7.62 cm of the suspect's record (the thesis's approximation intervals, eqs. 3.7/3.8).
   Unknown record values do not disqualify.
2. Order: the given method's ranking for the witnesses' descriptions (highest description
   likelihood / match score first); eligible persons the method did not rank follow by closeness to the
   suspect (age/height approximation, eqs. 3.5-3.8), then gallery row.
3. Diversity: greedily take persons in that order, skipping anyone whose seven facial codes differ
   in fewer than ``min_differences`` (2) places from a filler already taken. If that leaves fewer
   than n, the requirement is relaxed to 1 and then 0 differences; if eligibility itself leaves fewer
   than n, the age/height windows are doubled once and finally dropped (gender is kept whenever any
   person of that gender remains).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from app.search.gallery import EncodedDescription, Gallery
from app.search.methods.base import Method

AGE_WINDOW = 5.0  # years (eq. 3.7 interval)
HEIGHT_WINDOW = 7.62  # cm (eq. 3.8 interval)


def _eligible(gallery: Gallery, suspect: int, scale: float | None) -> np.ndarray:
    keep = np.ones(len(gallery), dtype=bool)
    keep[suspect] = False
    g = gallery.gender[suspect]
    if g >= 0:
        same = (gallery.gender == g) | (gallery.gender < 0)
        if np.count_nonzero(same & keep):
            keep &= same
    if scale is not None:
        age = gallery.age[suspect]
        if age >= 0:
            keep &= (np.abs(gallery.age.astype(np.int32) - int(age)) <= AGE_WINDOW * scale) | (gallery.age < 0)
        h = gallery.height[suspect]
        if np.isfinite(h):
            with np.errstate(invalid="ignore"):
                keep &= (np.abs(gallery.height - h) <= HEIGHT_WINDOW * scale + 1e-3) | np.isnan(gallery.height)
    return keep


def _closeness(gallery: Gallery, suspect: int, rows: np.ndarray) -> np.ndarray:
    """Eqs. 3.5-3.8 summed against the suspect; unknown counts as 1."""
    out = np.zeros(len(rows))
    age, h = gallery.age[suspect], gallery.height[suspect]
    a = gallery.age[rows].astype(np.float64)
    out += np.where((a >= 0) & (age >= 0), np.abs(a - age) / AGE_WINDOW, 1.0)
    hh = gallery.height[rows].astype(np.float64)
    with np.errstate(invalid="ignore"):
        out += np.where(np.isfinite(hh) & np.isfinite(h), np.abs(hh - h) / HEIGHT_WINDOW, 1.0)
    return out


def lineup_fillers(gallery: Gallery, suspect_index: int, descriptions: Sequence[EncodedDescription], n: int,
                   method: Method, *, min_differences: int = 2) -> np.ndarray:
    """Gallery rows of up to ``n`` fillers for a lineup of ``suspect_index`` (see the module docstring)."""
    if not 0 <= suspect_index < len(gallery):
        raise ValueError(f"suspect index {suspect_index} is outside the gallery (0..{len(gallery) - 1})")
    if n < 1:
        raise ValueError(f"n must be at least 1, got {n}")
    limit = int(min(len(gallery), max(300, 20 * n)))
    ranked = method.rank(gallery, list(descriptions), limit=limit).indices
    chosen: list[int] = []
    for scale in (1.0, 2.0, None):
        eligible = _eligible(gallery, suspect_index, scale)
        first = [int(r) for r in ranked if eligible[r]]
        unranked = eligible.copy()
        unranked[first] = False
        rest = np.flatnonzero(unranked)
        rest = rest[np.lexsort((rest, _closeness(gallery, suspect_index, rest)))] if len(rest) else rest
        order = first + rest.tolist()
        for need in range(min_differences, -1, -1):
            chosen = []
            for row in order:
                codes = gallery.codes[row]
                if all(np.count_nonzero(codes != gallery.codes[c]) >= need for c in chosen):
                    chosen.append(row)
                    if len(chosen) == n:
                        return np.array(chosen, dtype=np.int64)
    return np.array(chosen, dtype=np.int64)
