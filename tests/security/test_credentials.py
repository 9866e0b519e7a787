"""The searches check their caller on their own worker thread (app.auth.deps.Credentials), not through
the Officer dependency: every way a session stops being valid must stop them too, as it stops a route
with the dependency (tests/api/test_auth.py checks those on GET /api/cases)."""

from __future__ import annotations

from datetime import timedelta

import pytest
from sqlalchemy import select, update

from app.audit.models import AuditEvent
from app.auth.models import AuthToken
from app.auth.service import token_digest
from app.common.types import utcnow
from tests.api_fixtures import PASSWORD, person_payload

BODY = {"description": {"gender": "F", "age": 28, "height_cm": 162.0, "face_type": 4}, "method": "query", "limit": 5}


@pytest.fixture
def searches(client, officer, analyst):
    """Both searches, as (path, body) for the officer's session."""
    assert client.post("/api/persons", headers=analyst, json=person_payload()).status_code == 201
    response = client.post("/api/cases", headers=officer, json={"reference": "C-CRED", "title": "t"})
    assert response.status_code == 201, response.text
    case_id = response.json()["id"]
    statement = {"description": BODY["description"], "witness": "W", "viewing_condition": "viewed"}
    assert client.post(f"/api/cases/{case_id}/statements", headers=officer, json=statement).status_code == 201
    return [("/api/search", BODY), (f"/api/cases/{case_id}/search", {"method": "query", "limit": 5})]


def test_a_valid_session_searches_and_the_search_is_audited_as_its_caller(client, officer, searches, db):
    me = client.get("/api/auth/me", headers=officer).json()["user"]
    for path, body in searches:
        response = client.post(path, headers=officer, json=body)
        assert response.status_code == 200, (path, response.text)
        event = db.scalars(select(AuditEvent).where(AuditEvent.action == "search.run")
                           .order_by(AuditEvent.id.desc())).first()
        assert (event.username, event.user_id, event.object_id) == (me["username"], me["id"],
                                                                    str(response.json()["search_id"]))


@pytest.mark.parametrize(("change", "message"), [
    ({"revoked_at": utcnow()}, "logged out"),
    ({"last_used_at": utcnow() - timedelta(minutes=31)}, "idle"),
    ({"expires_at": utcnow() - timedelta(seconds=1)}, "12-hour"),
])
def test_an_ended_session_cannot_search(client, officer, searches, db, change, message):
    db.execute(update(AuthToken).values(**change))
    db.commit()
    for path, body in searches:
        response = client.post(path, headers=officer, json=body)
        assert response.status_code == 401, (path, response.text)
        assert message in response.json()["message"]
    assert db.scalars(select(AuditEvent).where(AuditEvent.action == "search.run")).first() is None


def test_a_disabled_account_cannot_search(client, officer, admin, searches):
    user_id = client.get("/api/auth/me", headers=officer).json()["user"]["id"]
    assert client.patch(f"/api/users/{user_id}", headers=admin, json={"is_active": False}).status_code == 200
    for path, body in searches:
        response = client.post(path, headers=officer, json=body)
        assert response.status_code == 401, (path, response.text)  # (disabling also ends its sessions)


def test_searching_refreshes_the_idle_clock(client, officer, searches, db):
    for path, body in searches:
        db.execute(update(AuthToken).values(last_used_at=utcnow() - timedelta(minutes=29)))
        db.commit()
        assert client.post(path, headers=officer, json=body).status_code == 200
        db.expire_all()
        digest = token_digest(officer["Authorization"].removeprefix("Bearer "))
        last_used = db.scalar(select(AuthToken.last_used_at).where(AuthToken.token_hash == digest))
        assert utcnow() - last_used < timedelta(minutes=1), path


def test_a_cookie_session_searches_only_with_the_csrf_header(client, make_user, searches):
    user = make_user("officer")
    assert client.post("/api/auth/session", json={"username": user.username, "password": PASSWORD}).status_code == 200
    path, body = searches[0]
    refused = client.post(path, json=body)
    assert refused.status_code == 403 and "X-Requested-With" in refused.json()["message"]
    assert client.post(path, json=body, headers={"X-Requested-With": "console"}).status_code == 200


def test_no_token_is_401_before_the_body_is_read(client):
    response = client.post("/api/search", json={"description": "not an object"})
    assert response.status_code == 401
