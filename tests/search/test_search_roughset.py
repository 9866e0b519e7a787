import numpy as np
import pytest

from app import vocabulary as vocab
from app.search.gallery import TrainingViews, encode_description
from app.search.methods.query import QueryMethod
from app.search.methods.roughset import RoughSetMethod, encode_views
from app.search.methods.roughset import encode_description as rs_encode

pytest.importorskip("app.roughset")


@pytest.fixture(scope="module")
def fitted(small_viewed):
    method = RoughSetMethod()
    method.fit(small_viewed.gallery, small_viewed.views)
    return method


def test_encoding_follows_table_3_3_10(make_record):
    d = encode_description(make_record(gender="M", age=33, height_cm=172.72, nose=None))
    x = rs_encode(d)
    assert x.tolist()[:3] == [0, vocab.age_band(33), vocab.height_band(172.72)]
    assert x[3 + vocab.FACIAL_KEYS.index("nose")] == -1
    views = TrainingViews.from_descriptions([0], [make_record(gender="F", age=None)])
    assert encode_views(views)[0, :2].tolist() == [1, -1]
    assert rs_encode(d, frozenset({"gender"})).tolist() == [0] + [-1] * 9


def test_ranks_only_persons_with_training_views(small_viewed):
    sim = small_viewed
    keep = sim.views.person >= 20  # persons 0-19 have no training views
    method = RoughSetMethod()
    method.fit(sim.gallery, sim.views.select(keep))
    ranking = method.rank(sim.gallery, sim.test_descriptions[:1], limit=len(sim.gallery))
    assert ranking.stats["not_rankable"] == 20
    assert set(ranking.candidates.tolist()) == set(range(20, len(sim.gallery)))
    assert not set(ranking.indices.tolist()) & set(range(20))
    assert np.all((ranking.scores >= 0) & (ranking.scores <= 1))


def test_ranks_the_true_person_far_above_chance(fitted, small_viewed):
    chance = 10 / len(small_viewed.gallery)
    assert small_viewed.hit_rate(fitted, 10) > 5 * chance


def test_beats_query_on_top_10_when_the_filter_loses_the_suspect(small_viewed_harsh):
    """Rough sets rank every person with views, the query only those its filter admits: with witnesses
    whose age or height often misses the window (first-principles simulator) rough sets rank better."""
    sim = small_viewed_harsh
    method = RoughSetMethod()
    method.fit(sim.gallery, sim.views)
    assert sim.hit_rate(method, 10) > sim.hit_rate(QueryMethod(use_confidence=False), 10)


def test_beats_query_when_labels_are_not_what_witnesses_see(fitted, small_viewed):
    """On the calibrated witnesses the query's filter keeps the suspect about 97 % of the time, but the
    expert's labels read to witnesses as look-alikes (the calibration's fit to the thesis's query top-10):
    rough sets, which learn from the witnesses' views, rank better at top-1 and top-10."""
    query = QueryMethod(use_confidence=False)
    for k in (1, 10):
        assert small_viewed.hit_rate(fitted, k) > small_viewed.hit_rate(query, k)


def test_query_wins_where_labels_agree_with_witnesses(small_viewed_labels_agree):
    """The other side of the same coin (calibrated_v1: labels agree with what witnesses see): the query,
    which matches labels, ranks better at top-1; which of the thesis's methods wins is a property of
    the labels, not of either method."""
    sim = small_viewed_labels_agree
    method = RoughSetMethod()
    method.fit(sim.gallery, sim.views)
    assert sim.hit_rate(QueryMethod(use_confidence=False), 1) > sim.hit_rate(method, 1)


def test_explanations_show_the_voting_rules(fitted, small_viewed):
    ranking = fitted.rank(small_viewed.gallery, small_viewed.test_descriptions[:1], limit=3)
    e = ranking.explanations[0]
    assert e["basis"] in ("rules", "partial", "nearest", "prior")
    if e["basis"] == "rules":
        assert e["rules_voting"] > 0 and e["rules"]
        x = dict(zip(vocab.ATTRIBUTE_KEYS, rs_encode(small_viewed.test_descriptions[0]).tolist()))
        assert {a for rule in e["rules"] for a in rule["conditions"]} <= set(e["agreed"])
        for rule in e["rules"]:
            assert rule["decision"] == int(ranking.indices[0])  # training labels are gallery rows
            assert all(x[a] == v for a, v in rule["conditions"].items())  # a fired rule matches the answers


def test_two_witnesses_fuse_into_one_ranking(fitted, small_viewed):
    d = small_viewed.test_descriptions
    ranking = fitted.rank(small_viewed.gallery, [d[0], d[1]], limit=10)
    assert len(ranking) == 10 and len(set(ranking.indices.tolist())) == 10
    assert len(ranking.explanations[0]["witnesses"]) == 2
    shares = [e["rule_vote_share"] for e in ranking.explanations]
    assert shares == sorted(shares, reverse=True)


def test_no_training_views_ranks_nobody(small_viewed):
    method = RoughSetMethod()
    method.fit(small_viewed.gallery, TrainingViews.empty())
    ranking = method.rank(small_viewed.gallery, small_viewed.test_descriptions[:1])
    assert len(ranking) == 0 and ranking.stats["not_rankable"] == len(small_viewed.gallery)
