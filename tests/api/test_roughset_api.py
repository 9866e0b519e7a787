from __future__ import annotations

from tests.roughset.thesis_data import NAMES, RAW


def as_objects():
    """Table 3.3.14 in the contract's shape: o1..o10, a1..a10 (a1 = M/F), decision D."""
    return [{"id": f"o{i}", "attributes": dict(zip(NAMES, row[:10], strict=True)), "decision": row[10]}
            for i, row in enumerate(RAW, start=1)]


def test_analyze_table_3_3_14(client, analyst):
    body = client.post("/api/roughset/analyze", headers=analyst, json={"objects": as_objects()})
    assert body.status_code == 200, body.text
    result = body.json()
    assert sorted(map(sorted, result["elementary_sets"])) == sorted(
        [sorted(s) for s in (["o3", "o8", "o10"], ["o4", "o7"], ["o2", "o6"], ["o1"], ["o5"], ["o9"])])
    assert ["a4", "a7"] in result["reducts"] and ["a4", "a7", "a8"] not in result["reducts"]
    assert result["core"] == []
    assert ["a9"] in result["decision_reducts"]
    assert all(0 <= r["certainty"] <= 1 and 0 <= r["coverage"] <= 1 for r in result["rules"])


def test_analyze_bad_input_names_the_field(client, analyst, officer):
    good = [{"id": 1, "attributes": {"a": 1}, "decision": "x"}, {"id": 2, "attributes": {"a": 2}, "decision": "y"}]
    assert client.post("/api/roughset/analyze", headers=officer, json={"objects": good}).status_code == 403
    duplicate = [good[0], {**good[1], "id": 1}]
    response = client.post("/api/roughset/analyze", headers=analyst, json={"objects": duplicate})
    assert response.status_code == 422 and "id" in response.json()["message"]
    ragged = [good[0], {"id": 2, "attributes": {"b": 2}, "decision": "y"}]
    assert client.post("/api/roughset/analyze", headers=analyst, json={"objects": ragged}).status_code == 422
    unknown = client.post("/api/roughset/analyze", headers=analyst, json={"objects": good, "attributes": ["zz"]})
    assert unknown.status_code == 422 and "zz" in unknown.json()["message"]
