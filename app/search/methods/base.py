"""What every ranking method has in common: the interface, the result and the argument checks."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from app import vocabulary as vocab
from app.search.gallery import EncodedDescription, Gallery, TrainingViews


@dataclass
class Ranking:
    """One fused ranking of the gallery for one or more descriptions of the same suspect.

    ``indices`` are gallery rows, best first; ``scores`` lie in [0, 1] with a meaning each method
    documents; ``explanations[i]`` explains ``indices[i]``. ``candidates`` holds every row the method
    could rank at all (passed its filter / got a vote), or None when every person is ranked; the
    evaluation counts a false negative when the true person is not among them. ``stats`` holds
    method-level figures (e.g. how far each filter narrowed the search space).
    """

    method: str
    indices: np.ndarray
    scores: np.ndarray
    explanations: list[dict[str, Any]]
    stats: dict[str, Any] = field(default_factory=dict)
    candidates: np.ndarray | None = None

    def __len__(self) -> int:
        return len(self.indices)

    def is_candidate(self, index: int) -> bool:
        if self.candidates is None:
            return True
        return bool(np.any(self.candidates == index))

    def rank_of(self, index: int) -> int | None:
        """1-based rank of gallery row ``index`` in this ranking, None if it is not in the list."""
        hits = np.flatnonzero(self.indices == index)
        return int(hits[0]) + 1 if len(hits) else None


class Method:
    """A ranking method. ``fit`` learns from training views (no-op unless ``learned``); ``rank`` ranks.

    Several descriptions passed to ``rank`` are several witnesses of ONE suspect: every method fuses
    them into one ranking (each documents how).
    """

    name: str = ""
    description: str = ""
    learned: bool = False
    # For a person reading the results: the method's name in words, how it works in a few plain
    # sentences, and what its score means.
    label: str = ""
    how_it_works: str = ""
    score_meaning: str = ""

    def fit(self, gallery: Gallery, views: TrainingViews) -> None:
        """Learn from ``views`` (persons as rows of ``gallery``). Methods that do not learn ignore it."""

    @property
    def fitted(self) -> bool:
        return True

    def rank(self, gallery: Gallery, descriptions: Sequence[EncodedDescription], *, limit: int = 30,
             trusted: Sequence[str] | None = None, threshold: float | None = None) -> Ranking:
        raise NotImplementedError

    def info(self) -> dict[str, str]:
        return {"name": self.name, "description": self.description}

    def unrankable(self, gallery: Gallery) -> tuple[np.ndarray, str]:
        """Gallery ids of the persons this method cannot rank at all, and why (none by default)."""
        return np.zeros(0, np.int64), ""


def check_arguments(descriptions: Sequence[EncodedDescription], limit: int, trusted: Sequence[str] | None,
                    threshold: float | None) -> tuple[list[EncodedDescription], frozenset[str] | None]:
    """Shared validation; raises ValueError with a message a 422 can carry."""
    if isinstance(descriptions, EncodedDescription):
        descriptions = [descriptions]
    descriptions = list(descriptions)
    if not descriptions:
        raise ValueError("at least one description is needed")
    if not isinstance(limit, (int, np.integer)) or limit < 1:
        raise ValueError(f"limit must be a positive integer, got {limit!r}")
    if threshold is not None and not 0.0 <= float(threshold) <= 1.0:
        raise ValueError(f"threshold must lie in [0, 1] (a fraction of the compared attributes), got {threshold!r}")
    trusted_set = None
    if trusted is not None:
        unknown = [key for key in trusted if key not in vocab.ATTRIBUTE_KEYS]
        if unknown:
            raise ValueError(f"trusted: unknown attribute(s) {', '.join(map(str, unknown))}; known: "
                             f"{', '.join(vocab.ATTRIBUTE_KEYS)}")
        trusted_set = frozenset(trusted)
    return descriptions, trusted_set


def top_pool(first: np.ndarray, k: int) -> np.ndarray:
    """Positions of every row whose ``first`` is <= the k-th smallest value (ties at the k-th kept).

    On large arrays a strided sample bounds the k-th value from above first, so only a small pool is
    partitioned; the bound is checked, and the full partition is the fallback, so the result is exact.
    """
    n = len(first)
    if k >= n:
        return np.arange(n)
    if n > 200_000:
        stride = n // 16_384
        sample = first[::stride]
        s = min(len(sample) - 1, 4 * k // stride + 16)
        bound = np.partition(sample, s)[s]
        pool = np.flatnonzero(first <= bound)
        if len(pool) >= k:
            kth = np.partition(first[pool], k - 1)[k - 1]
            return pool[first[pool] <= kth]
    kth = np.partition(first, k - 1)[k - 1]
    return np.flatnonzero(first <= kth)


def top_k_order(keys: Sequence[np.ndarray], k: int) -> np.ndarray:
    """Positions of the k smallest rows by the lexicographic ``keys`` (first key most significant).

    Deterministic: ties are broken by the later keys, then by position. Only the rows tied with or
    better than the k-th value of the first key are sorted, so ranking 1,000,000 rows sorts a few.
    """
    first = keys[0]
    if len(first) == 0:
        return np.zeros(0, dtype=np.int64)
    pool = top_pool(first, k)
    order = np.lexsort(tuple([pool] + [key[pool] for key in reversed(keys)]))
    return pool[order[:k]].astype(np.int64)
