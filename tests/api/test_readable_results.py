"""Issue 19 items 3, 4, 5, 8 (thumbnails) and 10 (CSV): readable results, rough-set rules on the
witness's answers, persons a method cannot rank, past searches reopened, a record's appearances, one
audit event per results page, and every bad cell of a CSV file reported."""

from __future__ import annotations

from sqlalchemy import select

from app.audit.models import AuditEvent
from tests.api.image_samples import FACE
from tests.api.test_answers_as_said import RECORDS, SAID, VIEW_HEADER
from tests.api.test_csv_import import post_csv

# R-3's witnesses said Protruding (4) though its record says Upturned (5); R-1's said Hooded (3).
VIEWS = VIEW_HEADER + "".join(f"R-{i},M,{a},{h},4,2,{e},1,6,1,1\n" for i, a, h, e in
                              [(1, "31-35", "174-183", 3), (1, "33", "178", 3), (2, "36-40", "174-183", 2),
                               (2, "38", "178", 2), (3, "31", "175", 4), (3, "32", "176", 4)])


def _events(db, action):
    return db.scalars(select(AuditEvent).where(AuditEvent.action == action)).all()


def test_methods_are_described_in_words(client, officer):
    methods = client.get("/api/search/methods", headers=officer).json()
    assert {m["name"] for m in methods} >= {"query", "roughset", "witness_model"}
    for m in methods:
        assert m["label"] and "_" not in m["label"] and m["label"] != m["name"]
        assert len(m["how_it_works"]) > 80 and "3.3." not in m["how_it_works"] and "section" not in m["how_it_works"]
        assert m["score_meaning"]
        assert m["description"] and m["state"] in ("ready", "training")  # the contract's fields stay


def test_query_ties_relative_scores_and_weight(client, analyst, officer):
    records = ("external_id,gender,age,height_cm,face_type,face_tone,eye_shape,eyebrow,lip,nose,special_mark\n"
               + "".join(f"T-{i},F,30,165,{f},2,3,1,6,1,1\n" for i, f in enumerate([4, 4, 4, 1, 1], start=1)))
    assert post_csv(client, analyst, records).status_code == 200
    witness = {"gender": "F", "age": 30, "height_cm": 165, "face_type": 4, "face_tone": 2, "eye_shape": 3,
               "eyebrow": 1, "lip": 6, "nose": 1, "special_mark": 1}
    body = client.post("/api/search", headers=officer, json={"description": witness, "method": "query"}).json()
    results = body["results"]
    assert [r["score"] for r in results] == [1.0, 1.0, 1.0, 6 / 7, 6 / 7]
    assert [r["tie_group"] for r in results] == [1, 1, 1, 2, 2] and all(r["tied"] for r in results)
    assert body["top_ties"] == 3 and results[3]["relative_score"] == round(6 / 7, 6)
    assert body["carrying_weight"] == 5 and "0.1" in body["weight_rule"]
    grid = {row["key"]: row for row in results[3]["grid"]}
    assert grid["face_type"]["verdict"] == "disagrees" and grid["face_type"]["said_text"] == "Oval (4)"
    assert grid["face_type"]["record_text"] == "Oblong (1)" and grid["nose"]["verdict"] == "agrees"
    assert grid["age"]["said_text"] == "30 years" and grid["age"]["verdict"] == "agrees"
    assert body["unranked"] == [] and body["unranked_total"] == 0
    trusted = client.post("/api/search", headers=officer,
                          json={"description": witness, "method": "query", "trusted": ["gender", "nose"]}).json()
    assert {row["key"]: row["verdict"] for row in trusted["results"][0]["grid"]}["face_type"] == "not_compared"


def test_weight_counts_only_results_near_the_top(client, analyst, officer):
    assert post_csv(client, analyst, RECORDS).status_code == 200
    assert post_csv(client, analyst, VIEWS, path="/api/views/import").status_code == 200
    body = client.post("/api/search", headers=officer, json={"description": SAID, "method": "witness_model"}).json()
    relative = [r["relative_score"] for r in body["results"]]
    assert relative[0] == 1.0 and relative == sorted(relative, reverse=True)
    assert body["carrying_weight"] == sum(1 for x in relative if x >= 0.1) < len(relative)


def test_roughset_rules_quote_the_witness_and_unranked_are_listed(client, analyst, officer):
    assert post_csv(client, analyst, RECORDS).status_code == 200
    assert post_csv(client, analyst, VIEWS, path="/api/views/import").status_code == 200
    body = client.post("/api/search", headers=officer, json={"description": SAID, "method": "roughset"}).json()
    top = body["results"][0]
    assert top["person"]["external_id"] == "R-3" and top["person"]["eye_shape"] == 5
    rules = top["explanation"]["rules"]
    assert rules and all(rule["said"]["eye_shape"] == "Protruding (4)" for rule in rules if "eye_shape" in rule["said"])
    assert any("Eye shape: Protruding (4)" in rule["text"] for rule in rules)
    assert "Upturned" not in str(top["explanation"])
    grid = {row["key"]: row for row in top["grid"]}
    assert grid["eye_shape"]["said_text"] == "Protruding (4)" and grid["eye_shape"]["record_text"] == "Upturned (5)"
    assert grid["eye_shape"]["verdict"] == "disagrees"
    # R-4 has no training views: not dropped silently but listed with the reason.
    assert body["unranked_total"] == 1
    assert [(u["external_id"], "no stored witness descriptions" in u["reason"]) for u in body["unranked"]] == [("R-4", True)]
    assert "R-4" not in [r["person"]["external_id"] for r in body["results"]]


def test_past_search_reopens_and_thumbnails_are_one_audit_event(client, analyst, officer, login, db):
    assert post_csv(client, analyst, RECORDS).status_code == 200
    people = {p["external_id"]: p for p in client.get("/api/persons", headers=analyst).json()["items"]}
    for external_id in ("R-1", "R-3"):
        uploaded = client.post(f"/api/persons/{people[external_id]['id']}/photos", headers=analyst,
                               files={"photo": ("face.jpg", FACE, "image/jpeg")})
        assert uploaded.status_code == 201, uploaded.text
    case = client.post("/api/cases", headers=officer, json={"reference": "RS-1", "title": "t"}).json()
    statement = {"witness": "A", "description": SAID, "viewing_condition": "viewed"}
    assert client.post(f"/api/cases/{case['id']}/statements", headers=officer, json=statement).status_code == 201
    body = client.post(f"/api/cases/{case['id']}/search", headers=officer, json={"method": "query"}).json()
    urls = [p["url"] for r in body["results"] for p in r["person"]["photos"]]
    assert len(urls) == 2 and all(u.startswith(f"/api/searches/{body['search_id']}/photos/") for u in urls)
    photo_views = len(_events(db, "person.photo_view"))
    for url in urls:
        served = client.get(url, headers=officer)
        assert served.status_code == 200 and served.headers["content-type"] == "image/jpeg"
    assert len(_events(db, "person.photo_view")) == photo_views  # covered by the search's own event
    runs = _events(db, "search.run")
    assert runs[-1].detail["returned"] == [r["person"]["id"] for r in body["results"]]
    # Reopened from the case: the same results, one "search.view" event.
    listed = client.get(f"/api/cases/{case['id']}/searches", headers=officer).json()
    assert [r["id"] for r in listed] == [body["search_id"]]
    assert _events(db, "search.list")[-1].detail == {"searches": [body["search_id"]]}
    stored = client.get(f"/api/searches/{body['search_id']}", headers=officer).json()
    assert [r["person_id"] for r in stored["results"]] == [r["person"]["id"] for r in body["results"]]
    assert [r["relative_score"] for r in stored["results"]] == [r["relative_score"] for r in body["results"]]
    assert stored["results"][0]["grid"] == body["results"][0]["grid"] and not stored["results"][0]["changed_since"]
    assert stored["label"] and stored["case_id"] == case["id"]
    assert len(_events(db, "search.view")) == 1
    for url in [p["url"] for r in stored["results"] for p in r["person"]["photos"]]:
        assert client.get(url, headers=officer).status_code == 200
    assert len(_events(db, "person.photo_view")) == photo_views
    # Another officer sees neither the search nor its thumbnails; a person not in it is no thumbnail of it.
    other = login("officer")
    assert client.get(f"/api/searches/{body['search_id']}", headers=other).status_code == 404
    assert client.get(urls[0], headers=other).status_code == 404
    r4 = people["R-4"]["id"]
    assert client.get(f"/api/searches/{body['search_id']}/photos/{r4}/1", headers=officer).status_code == 404
    # A record changed since is marked.
    r1 = people["R-1"]["id"]
    assert client.patch(f"/api/persons/{r1}", headers=analyst, json={"notes": "seen", "reason": "x"}).status_code == 200
    again = client.get(f"/api/searches/{body['search_id']}", headers=officer).json()
    assert [r["changed_since"] for r in again["results"] if r["person_id"] == r1] == [True]


def test_appearances_are_role_limited_and_audited(client, analyst, officer, login, db):
    assert post_csv(client, analyst, RECORDS).status_code == 200
    r1 = next(p for p in client.get("/api/persons", headers=analyst).json()["items"] if p["external_id"] == "R-1")
    case = client.post("/api/cases", headers=officer, json={"reference": "AP-1", "title": "robbery"}).json()
    mine = client.post("/api/search", headers=officer,
                       json={"description": SAID, "method": "query", "case_id": case["id"]}).json()
    theirs = client.post("/api/search", headers=analyst, json={"description": SAID, "method": "query"}).json()
    client.post("/api/search", headers=analyst, json={"description": {**SAID, "age": 50}, "method": "query"})
    seen_all = client.get(f"/api/persons/{r1['id']}/appearances", headers=analyst).json()
    assert [s["search_id"] for s in seen_all["searches"]] == [theirs["search_id"], mine["search_id"]]
    assert seen_all["limited"] is False and seen_all["cases"] == [
        {"case_id": case["id"], "reference": "AP-1", "title": "robbery"}]
    assert seen_all["searches"][1]["case_reference"] == "AP-1" and seen_all["searches"][1]["rank"] == 1
    own = client.get(f"/api/persons/{r1['id']}/appearances", headers=officer).json()
    assert [s["search_id"] for s in own["searches"]] == [mine["search_id"]] and own["limited"] is True
    assert client.get(f"/api/persons/{r1['id']}/appearances", headers=login("officer")).json()["searches"] == []
    assert client.get("/api/persons/999999/appearances", headers=analyst).status_code == 404
    assert len(_events(db, "person.appearances")) == 3


def test_a_short_csv_row_does_not_hide_other_cell_errors(client, analyst):
    csv = ("external_id,gender,age,height_cm,face_type,face_tone,eye_shape,eyebrow,lip,nose,special_mark\n"
           "C-1,F,28,162,4,2,3,1,6,1\n"        # one cell short
           "C-2,F,28,162,4,2,3,1,6,12,1\n"     # nose 12
           "C-3,X,28,162,4,2,3,1,6,1,1,7\n"    # one cell too many
           "C-4,F,300,162,4,2,3,1,6,1,1\n")    # age 300
    response = post_csv(client, analyst, csv)
    assert response.status_code == 422
    errors = [(e["row"], e["column"]) for e in response.json()["errors"]]
    assert errors == [(1, None), (2, "nose"), (3, None), (4, "age")]
    assert client.get("/api/persons", headers=analyst).json()["total"] == 0
    views = VIEW_HEADER + "C-1,F,28\nC-2,F,28,162,4,2,3,1,6,12,1\n"
    response = post_csv(client, analyst, views, path="/api/views/import")
    assert response.status_code == 422
    assert [(e["row"], e["column"]) for e in response.json()["errors"]] == [
        (1, None), (2, "nose"), (2, "person_external_id")]


def test_record_page_parts_are_role_limited_and_audited(client, analyst, officer, db):
    assert post_csv(client, analyst, RECORDS).status_code == 200
    assert post_csv(client, analyst, VIEWS, path="/api/views/import").status_code == 200
    r3 = next(p for p in client.get("/api/persons", headers=analyst).json()["items"] if p["external_id"] == "R-3")
    pid = r3["id"]
    assert client.patch(f"/api/persons/{pid}", headers=analyst, json={"notes": "n", "reason": "checked"}).status_code == 200
    record = client.get(f"/api/persons/{pid}", headers=officer).json()
    assert record["eye_shape"] == 5 and record["age"] == 31 and record["version"] == 2
    assert client.get(f"/api/persons/{pid}/composite.svg", headers=officer).text.lstrip().startswith("<")
    assert client.get(f"/api/persons/{pid}/appearances", headers=officer).status_code == 200
    # History and training views are an analyst's (an officer's page shows what the role allows).
    assert client.get(f"/api/persons/{pid}/history", headers=officer).status_code == 403
    assert client.get("/api/views?person_external_id=R-3", headers=officer).status_code == 403
    history = client.get(f"/api/persons/{pid}/history", headers=analyst).json()
    assert [(h["version"], h["reason"]) for h in history][-1] == (2, "checked") and len(history) == 2
    views = client.get("/api/views?person_external_id=R-3", headers=analyst).json()
    assert views["total"] == 2 and all(v["description"]["eye_shape"] == 4 for v in views["items"])
    for action in ("person.view", "person.composite_view", "person.appearances", "person.history", "view.list"):
        assert _events(db, action), action
    assert _events(db, "view.list")[-1].detail["person_external_id"] == "R-3"
