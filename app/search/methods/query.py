"""``query``: the thesis's query-based expert system, section 3.3.3.3.

A filter (gender, age +-5 years, height +-5 cm), then the Hamming match score over the seven facial
attributes (eqs. 3.1-3.4) on those known on both sides, ties ordered by the closeness approximation
(eqs. 3.5-3.8). An unknown value never filters a record out: that would be a false negative by
construction. Several witnesses: the union of their filters and one pooled score. The rules in full:
docs/search.md (query); the thesis's slips: docs/thesis-errata.md (3.3.3.3).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from app import vocabulary as vocab
from app.search.gallery import (
    ATTRIBUTE_KEYS,
    CONFIDENCE_UNSURE,
    FACIAL_KEYS,
    EncodedDescription,
    Gallery,
)
from app.search.methods.base import Method, Ranking, check_arguments, top_pool

AGE_WINDOW = 5  # years, section 3.3.3.3 query
HEIGHT_WINDOW = 5.0  # cm, section 3.3.3.3 query
AGE_INTERVAL = 5.0  # years, eq. 3.7
HEIGHT_INTERVAL = 7.62  # cm, eq. 3.8
# Heights are stored as float32 of values rounded to 0.01 cm: a tolerance keeps "+-5 cm" inclusive.
_HEIGHT_EPS = 1e-3
# A range as said is widened by the +-5 windows too (True) or is the filter's window itself (False):
# measured with ``python -m app evaluate --answers bands`` in docs/search.md (ranges) and
# docs/thesis-errata.md: the range alone filtered the true person out of 47 % of band-picked searches.
WIDEN_RANGES = True


def _distance(values: np.ndarray, low: float, high: float) -> np.ndarray:
    """Distance of each value from [low, high]: 0 inside, else to the nearer bound."""
    return np.maximum(np.maximum(low - values, values - high), 0.0)


def match_score(test: Sequence[int | None], train: Sequence[int | None]) -> float:
    """Eqs. 3.1-3.4: (compared - Hamming distance) / compared over positions known in both vectors."""
    pairs = [(a, b) for a, b in zip(test, train, strict=True) if a not in (None, 0) and b not in (None, 0)]
    if not pairs:
        return 0.0
    return sum(a == b for a, b in pairs) / len(pairs)


class QueryMethod(Method):
    name = "query"
    description = ("Thesis section 3.3.3.3: filter by gender, age +-5 years and height +-5 cm, then match "
                   "score = agreeing / compared facial attributes (Hamming), ties by age/height closeness.")
    learned = False
    label = "Description filter and match count"
    how_it_works = ("Records whose gender, age and height fit what the witness said are kept, allowing 5 years "
                    "or 5 cm either way beyond what was said (beyond both ends of a range such as 31-35 years). "
                    "The records kept are then ordered by how many of the face answers they share with the "
                    "witness, and then by how close their age and height are.")
    score_meaning = ("The share of the compared face answers that the record has too: 1 means every compared face "
                     "answer agrees. Many records often share the same score; they are then equally good leads.")

    def __init__(self, *, use_confidence: bool = True, approximation_order: bool = True, name: str | None = None,
                 widen_ranges: bool = WIDEN_RANGES):
        # use_confidence: drop "unsure" answers when no trusted list is given (thesis: trusted features).
        # widen_ranges: the +-5 windows apply around a range as well (False: the range is the window).
        self.use_confidence = use_confidence
        self.widen_ranges = widen_ranges
        self.approximation_order = approximation_order
        if name:
            self.name = name

    def active_attributes(self, description: EncodedDescription, trusted: frozenset[str] | None) -> dict[str, str]:
        """key -> why it is left out, for every attribute this description does not use."""
        left_out: dict[str, str] = {}
        for i, key in enumerate(ATTRIBUTE_KEYS):
            if not description.known(key):
                left_out[key] = "unknown in the description"
            elif trusted is not None and key not in trusted:
                left_out[key] = "not a trusted attribute"
            elif trusted is None and self.use_confidence and description.confidence[i] == CONFIDENCE_UNSURE:
                left_out[key] = "witness unsure (not trusted)"
        return left_out

    def _filter(self, gallery: Gallery, d: EncodedDescription, left_out: dict[str, str]) -> tuple[np.ndarray, dict]:
        """Boolean mask of the records this description's filters admit, and the counts after each."""
        n = len(gallery)
        keep = np.ones(n, dtype=bool)
        counts: dict[str, Any] = {"total": n}
        if "gender" not in left_out:
            keep &= (gallery.gender == d.gender) | (gallery.gender < 0)
        counts["after_gender"] = int(np.count_nonzero(keep))
        if "age" not in left_out:  # low - 5 <= age <= high + 5 as two comparisons on the int16 column
            age = gallery.age
            low, high = self.window("age", d)
            keep &= ((age >= low) & (age <= high)) | (age < 0)
        counts["after_age"] = int(np.count_nonzero(keep))
        if "height_cm" not in left_out:
            h = gallery.height
            low, high = self.window("height_cm", d)
            keep &= ((h >= np.float32(low - _HEIGHT_EPS)) & (h <= np.float32(high + _HEIGHT_EPS))) | np.isnan(h)
        counts["after_height"] = int(np.count_nonzero(keep))
        counts["applied"] = [k for k in ("gender", "age", "height_cm") if k not in left_out]
        return keep, counts

    def rank(self, gallery: Gallery, descriptions: Sequence[EncodedDescription], *, limit: int = 30,
             trusted: Sequence[str] | None = None, threshold: float | None = None) -> Ranking:
        descriptions, trusted_set = check_arguments(descriptions, limit, trusted, threshold)
        n = len(gallery)
        left_outs = [self.active_attributes(d, trusted_set) for d in descriptions]
        per_witness: list[dict[str, Any]] = []
        masks = []
        for d, left_out in zip(descriptions, left_outs):
            mask, counts = self._filter(gallery, d, left_out)
            masks.append(mask)
            per_witness.append(counts)
        if len(masks) == 1:
            candidates = np.flatnonzero(masks[0])
        else:
            candidates = np.flatnonzero(np.logical_or.reduce(masks))
        union = len(candidates)
        agree = np.zeros(len(candidates), dtype=np.int16)
        compared = np.zeros(len(candidates), dtype=np.int16)
        for d, left_out in zip(descriptions, left_outs):
            for j, key in enumerate(FACIAL_KEYS):
                if key in left_out:
                    continue
                col = gallery.codes[:, j][candidates]  # one contiguous column, gathered
                known = col > 0
                compared += known
                agree += known & (col == d.codes[j])
        score = np.divide(agree, compared, out=np.zeros(len(candidates)), where=compared > 0)
        if threshold is not None:
            keep = score >= float(threshold) - 1e-12
            candidates, score = candidates[keep], score[keep]
        # Order: score, witnesses passed (fusion), approximation (eqs. 3.5-3.8), row; the later keys are
        # computed only on the rows tied with or better than the limit-th score.
        pool = top_pool(-score, limit)
        rows = candidates[pool]
        passed = (np.sum([m[rows] for m in masks], axis=0) if len(masks) > 1 else np.ones(len(rows))).astype(np.int64)
        approx = np.zeros(len(rows))
        for d, left_out in zip(descriptions, left_outs):
            approx += self._approximation(gallery, rows, d, left_out)
        approx /= len(descriptions)
        keys = [rows, approx if self.approximation_order else np.zeros(len(rows)), -passed, -score[pool]]
        order = np.lexsort(tuple(keys))[:limit]
        top = rows[order]
        answers = [{key: d.answer(key) for key in ATTRIBUTE_KEYS} for d in descriptions]
        windows = [{key: self.window(key, d) for key in ("age", "height_cm") if d.known(key)} for d in descriptions]
        explanations = [self._explain(record, answers, left_outs, float(approx[pos]), windows)
                        for record, pos in zip(gallery.records(top), order)]
        if len(descriptions) == 1:
            search_space = dict(per_witness[0])
        else:
            search_space = {"total": n, "union": union, "witnesses": per_witness}
        search_space["after_threshold"] = int(len(candidates)) if threshold is not None else None
        stats = {
            "search_space": search_space,
            "candidates": int(len(candidates)),
            "fraction_kept": float(len(candidates) / n) if n else 0.0,
            "threshold": threshold,
        }
        return Ranking(self.name, top.astype(np.int64), score[pool][order].astype(np.float64), explanations, stats,
                       candidates)

    def window(self, key: str, d: EncodedDescription) -> tuple[float, float]:
        """The values the age or height filter admits: the answer +-5 (an exact one); a range itself,
        or the range +-5 with ``widen_ranges`` (docs/search.md, docs/thesis-errata.md)."""
        low, high = d.bounds(key)  # type: ignore[misc]
        if d.is_range(key) and not self.widen_ranges:
            return low, high
        width = AGE_WINDOW if key == "age" else HEIGHT_WINDOW
        return low - width, high + width

    @staticmethod
    def _approximation(gallery: Gallery, rows: np.ndarray, d: EncodedDescription, left_out: dict[str, str]):
        """Eqs. 3.5-3.8 summed: age distance / 5 + height distance / 7.62, the distance from a range being
        0 inside it; unknown on either side -> 1."""
        out = np.zeros(len(rows), dtype=np.float64)
        if "age" in left_out:
            out += 1.0
        else:
            age = gallery.age[rows].astype(np.float64)
            low, high = d.bounds("age")  # type: ignore[misc]
            out += np.where(age >= 0, _distance(age, low, high) / AGE_INTERVAL, 1.0)  # eqs. 3.5, 3.7
        if "height_cm" in left_out:
            out += 1.0
        else:
            h = gallery.height[rows].astype(np.float64)
            low, high = d.bounds("height_cm")  # type: ignore[misc]
            with np.errstate(invalid="ignore"):
                out += np.where(np.isfinite(h), _distance(h, low, high) / HEIGHT_INTERVAL, 1.0)  # eqs. 3.6, 3.8
        return out

    def _explain(self, record: dict[str, object], answers: list[dict[str, object]],
                 left_outs: list[dict[str, str]], approximation: float,
                 windows: list[dict[str, tuple[float, float]]]) -> dict[str, Any]:
        witnesses = [self._explain_one(record, a, left_out, w) for a, left_out, w in zip(answers, left_outs, windows)]
        if len(witnesses) == 1:
            out = witnesses[0]
        else:
            agreed = sum(len(w["agreed"]) for w in witnesses)
            compared = sum(len(w["compared"]) for w in witnesses)
            out = {"score": agreed / compared if compared else 0.0, "agreed_total": agreed,
                   "compared_total": compared, "witnesses": witnesses}
        out["approximation"] = approximation
        return out

    @staticmethod
    def _explain_one(record: dict[str, object], answer: dict[str, object], left_out: dict[str, str],
                     windows: dict[str, tuple[float, float]]) -> dict[str, Any]:
        """One witness against one record (``record`` and ``answer`` in vocabulary form, None = unknown)."""
        agreed, disagreed, compared = [], [], []
        not_compared: dict[str, str] = {}
        for key in FACIAL_KEYS:
            if key in left_out:
                not_compared[key] = left_out[key]
            elif record[key] is None:
                not_compared[key] = "unknown in the record"
            else:
                compared.append(key)
                (agreed if record[key] == answer[key] else disagreed).append(key)
        share = 1.0 / len(compared) if compared else 0.0
        filters: dict[str, Any] = {}
        for key, window in (("gender", None), ("age", AGE_WINDOW), ("height_cm", HEIGHT_WINDOW)):
            if key in left_out:
                filters[key] = {"applied": False, "reason": left_out[key]}
            elif record[key] is None:
                filters[key] = {"applied": True, "passed": True, "reason": "unknown in the record"}
            elif key == "gender":
                filters[key] = {"applied": True, "passed": record[key] == answer[key]}
            else:
                value = float(record[key])  # type: ignore[arg-type]
                low, high = vocab.bounds(answer[key])  # type: ignore[misc]
                diff = float(_distance(np.float64(value), low, high))
                admit = windows[key]
                filters[key] = {"applied": True, "passed": admit[0] - _HEIGHT_EPS <= value <= admit[1] + _HEIGHT_EPS,
                                "difference": round(diff, 2), "window": window, "said": vocab.said_text(key, answer[key]),
                                "admitted": [round(admit[0], 2), round(admit[1], 2)],
                                "approximation": round(diff / (AGE_INTERVAL if key == "age" else HEIGHT_INTERVAL), 4)}
        return {
            "score": len(agreed) * share,
            "agreed": agreed,
            "disagreed": disagreed,
            "compared": compared,
            "not_compared": not_compared,
            "contributions": {key: (share if key in agreed else 0.0) for key in compared},
            "filters": filters,
        }
