"""Random small information systems, every answer checked against the row-by-row references in brute.py."""

from __future__ import annotations

import numpy as np
import pytest

from app.roughset import (
    UNKNOWN,
    absorb,
    approximate,
    classification_accuracy,
    decision_reducts,
    discernibility_clauses,
    elementary_sets,
    encode_rows,
    induce_rules,
    positive_region,
    reducts,
)
from app.roughset.engine import from_mask
from tests.roughset import brute

SEEDS = range(40)


def random_system(seed: int, unknown: float = 0.0):
    rng = np.random.default_rng(seed)
    n = int(rng.integers(3, 13))
    m = int(rng.integers(1, 7))
    X = rng.integers(0, int(rng.integers(2, 4)), size=(n, m))
    if unknown:
        X = np.where(rng.random(X.shape) < unknown, UNKNOWN, X)
    y = rng.integers(0, int(rng.integers(1, 4)), size=n)
    return X, y, rng


@pytest.mark.parametrize("seed", SEEDS)
def test_partition_and_approximations(seed):
    X, y, rng = random_system(seed, unknown=0.2)
    attrs = sorted(rng.choice(X.shape[1], size=int(rng.integers(0, X.shape[1] + 1)), replace=False).tolist())
    got = {frozenset(int(i) for i in s) for s in elementary_sets(X, attrs)}
    assert got == {frozenset(s) for s in brute.partition(X, attrs)}
    labels = encode_rows(X, attrs)
    assert all((labels[i] == labels[j]) == (X[i, attrs] == X[j, attrs]).all()
               for i in range(len(X)) for j in range(len(X)))
    target = set(np.flatnonzero(rng.random(len(X)) < 0.5).tolist())
    approx = approximate(X, sorted(target), attrs)
    blocks = brute.partition(X, attrs)
    lower = set().union(*[b for b in blocks if b <= target])
    upper = set().union(*[b for b in blocks if b & target])
    assert set(approx.lower.tolist()) == lower and set(approx.upper.tolist()) == upper
    assert set(approx.boundary.tolist()) == upper - lower
    assert approx.accuracy == (len(lower) / len(upper) if upper else 1.0)


@pytest.mark.parametrize("seed", SEEDS)
def test_reducts_exact_minimal_and_complete(seed):
    X, y, _ = random_system(seed, unknown=0.15)
    result = reducts(X)
    assert result.method == "exact"
    assert sorted(result.reducts) == sorted(brute.ind_reducts(X))
    assert set(result.core) == set.intersection(*(set(r) for r in result.reducts))


@pytest.mark.parametrize("seed", SEEDS)
def test_decision_reducts_preserve_pos(seed):
    X, y, _ = random_system(seed, unknown=0.15)
    result = decision_reducts(X, y)
    assert sorted(result.reducts) == sorted(brute.pos_reducts(X, y))
    full = brute.positive(X, y, range(X.shape[1]))
    assert set(positive_region(X, y).tolist()) == full
    for reduct in result.reducts:
        assert set(positive_region(X, y, reduct).tolist()) == full
        # POS is kept, the boundary need not be: accuracy can only fall, never rise.
        assert classification_accuracy(X, y, reduct) <= classification_accuracy(X, y) + 1e-12
    assert set(result.core) == set.intersection(*(set(r) for r in result.reducts))


@pytest.mark.parametrize("seed", SEEDS)
def test_unknowns_that_discern_nothing(seed):
    X, y, _ = random_system(seed, unknown=0.3)
    result = reducts(X, unknown_discerns=False)
    assert sorted(result.reducts) == sorted(brute.known_pair_reducts(X))


@pytest.mark.parametrize("seed", SEEDS)
def test_greedy_reducts_are_true_reducts(seed):
    X, y, _ = random_system(seed)
    greedy = decision_reducts(X, y, exact_limit=0)
    exact = decision_reducts(X, y)
    assert greedy.method == "greedy"
    assert greedy.reducts and set(greedy.reducts) <= set(exact.reducts)
    assert greedy.core == exact.core


@pytest.mark.parametrize("seed", SEEDS)
def test_greedy_clause_search_with_unknowns(seed):
    # With unknowns that discern nothing the greedy search works on the clauses (Johnson).
    X, y, _ = random_system(seed, unknown=0.3)
    greedy = reducts(X, unknown_discerns=False, exact_limit=0)
    exact = set(brute.known_pair_reducts(X))
    assert greedy.method == "greedy" and greedy.reducts and set(greedy.reducts) <= exact
    assert set(greedy.core) == set.intersection(*(set(r) for r in exact))


@pytest.mark.parametrize("seed", SEEDS)
def test_greedy_approximate_reducts_are_minimal(seed):
    X, y, _ = random_system(seed)
    exact = decision_reducts(X, y, hitting_fraction=0.7)
    greedy = decision_reducts(X, y, hitting_fraction=0.7, exact_limit=0)
    assert greedy.method == "greedy" and greedy.reducts and set(greedy.reducts) <= set(exact.reducts)


@pytest.mark.parametrize("seed", SEEDS)
def test_approximate_reducts_hit_the_required_share(seed):
    X, y, _ = random_system(seed)
    masks, weights = discernibility_clauses(X, y)
    total = int(weights.sum())
    fraction = 0.8

    def hit(subset):
        return sum(int(w) for c, w in zip(masks, weights) if set(from_mask(int(c))) & set(subset))

    result = decision_reducts(X, y, hitting_fraction=fraction)
    expected = brute.minimal_subsets(X.shape[1], lambda s: hit(s) >= np.ceil(total * fraction - 1e-9))
    assert sorted(result.reducts) == sorted(expected)


@pytest.mark.parametrize("seed", SEEDS)
def test_absorb_keeps_exactly_the_minimal_clauses(seed):
    rng = np.random.default_rng(seed)
    clauses = rng.integers(1, 64, size=int(rng.integers(1, 30))).astype(np.uint64)
    kept = {int(c) for c in absorb(clauses)}
    values = [int(c) for c in clauses]
    expected = {c for c in values if not any(d != c and d & c == d for d in values)}
    assert kept == expected


@pytest.mark.parametrize("seed", SEEDS)
def test_minimal_rules_and_measures(seed):
    X, y, rng = random_system(seed, unknown=0.15)
    attrs = sorted(rng.choice(X.shape[1], size=int(rng.integers(1, X.shape[1] + 1)), replace=False).tolist())
    rules = induce_rules(X, y, attrs, possible_rules=False)
    got = set()
    for i in range(len(rules)):
        conditions = {int(k): int(rules.conditions[i, k]) for k in np.flatnonzero(rules.conditions[i] >= 0)}
        decision = int(rules.classes[rules.decision[i]])
        got.add((tuple(sorted(conditions.items())), decision))
        support, matches, class_size, n = brute.rule_measures(X, y, conditions, decision)
        assert (rules.support[i], rules.matches[i], rules.class_size[i]) == (support, matches, class_size)
        assert rules.strength[i] == pytest.approx(support / n)
        assert rules.certainty[i] == pytest.approx(1.0)
        assert rules.coverage[i] == pytest.approx(support / class_size)
    assert got == brute.minimal_rules(X, y, attrs)
    for measure in (rules.strength, rules.certainty, rules.coverage):
        assert np.all((measure >= 0) & (measure <= 1))


@pytest.mark.parametrize("seed", SEEDS)
def test_possible_and_elementary_rules_measures(seed):
    X, y, _ = random_system(seed, unknown=0.15)
    for rules in (induce_rules(X, y, possible_rules=True), induce_rules(X, y, minimal=False)):
        for i in range(len(rules)):
            tested = np.flatnonzero(rules.conditions[i] >= 0)
            conditions = {int(k): int(rules.conditions[i, k]) for k in tested}
            assert conditions, "a rule always tests at least one known answer"
            decision = int(rules.classes[rules.decision[i]])
            support, matches, class_size, _ = brute.rule_measures(X, y, conditions, decision)
            assert (rules.support[i], rules.matches[i], rules.class_size[i]) == (support, matches, class_size)
            assert 0 < rules.certainty[i] <= 1 and 0 < rules.coverage[i] <= 1


@pytest.mark.parametrize("seed", SEEDS[:10])
def test_rule_thresholds_filter(seed):
    X, y, _ = random_system(seed)
    rules = induce_rules(X, y, minimal=False)
    kept = rules.filter(certainty_threshold=0.5, coverage_threshold=0.5)
    assert np.all(kept.certainty >= 0.5) and np.all(kept.coverage >= 0.5)
    assert len(kept) == int(np.sum((rules.certainty >= 0.5) & (rules.coverage >= 0.5)))


def test_certainty_threshold_below_one_allows_shorter_rules():
    # Four objects share a1 = 0 and three of them have decision 0: at 0.75 certainty a1 = 0 alone qualifies.
    X = np.array([[0, 0], [0, 1], [0, 2], [0, 3], [1, 0]])
    y = np.array([0, 0, 0, 1, 1])
    strict = {tuple(r["conditions"].items()): r for r in induce_rules(X, y, possible_rules=False).as_dicts()}
    loose = {tuple(r["conditions"].items()): r
             for r in induce_rules(X, y, certainty_threshold=0.75, possible_rules=False).as_dicts()}
    assert (("a1", 0),) not in strict
    assert all(r["certainty"] == 1.0 for r in strict.values())
    assert loose[(("a1", 0),)]["certainty"] == pytest.approx(0.75)
    assert loose[(("a1", 0),)]["decision"] == 0
    # x0 needs a1 = 0 and a2 = 0 for certainty 1 (a2 = 0 alone also matches x4); at 0.75 a1 = 0 suffices.
    assert (("a1", 0), ("a2", 0)) in strict and (("a1", 0), ("a2", 0)) not in loose
