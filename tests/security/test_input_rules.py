"""Issue 17's probes, in-process: control characters in text, wrong-typed confidences, bodies checked
for a credential and a size before they are read, and a caller unknown to the route learning nothing."""

from __future__ import annotations

import typing

import pytest
from pydantic import BaseModel

from app.common.text import InputModel, check_text
from tests.api_fixtures import person_payload

NUL = "a\x00b"
BAD_TEXT = [NUL, "bell\x07", "esc\x1b[2J", "del\x7f", "c1\x85", "lone\ud800surrogate"]


def _case(client, headers, reference="C-RULES-1") -> int:
    response = client.post("/api/cases", headers=headers, json={"reference": reference, "title": "Rules"})
    assert response.status_code == 201, response.text
    return response.json()["id"]


def _statement(**overrides) -> dict:
    return {"witness": "Witness A", "description": {"gender": "M", "age": 30}, "viewing_condition": "forensic",
            **overrides}


def _assert_names(response, field: str) -> None:
    assert response.status_code == 422, (field, response.status_code, response.text)
    body = response.json()
    assert body["error"] == "invalid_input"
    assert any(field in (d["field"].split(".")[0], d["field"].split(".")[-1]) for d in body["detail"]), body
    assert "control character" in body["message"], body


@pytest.mark.parametrize("bad", BAD_TEXT)
def test_check_text_refuses_controls_and_keeps_text(bad):
    with pytest.raises(ValueError, match="control character U\\+"):
        check_text(bad, "notes")
    for fine in ("plain", "tab\tand\nlines\r\n", "Zoë Ærø 李 🙂", ""):
        assert check_text(fine) == fine


def test_control_characters_are_refused_in_every_json_text_field(client, officer, analyst, admin):
    case_id = _case(client, officer)
    person = client.post("/api/persons", headers=analyst, json=person_payload("P-RULES-1")).json()["id"]
    probes = [
        ("POST", "/api/cases", officer, {"reference": "C-RULES-2", "title": NUL}, "title"),
        ("POST", "/api/cases", officer, {"reference": "C-RULES-3", "title": "t", "notes": NUL}, "notes"),
        ("PATCH", f"/api/cases/{case_id}", officer, {"notes": "ok\x00"}, "notes"),
        ("POST", f"/api/cases/{case_id}/statements", officer, _statement(witness=NUL), "witness"),
        ("POST", f"/api/cases/{case_id}/statements", officer, _statement(free_recall=NUL), "free_recall"),
        ("POST", f"/api/cases/{case_id}/statements", officer, _statement(condition_notes=NUL), "condition_notes"),
        ("PUT", f"/api/cases/{case_id}/draft", officer, {"data": {"step": 1, "note": NUL}}, "data"),
        ("PUT", f"/api/cases/{case_id}/draft", officer, {"data": {NUL: 1}}, "data"),
        ("POST", "/api/views", analyst, {"person_external_id": "P-RULES-1", "description": {"gender": "F"},
                                         "condition": "viewed", "witness": NUL}, "witness"),
        ("PATCH", f"/api/persons/{person}", analyst, {"notes": NUL}, "notes"),
        ("POST", "/api/users", admin, {"username": "someone", "password": "long enough password",
                                       "role": "officer", "full_name": NUL}, "full_name"),
        ("POST", "/api/roughset/analyze", analyst, {"objects": [{"id": NUL, "attributes": {"a": 1}, "decision": 1}]},
         "objects"),
    ]
    for method, path, headers, body, field in probes:
        _assert_names(client.request(method, path, headers=headers, json=body), field)
    assert client.get(f"/api/cases/{case_id}/draft", headers=officer).status_code in (200, 404)


def test_control_characters_are_refused_in_query_text(client, analyst, admin):
    person = client.post("/api/persons", headers=analyst, json=person_payload("P-RULES-2")).json()["id"]
    _assert_names(client.get("/api/persons", headers=analyst, params={"search": NUL}), "search")
    _assert_names(client.get("/api/audit", headers=admin, params={"username": NUL}), "username")
    _assert_names(client.get("/api/views", headers=analyst, params={"person_external_id": NUL}),
                  "person_external_id")
    _assert_names(client.delete(f"/api/persons/{person}", headers=analyst, params={"reason": NUL}), "reason")


def test_control_characters_are_refused_at_login_without_a_500(client):
    for form in ({"username": NUL, "password": "whatever"}, {"username": "admin", "password": NUL}):
        response = client.post("/api/auth/token", data=form)
        assert response.status_code == 422, response.text
        assert "control character" in response.json()["message"]
    response = client.post("/api/auth/session", json={"username": NUL, "password": "x"})
    _assert_names(response, "username")


def test_control_characters_in_a_csv_cell_name_the_row_and_column(client, analyst):
    from tests.api_fixtures import CSV_HEADER

    body = CSV_HEADER + "P-OK-1,F,28,162,4,2,3,1,6,1,1\nP-\x00BAD,F,28,162,4,2,3,1,6,1,1\n"
    response = client.post("/api/persons/import", headers={**analyst, "Content-Type": "text/csv"},
                           content=body.encode())
    assert response.status_code == 422, response.text
    errors = response.json()["errors"]
    assert any(e["line"] == 3 and e["column"] == "external_id" and "control character U+0000" in e["message"]
               for e in errors), errors
    assert client.get("/api/persons", headers=analyst, params={"search": "P-OK-1"}).json()["total"] == 0


def _parts(annotation) -> list:
    """The annotation and every type nested in it (unions, lists, maps, Annotated), each once."""
    seen, stack = [], [annotation]
    while stack:
        current = stack.pop()
        if any(current is s for s in seen):
            continue
        seen.append(current)
        if typing.get_origin(current) is not typing.Literal:
            stack.extend(typing.get_args(current))
    return seen


def _models_in(annotation) -> list[type[BaseModel]]:
    return [a for a in _parts(annotation) if isinstance(a, type) and issubclass(a, BaseModel)]


def _takes_text(annotation) -> bool:
    return any(a is str for a in _parts(annotation))


def _ruled(param) -> bool:  # noqa: ANN001
    marks = [*param.field_info.metadata, *_parts(param.field_info.annotation)]
    return any(getattr(m, "func", None) is check_text for m in marks)


def test_every_route_puts_its_text_under_the_rule(app):
    """Structural: every request body is an InputModel (nested models too), and every str query parameter
    carries check_text, so a route added later cannot let raw control characters in."""
    def params(dependant, kind):  # noqa: ANN001, ANN202
        yield from getattr(dependant, kind)
        for sub in dependant.dependencies:
            yield from params(sub, kind)

    problems = []
    from tests.security.test_access_matrix import _api_routes

    checked = 0
    for route in _api_routes(app.routes):
        if not route.path.startswith("/api/"):
            continue
        checked += 1
        for param in params(route.dependant, "body_params"):
            for model in _models_in(param.field_info.annotation):
                stack = [model]
                while stack:
                    current = stack.pop()
                    if not issubclass(current, InputModel):
                        problems.append(f"{route.path}: body model {current.__name__} is not an InputModel")
                    for field in current.model_fields.values():
                        stack += [m for m in _models_in(field.annotation) if m is not current]
            if not _models_in(param.field_info.annotation) and _takes_text(param.field_info.annotation):
                if not _ruled(param):
                    problems.append(f"{route.path}: form/body field {param.name} takes text outside the rule")
        for param in params(route.dependant, "query_params"):
            if _takes_text(param.field_info.annotation) and not _ruled(param):
                problems.append(f"{route.path}: query parameter {param.name} takes text outside the rule")
    assert checked > 40  # every route of every router was walked
    assert not problems, "\n".join(problems)


@pytest.mark.parametrize("confidences", [5, "sure", [None, None], [[1]], [5], {"age": 5}, {"age": ["sure"]}])
def test_wrong_typed_confidences_are_a_422_not_a_500(client, officer, confidences):
    body = {"description": {"gender": "M"}, "method": "query", "confidences": confidences}
    response = client.post("/api/search", headers=officer, json=body)
    assert response.status_code == 422, response.text
    assert "confidences" in response.text
    case_id = _case(client, officer, reference=f"C-CONF-{abs(hash(str(confidences))) % 10_000}")
    response = client.post(f"/api/cases/{case_id}/statements", headers=officer,
                           json=_statement(confidences=confidences))
    assert response.status_code == 422, response.text


def test_an_invalid_body_with_no_or_a_garbage_token_is_401_not_422(client):
    body = {"description": {"gender": "X"}, "confidences": 5}
    for headers in ({}, {"Authorization": "Bearer not-a-session"}):
        for path in ("/api/search", "/api/cases/1/search", "/api/cases", "/api/persons"):
            response = client.post(path, headers=headers, json=body)
            assert response.status_code == 401, (path, headers, response.text)
            assert "allowed" not in response.text


def test_no_credential_is_refused_before_the_body_is_read(app):
    """The guard answers from the headers alone: the body stream is never read."""
    import asyncio

    reads = []

    async def receive():  # noqa: ANN202
        reads.append(1)
        return {"type": "http.request", "body": b"x" * 1024, "more_body": True}

    sent = []

    async def send(message):  # noqa: ANN001, ANN202
        sent.append(message)

    scope = {"type": "http", "method": "POST", "path": "/api/search", "raw_path": b"/api/search",
             "query_string": b"", "headers": [(b"content-type", b"application/json"),
                                             (b"content-length", b"300000000")],
             "client": ("127.0.0.1", 1), "server": ("127.0.0.1", 80), "scheme": "http", "root_path": "",
             "http_version": "1.1", "app": app}
    asyncio.run(app.middleware_stack(scope, receive, send) if app.middleware_stack else app(scope, receive, send))
    assert sent and sent[0]["status"] == 401
    assert reads == []


def test_bodies_over_the_route_cap_are_413(client, officer, analyst):
    big = {"reference": "C-BIG-1", "title": "big", "notes": "x" * (300 * 1024)}
    response = client.post("/api/cases", headers=officer, json=big)
    assert response.status_code == 413, response.text
    assert response.json()["error"] == "payload_too_large"

    def chunks():  # no Content-Length: counted while read
        yield b'{"reference": "C-BIG-2", "title": "big", "notes": "'
        for _ in range(40):
            yield b"y" * 10_000
        yield b'"}'

    response = client.post("/api/cases", headers={**officer, "Content-Type": "application/json"}, content=chunks())
    assert response.status_code == 413, response.text
    assert response.json()["error"] == "payload_too_large"
    assert client.get("/api/cases", headers=officer).status_code == 200
    # A CSV import keeps its own, larger cap.
    from tests.api_fixtures import CSV_HEADER

    rows = "".join(f"P-CAP-{i},F,28,162,4,2,3,1,6,1,1\n" for i in range(12_000))  # ~400 kB
    response = client.post("/api/persons/import", headers={**analyst, "Content-Type": "text/csv"},
                           content=(CSV_HEADER + rows).encode())
    assert response.status_code == 200, response.text[:300]


def test_another_officers_statement_is_404_as_if_it_did_not_exist(client, login):
    owner, other = login("officer"), login("officer")
    case_id = _case(client, owner, reference="C-OWN-1")
    statement = client.post(f"/api/cases/{case_id}/statements", headers=owner, json=_statement())
    assert statement.status_code == 201, statement.text
    sid = statement.json()["id"]
    theirs = client.get(f"/api/statements/{sid}", headers=other)
    missing = client.get(f"/api/statements/{sid + 10_000}", headers=other)
    assert theirs.status_code == missing.status_code == 404
    assert theirs.json()["message"] == f"no statement with id {sid}"
    assert theirs.json()["message"].replace(str(sid), "N") == missing.json()["message"].replace(str(sid + 10_000), "N")
    assert f"case with id {case_id}" not in theirs.text
    for path in (f"/api/statements/{sid}/corrections",):
        response = client.post(path, headers=other, json={**_statement(), "reason": "mine now"})
        assert response.status_code == 404 and "case" not in response.json()["message"], response.text
    # A sketch started from the statement, on the owner's case: the same for the job.
    job = client.post("/api/sketches", headers=owner, json={"statement_id": sid})
    assert job.status_code == 202, job.text
    jid = job.json()["id"]
    theirs = client.get(f"/api/sketches/{jid}", headers=other)
    assert theirs.status_code == 404 and theirs.json()["message"] == f"no sketch job with id {jid}", theirs.text


def test_control_characters_in_an_id_to_look_up_are_a_422_not_a_database_error(client, analyst):
    """A malformed id in a file is reported and never sent to the database (PostgreSQL refuses a NUL in any
    text parameter: the lookup of existing ids was a 500 there)."""
    from tests.api_fixtures import CSV_HEADER

    header = "person_external_id," + CSV_HEADER.split(",", 1)[1]
    body = header + "P-\x00GHOST,F,28,162,4,2,3,1,6,1,1\n"
    response = client.post("/api/views/import", headers={**analyst, "Content-Type": "text/csv"},
                           content=body.encode())
    assert response.status_code == 422, response.text
    assert any(e["column"] == "person_external_id" and e["line"] == 2 for e in response.json()["errors"])
