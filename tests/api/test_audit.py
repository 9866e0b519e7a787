from __future__ import annotations

import pytest
from sqlalchemy import select, text
from sqlalchemy.exc import DBAPIError

from app.audit.models import AuditEvent
from app.audit.service import verify_chain
from tests.api_fixtures import person_payload


def actions(db):
    return [e.action for e in db.scalars(select(AuditEvent).order_by(AuditEvent.id))]


def test_logins_changes_views_exports_and_accounts_are_audited(client, admin, analyst, db):
    person = client.post("/api/persons", headers=analyst, json=person_payload("AU-1")).json()
    client.get(f"/api/persons/{person['id']}", headers=analyst)
    client.patch(f"/api/persons/{person['id']}", headers=analyst, json={"lip": 2})
    client.get("/api/persons/export", headers=analyst)
    client.delete(f"/api/persons/{person['id']}", headers=analyst)
    client.post("/api/users", headers=admin, json={"username": "auditee", "password": "long enough pass",
                                                   "role": "officer"})
    seen = actions(db)
    for action in ("auth.login", "person.create", "person.view", "person.update", "person.export",
                   "person.delete", "account.create"):
        assert action in seen, action


def test_only_admins_read_the_trail_and_it_filters(client, admin, analyst, officer):
    assert client.get("/api/audit", headers=officer).status_code == 403
    assert client.get("/api/audit", headers=analyst).status_code == 403
    page = client.get("/api/audit?action=access.denied", headers=admin).json()
    assert page["total"] == 2 and {e["detail"]["role"] for e in page["items"]} == {"officer", "analyst"}
    logins = client.get("/api/audit?action=auth.login&outcome=ok", headers=admin).json()
    assert logins["total"] == 3


def test_chain_verifies_and_detects_tampering(client, admin, analyst, db):
    client.post("/api/persons", headers=analyst, json=person_payload("AU-2"))
    assert verify_chain(db).ok
    assert client.get("/api/audit/verify", headers=admin).json()["ok"] is True
    # Someone with database access edits a row behind the app's back (the test's transaction is rolled back).
    target = db.scalars(select(AuditEvent).where(AuditEvent.action == "person.create")).first()
    if db.get_bind().dialect.name == "postgresql":
        db.execute(text("ALTER TABLE audit_events DISABLE TRIGGER USER"))
    else:
        db.execute(text("DROP TRIGGER audit_events_no_update"))
    db.execute(text("UPDATE audit_events SET username = 'someone else' WHERE id = :id"), {"id": target.id})
    db.expire_all()
    report = verify_chain(db)
    assert not report.ok and report.first_bad_id == target.id and "edited" in report.problem


def test_the_trail_is_append_only_in_the_database(client, analyst, db):
    client.post("/api/persons", headers=analyst, json=person_payload("AU-3"))
    first = db.scalar(select(AuditEvent.id).order_by(AuditEvent.id))
    with pytest.raises(DBAPIError):
        with db.begin_nested():
            db.execute(text("UPDATE audit_events SET outcome = 'ok' WHERE id = :id"), {"id": first})
    with pytest.raises(DBAPIError):
        with db.begin_nested():
            db.execute(text("DELETE FROM audit_events WHERE id = :id"), {"id": first})
