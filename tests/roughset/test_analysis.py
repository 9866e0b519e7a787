"""analyze(): the POST /api/roughset/analyze answer and its input errors."""

from __future__ import annotations

import json

import pytest

from app.roughset import MAX_OBJECTS, RoughSetInputError, analyze
from tests.roughset import brute
from tests.roughset.thesis_data import RAW

CONTRACT_KEYS = {"elementary_sets", "reducts", "decision_reducts", "core", "classes", "rules"}


def thesis_objects():
    return [{"id": f"o{i + 1}", "attributes": {f"a{k + 1}": row[k] for k in range(10)}, "decision": row[10]}
            for i, row in enumerate(RAW)]


def test_contract_shape_and_json():
    out = analyze(thesis_objects())
    assert CONTRACT_KEYS <= set(out)
    json.dumps(out)  # plain JSON types only
    for cls in out["classes"]:
        assert {"decision", "lower", "upper", "accuracy"} <= set(cls)
    for rule in out["rules"]:
        assert set(rule) == {"conditions", "decision", "support", "strength", "certainty", "coverage"}


def test_thesis_table_answer():
    out = analyze(thesis_objects())
    assert sorted(map(sorted, out["elementary_sets"])) == sorted(
        map(sorted, [["o1"], ["o2", "o6"], ["o3", "o8", "o10"], ["o4", "o7"], ["o5"], ["o9"]]))
    from tests.roughset.thesis_data import D, X
    expected = sorted([[f"a{k + 1}" for k in r] for r in brute.ind_reducts(X)])
    assert sorted(out["reducts"]) == expected
    expected = sorted([[f"a{k + 1}" for k in r] for r in brute.pos_reducts(X, D)])
    assert sorted(out["decision_reducts"]) == expected
    assert out["core"] == [] and out["method"] == "exact"
    assert {c["decision"]: sorted(c["lower"]) for c in out["classes"]} == {
        2: sorted(["o1", "o2", "o6"]), 3: sorted(["o3", "o5", "o8", "o10"]), 1: sorted(["o4", "o7", "o9"])}
    # a1 keeps its string values; rules quote them back.
    gender_rules = [r for r in out["rules"] if "a1" in r["conditions"]]
    assert gender_rules and all(r["conditions"]["a1"] in ("M", "F") for r in gender_rules)
    assert {"conditions": {"a1": "F"}, "decision": 3, "support": 4, "strength": 0.4, "certainty": 1.0,
            "coverage": 1.0} in out["rules"]


def test_rules_measures_are_consistent_with_the_objects():
    objects = thesis_objects()
    out = analyze(objects)
    n = len(objects)
    for rule in out["rules"]:
        matching = [o for o in objects if all(o["attributes"][k] == v for k, v in rule["conditions"].items())]
        support = sum(1 for o in matching if o["decision"] == rule["decision"])
        class_size = sum(1 for o in objects if o["decision"] == rule["decision"])
        assert rule["support"] == support
        assert rule["strength"] == pytest.approx(support / n)
        assert rule["certainty"] == pytest.approx(support / len(matching))
        assert rule["coverage"] == pytest.approx(support / class_size)


def test_inconsistent_objects_get_possible_rules_and_boundaries():
    objects = [
        {"id": 1, "attributes": {"colour": "red", "size": 1}, "decision": "yes"},
        {"id": 2, "attributes": {"colour": "red", "size": 1}, "decision": "no"},
        {"id": 3, "attributes": {"colour": "blue", "size": 1}, "decision": "no"},
        {"id": 4, "attributes": {"colour": "blue", "size": 2.0}, "decision": "yes"},
    ]
    out = analyze(objects)
    by_decision = {c["decision"]: c for c in out["classes"]}
    assert by_decision["yes"]["lower"] == [4] and sorted(by_decision["yes"]["upper"]) == [1, 2, 4]
    assert by_decision["yes"]["accuracy"] == pytest.approx(1 / 3)
    assert sorted(out["positive_region"]) == [3, 4]
    uncertain = [r for r in out["rules"] if r["certainty"] < 1]
    assert {(r["decision"], r["certainty"]) for r in uncertain} == {("yes", 0.5), ("no", 0.5)}
    assert all(r["conditions"] == {"colour": "red", "size": 1} for r in uncertain)


def test_values_are_typed_and_null_is_unknown():
    objects = [
        {"id": "a", "attributes": {"x": 1, "flag": True}, "decision": 0},
        {"id": "b", "attributes": {"x": 1.0, "flag": 1}, "decision": 1},
        {"id": "c", "attributes": {"x": None, "flag": True}, "decision": 0},
        {"id": "d", "attributes": {"x": 1.0, "flag": True}, "decision": 0},
    ]
    out = analyze(objects)
    # 1 and 1.0 are one value, true and 1 are two; null is its own value in the partition.
    assert sorted(map(sorted, out["elementary_sets"])) == [["a", "d"], ["b"], ["c"]]
    assert all(v is not None for r in out["rules"] for v in r["conditions"].values())


def test_attribute_subset():
    out = analyze(thesis_objects(), attributes=["a9", "a1"])
    assert out["attributes"] == ["a9", "a1"]
    assert all(set(r) <= {"a9", "a1"} for r in out["reducts"])
    assert sorted(map(sorted, out["elementary_sets"])) == sorted(
        map(sorted, [["o1", "o2", "o6"], ["o3", "o5", "o8", "o10"], ["o4", "o7", "o9"]]))


@pytest.mark.parametrize("objects, attributes, field, words", [
    ([], None, "objects", "non-empty"),
    ([{"id": 1, "attributes": {"x": 1}, "decision": 0}, {"id": 1, "attributes": {"x": 2}, "decision": 1}],
     None, "objects[1].id", "duplicate"),
    ([{"id": 1, "attributes": {"x": 1}, "decision": 0}], ["y"], "attributes", "no object has"),
    ([{"id": 1, "attributes": {"x": 1}, "decision": 0}, {"id": 2, "attributes": {"z": 1}, "decision": 0}],
     None, "objects[1].attributes", "same attributes"),
    ([{"id": 1, "attributes": {"x": [1]}, "decision": 0}], None, "objects[0].attributes.x",
     "strings, numbers"),
    ([{"id": 1, "attributes": {"x": 1}}], None, "objects[0]", "decision"),
    ([{"id": 1, "attributes": {"x": 1}, "decision": None}], None, "objects[0].decision", "decision"),
    ([{"id": None, "attributes": {"x": 1}, "decision": 0}], None, "objects[0].id", "id"),
    ([{"id": 1, "attributes": {"x": float("nan")}, "decision": 0}], None, "objects[0].attributes.x",
     "finite"),
])
def test_bad_input_names_the_problem(objects, attributes, field, words):
    with pytest.raises(RoughSetInputError, match=words) as info:
        analyze(objects, attributes)
    assert info.value.field == field
    assert isinstance(info.value, ValueError)


def test_too_many_objects():
    objects = [{"id": i, "attributes": {"x": i % 3}, "decision": 0} for i in range(MAX_OBJECTS + 1)]
    with pytest.raises(RoughSetInputError, match=str(MAX_OBJECTS)):
        analyze(objects)
