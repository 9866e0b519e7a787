"""Issue 19 item 1: every ranking method uses an answer said as a range as a range."""

from __future__ import annotations

import numpy as np
import pytest

from app.search.gallery import Gallery, encode_description
from app.search.methods.query import QueryMethod
from app.search.methods.roughset import RoughSetMethod, encode_alternatives
from app.search.methods.witness_model import WitnessModel
from tests.search.conftest import record


def _gallery(ages, heights):
    return Gallery.from_records([record(age=a, height_cm=h) for a, h in zip(ages, heights)])


def test_query_filters_a_range_widened_by_the_window_or_alone():
    gallery = _gallery([24, 25, 26, 30, 35, 36, 40, 41], [165.0] * 8)
    d = encode_description(record(age={"from": 31, "to": 35}, height_cm=None))
    widened = QueryMethod(use_confidence=False).rank(gallery, [d], limit=10)
    assert sorted(gallery.age[widened.candidates].tolist()) == [26, 30, 35, 36, 40]
    alone = QueryMethod(use_confidence=False, widen_ranges=False).rank(gallery, [d], limit=10)
    assert sorted(gallery.age[alone.candidates].tolist()) == [35]
    # The closeness is the distance from the range, 0 inside it: 35 first, then 30 and 36 (1 year off
    # either end), then 26 and 40 (5 off).
    order = gallery.age[widened.indices].tolist()
    assert order[0] == 35 and set(order[1:3]) == {30, 36} and set(order[3:]) == {26, 40}
    exact = encode_description(record(age=33, height_cm=None))
    assert sorted(gallery.age[QueryMethod(use_confidence=False).rank(gallery, [exact]).candidates].tolist()) == [30, 35, 36]


def test_roughset_range_over_two_bands_matches_rules_of_either():
    d = encode_description(record(age={"from": 28, "to": 33}, height_cm={"from": 174, "to": 183}))
    rows = encode_alternatives(d)
    assert sorted(int(r[1]) for r in rows) == [3, 4] and {int(r[2]) for r in rows} == {5}  # 26-30, 31-35; 5.7-6.0 ft
    gallery = _gallery([29, 34, 50], [178.0, 178.0, 178.0])
    from app.search.gallery import TrainingViews

    # Person 0 was always said to be 26-30, person 1 31-35, person 2 46-50; faces identical.
    views = TrainingViews.from_descriptions([0, 0, 1, 1, 2, 2], [record(age=a, height_cm=178.0)
                                                                 for a in (27, 29, 32, 34, 48, 49)], "viewed")
    method = RoughSetMethod()
    method.fit(gallery, views)
    ranking = method.rank(gallery, [d], limit=3)
    top_two = set(ranking.indices[:2].tolist())
    assert top_two == {0, 1} and ranking.scores[0] == ranking.scores[1] > ranking.scores[2]
    single = method.rank(gallery, [encode_description(record(age={"from": 31, "to": 35}, height_cm=None))], limit=3)
    assert int(single.indices[0]) == 1 and single.scores[0] > single.scores[1]


def test_witness_model_likelihood_over_a_range(small_viewed):
    model = WitnessModel()
    model.fit(small_viewed.gallery, small_viewed.views)
    # Records equal but for age: one inside the range's middle, one at its edge, one far outside.
    gallery = _gallery([33, 31, 45], [170.0, 170.0, 170.0])
    ranged = model.rank(gallery, [encode_description(record(age={"from": 31, "to": 35}))], limit=3)
    exact = model.rank(gallery, [encode_description(record(age=33))], limit=3)
    by_row = dict(zip(ranged.indices.tolist(), ranged.scores.tolist()))
    exact_row = dict(zip(exact.indices.tolist(), exact.scores.tolist()))
    assert by_row[2] < 0.01 * min(by_row[0], by_row[1])  # 45 is far outside 31-35
    # The range spreads the likelihood over it: its edge (31) is closer to its middle (33) than an exact
    # "33" makes it.
    assert by_row[1] / by_row[0] > exact_row[1] / exact_row[0]
    contribution = ranged.explanations[0]["contributions"]["age"]
    assert contribution["answer"] == {"from": 31, "to": 35} and contribution["said"] == "31-35 years"
    assert contribution["agrees"] is True


@pytest.mark.parametrize("value", [{"from": 31, "to": 35}, 33])
def test_encoded_bounds(value):
    d = encode_description(record(age=value))
    low, high = d.bounds("age")
    assert (low, high) == ((31.0, 35.0) if isinstance(value, dict) else (33.0, 33.0))
    assert d.answer("age") == value and d.age == 33
    assert np.isfinite(d.height) and d.bounds("height_cm") == (165.0, 165.0)
