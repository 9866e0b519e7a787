"""Issue 19 item 1: every answer is kept and returned exactly as the witness gave it (a range stays a
range), out-of-domain ranges are 422s naming the field, records stay exact, and explanations quote the
answer as said."""

from __future__ import annotations

from tests.api.test_csv_import import post_csv

RECORDS = ("external_id,gender,age,height_cm,face_type,face_tone,eye_shape,eyebrow,lip,nose,special_mark\n"
           "R-1,M,33,178,4,2,4,1,6,1,1\n"    # inside 31-35 and 174-183
           "R-2,M,38,178,4,2,4,1,6,1,1\n"    # 3 years above the range: out unless widened
           "R-3,M,31,175,4,2,5,1,6,1,1\n"    # inside, one face answer differs
           "R-4,M,50,178,4,2,4,1,6,1,1\n")   # far outside
SAID = {"gender": "M", "age": {"from": 31, "to": 35}, "height_cm": {"from": 174, "to": 183}, "face_type": 4,
        "face_tone": 2, "eye_shape": 4, "eyebrow": 1, "lip": 6, "nose": 1, "special_mark": 1}
VIEW_HEADER = "person_external_id,gender,age,height_cm,face_type,face_tone,eye_shape,eyebrow,lip,nose,special_mark\n"


def _case(client, officer, reference="AS-1"):
    response = client.post("/api/cases", headers=officer, json={"reference": reference, "title": "ranges"})
    assert response.status_code == 201, response.text
    return response.json()


def test_statement_with_ranges_round_trips_exactly(client, officer):
    case = _case(client, officer)
    body = {"witness": "A", "description": SAID, "viewing_condition": "viewed",
            "confidences": {"age": "unsure"}}
    created = client.post(f"/api/cases/{case['id']}/statements", headers=officer, json=body)
    assert created.status_code == 201, created.text
    assert created.json()["description"]["age"] == {"from": 31, "to": 35}
    got = client.get(f"/api/statements/{created.json()['id']}", headers=officer).json()
    assert {k: got["description"][k] for k in SAID} == SAID
    # The JSON text, not only the values: whole numbers stay whole ("174", not "174.0").
    raw = client.get(f"/api/statements/{created.json()['id']}", headers=officer).text

    assert '"height_cm":{"from":174,"to":183}' in raw.replace(" ", "")
    correction = {**body, "description": {**SAID, "age": 40}, "reason": "witness corrected the age"}
    corrected = client.post(f"/api/statements/{created.json()['id']}/corrections", headers=officer, json=correction)
    assert corrected.status_code == 201 and corrected.json()["description"]["age"] == 40
    assert corrected.json()["description"]["height_cm"] == {"from": 174, "to": 183}


def test_draft_keeps_ranges(client, officer):
    case = _case(client, officer, "AS-2")
    data = {"answers": {"age": {"from": 21, "to": 25}, "height_cm": {"from": 165, "to": 174}}, "step": 3}
    assert client.put(f"/api/cases/{case['id']}/draft", headers=officer, json={"data": data}).status_code == 200
    assert client.get(f"/api/cases/{case['id']}/draft", headers=officer).json()["data"] == data


def test_bad_ranges_are_422_naming_the_field(client, officer):
    case = _case(client, officer, "AS-3")
    for bad, words in [({"from": 40, "to": 30}, '"from" must not exceed "to"'),
                       ({"from": 5, "to": 30}, "10-100 years"),
                       ({"from": 31}, 'exactly "from" and "to"'),
                       ({"from": 31.5, "to": 35}, "whole years"),
                       ({"from": 31, "to": 35, "sure": True}, 'exactly "from" and "to"')]:
        response = client.post(f"/api/cases/{case['id']}/statements", headers=officer,
                               json={"witness": "A", "description": {"age": bad}, "viewing_condition": "viewed"})
        assert response.status_code == 422, bad
        message = response.json()["message"]
        assert "age" in message and words in message, message
    response = client.post("/api/search", headers=officer,
                           json={"description": {"height_cm": {"from": 100, "to": 183}}, "method": "query"})
    assert response.status_code == 422 and "height_cm" in response.json()["message"]
    assert "120-230" in response.json()["message"]
    assert client.get(f"/api/cases/{case['id']}/statements", headers=officer).json() == []


def test_records_stay_exact(client, analyst):
    from tests.api_fixtures import person_payload

    response = client.post("/api/persons", headers=analyst, json=person_payload("EX-1", age={"from": 31, "to": 35}))
    assert response.status_code == 422 and "one number" in response.json()["message"]
    person = client.post("/api/persons", headers=analyst, json=person_payload("EX-2")).json()
    response = client.patch(f"/api/persons/{person['id']}", headers=analyst,
                            json={"height_cm": {"from": 170, "to": 180}})
    assert response.status_code == 422 and "height_cm" in response.json()["message"]
    csv = ("external_id,gender,age,height_cm,face_type,face_tone,eye_shape,eyebrow,lip,nose,special_mark\n"
           "EX-3,F,31-35,162,4,2,3,1,6,1,1\n")
    response = post_csv(client, analyst, csv)
    assert response.status_code == 422
    assert [e["column"] for e in response.json()["errors"]] == ["age"]


def test_views_keep_ranges_json_and_csv(client, analyst):
    assert post_csv(client, analyst, RECORDS).status_code == 200
    created = client.post("/api/views", headers=analyst, json={"person_external_id": "R-1", "description": SAID})
    assert created.status_code == 201, created.text
    assert created.json()["description"]["age"] == {"from": 31, "to": 35}
    csv = VIEW_HEADER + "R-3,M,26-30,165-174,4,2,5,1,6,1,1\nR-2,M,38,173.74-182.88,4,2,4,1,6,1,1\n"
    assert post_csv(client, analyst, csv, path="/api/views/import").status_code == 200
    views = {(v["person_external_id"]): v["description"]
             for v in client.get("/api/views", headers=analyst).json()["items"]}
    assert views["R-1"]["height_cm"] == {"from": 174, "to": 183}
    assert views["R-3"]["age"] == {"from": 26, "to": 30} and views["R-3"]["height_cm"] == {"from": 165, "to": 174}
    assert views["R-2"]["age"] == 38 and views["R-2"]["height_cm"] == {"from": 173.74, "to": 182.88}
    bad = VIEW_HEADER + "R-3,M,35-31,165,4,2,5,1,6,1,1\n"
    response = post_csv(client, analyst, bad, path="/api/views/import")
    assert response.status_code == 422 and response.json()["errors"][0]["column"] == "age"


def test_search_request_is_stored_as_said_and_explained_as_said(client, analyst, officer):
    assert post_csv(client, analyst, RECORDS).status_code == 200
    case = _case(client, officer, "AS-4")
    body = client.post("/api/search", headers=officer,
                       json={"description": SAID, "method": "query", "case_id": case["id"]}).json()
    # The range +-5 years is the window: R-2 (38, within 26-40) kept, R-4 (50) filtered out.
    assert [r["person"]["external_id"] for r in body["results"]] == ["R-1", "R-2", "R-3"]
    assert body["results"][0]["explanation"]["filters"]["age"]["admitted"] == [26, 40]
    filters = body["results"][0]["explanation"]["filters"]
    assert filters["age"]["said"] == "31-35 years" and filters["height_cm"]["said"] == "5.7-6.0 ft"
    grid = {row["key"]: row for row in body["results"][0]["grid"]}
    assert grid["age"]["said"] == [{"from": 31, "to": 35}] and grid["age"]["said_text"] == "31-35 years"
    assert grid["age"]["record_text"] == "33 years" and grid["age"]["verdict"] == "agrees"
    assert grid["height_cm"]["said_text"] == "5.7-6.0 ft"
    stored = client.get(f"/api/searches/{body['search_id']}", headers=officer).json()
    assert stored["request"]["descriptions"][0]["age"] == {"from": 31, "to": 35}
    assert stored["request"]["descriptions"][0]["height_cm"] == {"from": 174, "to": 183}
    runs = client.get(f"/api/cases/{case['id']}/searches", headers=officer).json()
    assert runs[0]["request"]["descriptions"][0]["age"] == {"from": 31, "to": 35}


def test_every_method_ranks_with_ranges(client, analyst, officer):
    assert post_csv(client, analyst, RECORDS).status_code == 200
    views = VIEW_HEADER + "".join(f"R-{i},M,{a},{h},4,2,{e},1,6,1,1\n" for i, a, h, e in
                                  [(1, "31-35", "174-183", 4), (1, "33", "178", 4), (2, "36-40", "174-183", 4),
                                   (2, "38", "178", 4), (3, "31", "175", 5), (4, "50", "178", 4)])
    assert post_csv(client, analyst, views, path="/api/views/import").status_code == 200
    for method in ("query", "roughset", "witness_model"):
        response = client.post("/api/search", headers=officer, json={"description": SAID, "method": method})
        assert response.status_code == 200, (method, response.text)
        ids = [r["person"]["external_id"] for r in response.json()["results"]]
        assert ids[0] == "R-1", (method, ids)
