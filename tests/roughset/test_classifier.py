"""RoughSetClassifier: rule firing, classification tables, majority vote and the full ranking."""

from __future__ import annotations

import numpy as np
import pytest

from app.roughset import DONT_CARE, UNKNOWN, RoughSetClassifier, RoughSetPrediction
from tests.roughset.thesis_data import D, NAMES, X


def consistent_system(seed: int, n_classes: int = 6, views: int = 4, m: int = 5, unknown: float = 0.0):
    """Noisy views of class prototypes, made consistent: duplicate rows take the first row's class."""
    rng = np.random.default_rng(seed)
    proto = rng.integers(0, 4, size=(n_classes, m))
    Xs = np.repeat(proto, views, axis=0)
    Xs = np.where(rng.random(Xs.shape) < 0.25, rng.integers(0, 4, size=Xs.shape), Xs)
    ys = np.repeat(np.arange(n_classes) * 10, views)  # labels need not be 0..P-1
    _, first, inverse = np.unique(Xs, axis=0, return_index=True, return_inverse=True)
    ys = ys[first][inverse.reshape(-1)]
    if unknown:
        Xs = np.where(rng.random(Xs.shape) < unknown, UNKNOWN, Xs)
    return Xs, ys, rng


def names(m):
    return [f"q{i}" for i in range(m)]


def check_prediction(model: RoughSetClassifier, p: RoughSetPrediction):
    assert sorted(p.classes.tolist()) == sorted(model.classes_.tolist())
    assert len(set(p.classes.tolist())) == model.classes_.size
    assert np.all((p.scores >= 0) & (p.scores <= 1))
    assert np.all(np.diff(p.scores) <= 1e-12)
    assert set(p.basis.tolist()) <= {"rules", "partial", "nearest", "prior"}
    assert p.votes.shape == (len(model.reducts_), model.classes_.size)


@pytest.mark.parametrize("seed", range(12))
def test_training_object_of_a_consistent_table_ranks_its_class_first(seed):
    Xs, ys, _ = consistent_system(seed)
    model = RoughSetClassifier().fit(Xs, ys, names(Xs.shape[1]))
    for row, label in zip(Xs, ys):
        p = model.rank(row)
        check_prediction(model, p)
        assert p.classes[0] == label
        assert p.majority == label
        assert p.score_basis == "rules"


def test_thesis_table_objects_rank_their_decision_first():
    model = RoughSetClassifier().fit(X, D, NAMES)
    assert model.report_["reduct_method"] == "exact"
    assert model.reducts_[0] == (8,)  # {a9}: the shortest decision reduct comes first
    for row, label in zip(X, D):
        assert model.rank(row).classes[0] == label


@pytest.mark.parametrize("seed", range(8))
def test_fired_rules_votes_and_scores_match_a_rule_by_rule_count(seed):
    Xs, ys, rng = consistent_system(seed, unknown=0.1)
    model = RoughSetClassifier().fit(Xs, ys, names(Xs.shape[1]))
    for _ in range(10):
        x = rng.integers(0, 4, size=Xs.shape[1])
        x[rng.random(x.size) < 0.2] = UNKNOWN
        p = model.rank(x)
        check_prediction(model, p)
        shares = np.zeros_like(p.votes)
        for lib in range(len(model.reducts_)):
            library = model.library(lib)
            fired_here = []
            for i in range(len(library)):
                cond = library.conditions[i]
                tested = cond != DONT_CARE
                if np.all(cond[tested] == x[tested]):  # an unknown answer (-1) never equals a code
                    fired_here.append(i)
            counts = np.bincount(library.decision[fired_here], minlength=model.classes_.size)
            assert np.array_equal(p.votes[lib], counts)
            assert len(p.fired[lib]) == len(fired_here)
            if counts.sum():
                shares[lib] = counts / counts.sum()
        if p.score_basis == "rules":
            by_class = dict(zip(model.classes_.tolist(), shares.mean(axis=0)))
            assert np.allclose(p.scores, [by_class[c] for c in p.classes.tolist()])


def test_unknown_answer_never_fires_a_rule_that_tests_it():
    model = RoughSetClassifier().fit(X, D, NAMES)
    x = X[8].copy()  # o9
    x[6] = UNKNOWN  # a7 unknown
    p = model.rank(x)
    for ids in p.fired:
        for rule in model.rule_dicts(ids):
            assert "a7" not in rule["conditions"]
            for name, value in rule["conditions"].items():
                assert x[NAMES.index(name)] == value


def test_all_unknown_vector_is_ranked_by_class_frequency():
    Xs, ys, _ = consistent_system(3)
    model = RoughSetClassifier().fit(Xs, ys, names(Xs.shape[1]))
    p = model.rank(np.full(Xs.shape[1], UNKNOWN))
    check_prediction(model, p)
    assert p.score_basis == "prior" and p.majority is None
    labels, counts = np.unique(ys, return_counts=True)
    expected = [int(labels[i]) for i in np.lexsort((labels, -counts))]
    assert p.classes.tolist() == expected
    assert np.allclose(p.scores, np.sort(counts)[::-1] / ys.size)


def test_vector_that_fires_nothing_still_gets_a_full_ranking():
    model = RoughSetClassifier().fit(X, D, NAMES)
    x = np.full(10, 99)  # every answer outside the training codes
    x[3] = 4  # a4 = 4: o5 (decision 3) and o9 (decision 1)
    p = model.rank(x)
    check_prediction(model, p)
    assert all(len(ids) == 0 for ids in p.fired)
    assert p.score_basis in ("partial", "nearest")
    assert set(p.classes[:2].tolist()) == {1, 3}


def test_partial_matching_fallback_path_gives_the_same_ranking():
    Xs, ys, rng = consistent_system(5, unknown=0.1)
    fast = RoughSetClassifier().fit(Xs, ys, names(Xs.shape[1]))
    slow = RoughSetClassifier(partial_table_limit=0).fit(Xs, ys, names(Xs.shape[1]))
    assert slow._compiled.partial is None and fast._compiled.partial is not None
    tests = np.where(rng.random((30, Xs.shape[1])) < 0.3, UNKNOWN, rng.integers(0, 5, size=(30, Xs.shape[1])))
    for a, b in zip(fast.rank_many(tests), slow.rank_many(tests)):
        assert a.classes.tolist() == b.classes.tolist()
        assert np.allclose(a.scores, b.scores)


def test_rank_many_equals_rank():
    Xs, ys, rng = consistent_system(7)
    model = RoughSetClassifier().fit(Xs, ys, names(Xs.shape[1]))
    batch = model.rank_many(Xs[:6])
    for row, p in zip(Xs[:6], batch):
        q = model.rank(row)
        assert p.classes.tolist() == q.classes.tolist() and np.array_equal(p.scores, q.scores)


def test_majority_is_the_most_named_library_winner():
    Xs, ys, rng = consistent_system(11, n_classes=8)
    model = RoughSetClassifier().fit(Xs, ys, names(Xs.shape[1]))
    assert len(model.reducts_) > 1
    for row in Xs[::3]:
        p = model.rank(row)
        named = [w for w in p.library_winners if w is not None]
        counts = {c: named.count(c) for c in named}
        assert p.majority_votes == max(counts.values())
        assert counts[p.majority] == p.majority_votes
        for lib, winner in enumerate(p.library_winners):
            if winner is not None:
                code = model.classes_.tolist().index(winner)
                assert p.votes[lib, code] == p.votes[lib].max()


def test_explain_lists_the_fired_rules_of_a_class():
    model = RoughSetClassifier().fit(X, D, NAMES)
    p = model.rank(X[3])  # o4
    explained = model.explain(p, 1)
    assert explained
    for rule in explained:
        assert rule["decision"] == 1
        assert all(X[3][NAMES.index(k)] == v for k, v in rule["conditions"].items())
        assert rule["reducts"] and all(set(rule["conditions"]) <= set(r) for r in rule["reducts"])


def test_training_unknowns_never_become_conditions():
    Xs, ys, _ = consistent_system(2, unknown=0.3)
    model = RoughSetClassifier().fit(Xs, ys, names(Xs.shape[1]))
    assert len(model.rules_) > 0
    assert not np.any(model.rules_.conditions == UNKNOWN)


def test_thresholds_are_applied():
    Xs, ys, _ = consistent_system(4, views=6)
    model = RoughSetClassifier(coverage_threshold=0.3).fit(Xs, ys, names(Xs.shape[1]))
    assert np.all(model.rules_.coverage >= 0.3 - 1e-12)
    assert np.all(model.rules_.certainty == 1.0)
    looser = RoughSetClassifier(certainty_threshold=0.5).fit(Xs, ys, names(Xs.shape[1]))
    assert np.all(looser.rules_.certainty >= 0.5)


def test_accuracy_filter_on_an_inconsistent_table():
    Xs = np.array([[0, 0], [0, 0], [0, 1], [1, 1], [1, 0]])
    ys = np.array([0, 1, 0, 1, 1])  # x0 and x1 conflict
    model = RoughSetClassifier(accuracy_threshold=1.0).fit(Xs, ys, ["p", "q"])
    assert model.report_["accuracy_filter_relaxed"]
    assert all(acc < 1.0 for acc in model.reduct_accuracy_)
    lenient = RoughSetClassifier(accuracy_threshold=0.1).fit(Xs, ys, ["p", "q"])
    assert not lenient.report_["accuracy_filter_relaxed"]
    assert all(acc >= 0.1 for acc in lenient.reduct_accuracy_)
    check_prediction(lenient, lenient.rank(np.array([0, 0])))


def test_approximate_reducts_are_filtered_by_accuracy():
    Xs, ys, _ = consistent_system(9, n_classes=8, m=6)
    model = RoughSetClassifier(hitting_fraction=0.9, accuracy_threshold=0.8).fit(Xs, ys, names(6))
    assert all(acc >= 0.8 for acc in model.reduct_accuracy_) or model.report_["accuracy_filter_relaxed"]
    check_prediction(model, model.rank(Xs[0]))


def test_greedy_reducts_when_exact_search_is_off():
    Xs, ys, _ = consistent_system(6)
    model = RoughSetClassifier(exact_limit=0).fit(Xs, ys, names(Xs.shape[1]))
    assert model.report_["reduct_method"] == "greedy"
    assert model.rank(Xs[0]).classes[0] == ys[0]


def test_bad_input_is_refused():
    model = RoughSetClassifier()
    with pytest.raises(ValueError, match="names"):
        model.fit(X, D, NAMES[:-1])
    with pytest.raises(RuntimeError):
        model.rank(X[0])
    model.fit(X, D, NAMES)
    with pytest.raises(ValueError, match="10 codes"):
        model.rank(X[0][:5])
    with pytest.raises(ValueError):
        model.rank(np.full(10, -5))
    with pytest.raises(ValueError):
        RoughSetClassifier(coverage_threshold=1.5)
    with pytest.raises(ValueError):
        RoughSetClassifier(vote="loudest")


def test_rank_many_in_several_blocks_equals_rank(monkeypatch):
    import app.roughset.classifier as classifier_module

    Xs, ys, rng = consistent_system(8, unknown=0.1)
    model = RoughSetClassifier().fit(Xs, ys, names(Xs.shape[1]))
    tests = np.where(rng.random((23, Xs.shape[1])) < 0.2, UNKNOWN, rng.integers(0, 5, size=(23, Xs.shape[1])))
    monkeypatch.setattr(classifier_module, "_BATCH_CELLS", 1)  # one vector per block
    single_blocks = model.rank_many(tests)
    monkeypatch.undo()
    together = model.rank_many(tests)
    for row, a, b in zip(tests, single_blocks, together):
        c = model.rank(row)
        for p in (a, b):
            assert p.classes.tolist() == c.classes.tolist() and np.allclose(p.scores, c.scores)
            assert p.majority == c.majority and p.library_winners == c.library_winners
            assert all(np.array_equal(f, g) for f, g in zip(p.fired, c.fired))


@pytest.mark.parametrize("seed", range(6))
def test_classes_without_votes_follow_the_nearest_view(seed):
    Xs, ys, rng = consistent_system(seed, n_classes=8, unknown=0.1)
    model = RoughSetClassifier(coverage_threshold=0.5).fit(Xs, ys, names(Xs.shape[1]))  # sparse rules
    used = sorted({a for r in model.reducts_ for a in r})
    for _ in range(10):
        x = np.where(rng.random(Xs.shape[1]) < 0.2, UNKNOWN, rng.integers(0, 4, size=Xs.shape[1]))
        p = model.rank(x)
        check_prediction(model, p)
        asked = [a for a in used if x[a] != UNKNOWN]
        best = {}
        for row, label in zip(Xs, ys):
            share = sum(row[a] == x[a] for a in asked) / len(asked) if asked else 0.0
            best[label] = max(best.get(label, 0.0), share)
        unvoted = [c for c, b in zip(p.classes.tolist(), p.basis.tolist()) if b != "rules"]
        assert all(best[a] >= best[b] - 1e-12 for a, b in zip(unvoted, unvoted[1:]))
        if p.score_basis == "nearest":
            assert np.allclose(p.scores, [best[c] for c in p.classes.tolist()])
