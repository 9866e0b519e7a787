"""Row-by-row reference implementations for the tests: dicts, loops and itertools, no engine code."""

from __future__ import annotations

from itertools import combinations

import numpy as np

UNKNOWN = -1


def partition(X: np.ndarray, attrs) -> list[set[int]]:
    groups: dict[tuple, set[int]] = {}
    for i, row in enumerate(X.tolist()):
        groups.setdefault(tuple(row[a] for a in attrs), set()).add(i)
    return sorted(groups.values(), key=min)


def same_partition(X, attrs, reference) -> bool:
    return {frozenset(s) for s in partition(X, attrs)} == {frozenset(s) for s in reference}


def positive(X, y, attrs) -> set[int]:
    out = set()
    for block in partition(X, attrs):
        if len({int(y[i]) for i in block}) == 1:
            out |= block
    return out


def all_subsets(m: int):
    for size in range(m + 1):
        yield from combinations(range(m), size)


def minimal_subsets(m: int, keeps) -> list[tuple[int, ...]]:
    """Every minimal subset of range(m) for which keeps(subset) holds (keeps is monotone here)."""
    found: list[tuple[int, ...]] = []
    for subset in all_subsets(m):
        if any(set(f) <= set(subset) for f in found):
            continue
        if keeps(subset):
            found.append(subset)
    return found


def ind_reducts(X) -> list[tuple[int, ...]]:
    m = X.shape[1]
    full = partition(X, range(m))
    return minimal_subsets(m, lambda s: same_partition(X, s, full))


def pos_reducts(X, y) -> list[tuple[int, ...]]:
    m = X.shape[1]
    full = positive(X, y, range(m))
    return minimal_subsets(m, lambda s: positive(X, y, s) == full)


def discerns_known(X, i, j, attrs) -> bool:
    return any(X[i, a] != X[j, a] and X[i, a] != UNKNOWN and X[j, a] != UNKNOWN for a in attrs)


def known_pair_reducts(X) -> list[tuple[int, ...]]:
    """IND-style reducts when an unknown answer discerns nothing: keep every known-known discerned pair."""
    n, m = X.shape
    pairs = [(i, j) for i in range(n) for j in range(i + 1, n) if discerns_known(X, i, j, range(m))]
    return minimal_subsets(m, lambda s: all(discerns_known(X, i, j, s) for i, j in pairs))


def rule_measures(X, y, conditions: dict[int, int], decision: int) -> tuple[int, int, int, int]:
    """(support, |C(o)|, |D(o)|, |U|) by scanning every object; unknown answers match nothing."""
    matches = [i for i in range(X.shape[0]) if all(X[i, a] == v for a, v in conditions.items())]
    support = sum(1 for i in matches if y[i] == decision)
    return support, len(matches), int(np.sum(y == decision)), X.shape[0]


def minimal_rules(X, y, attrs) -> set[tuple[tuple[tuple[int, int], ...], int]]:
    """Value reducts: per object, the minimal S within attrs (known answers only) whose matching objects
    all share its decision (the threshold rules at certainty 1)."""
    return threshold_rules(X, y, attrs, 1.0)


def threshold_rules(X, y, attrs, threshold: float) -> set[tuple[tuple[tuple[int, int], ...], int]]:
    """Per object, the minimal S within attrs (known answers only) for which "its values on S => its
    decision" reaches the certainty threshold; the value reducts at threshold 1."""
    out = set()
    for i in range(X.shape[0]):
        known = [a for a in attrs if X[i, a] != UNKNOWN]
        found: list[tuple[int, ...]] = []
        for size in range(1, len(known) + 1):
            for subset in combinations(known, size):
                if any(set(f) <= set(subset) for f in found):
                    continue
                conds = {a: int(X[i, a]) for a in subset}
                support, matches, _, _ = rule_measures(X, y, conds, int(y[i]))
                if support >= threshold * matches - 1e-9:
                    found.append(subset)
                    out.add((tuple(sorted(conds.items())), int(y[i])))
    return out
