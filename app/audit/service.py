"""The audit trail: who did what, when, from where, with what outcome.

Rows are append-only (triggers in the migration refuse UPDATE/DELETE) and tamper-evident: each row's
hash covers its content and the previous row's hash, so editing or removing a row breaks the chain
from that point on, which `python -m app audit-verify` reports.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass
from datetime import datetime
from types import SimpleNamespace
from typing import Any

from sqlalchemy import insert, select, text
from sqlalchemy.orm import Session

from app.audit.models import AuditEvent
from app.common.types import utcnow

GENESIS = "0" * 64
# One fixed advisory-lock key serialises chain appends on PostgreSQL (SQLite serialises writers itself).
_CHAIN_LOCK = 7_204_115
# Built once: every search appends an event, and building the statements each time cost more than
# running them (FINDINGS.md B10).
_CHAIN_LOCK_SQL = text("SELECT pg_advisory_xact_lock(:key)")
_LAST_HASH = select(AuditEvent.hash).order_by(AuditEvent.id.desc()).limit(1)
_APPEND = insert(AuditEvent.__table__)


@dataclass(frozen=True)
class Actor:
    user_id: int | None
    username: str
    client_ip: str = ""


def _canonical(event: AuditEvent | SimpleNamespace) -> bytes:
    payload = {
        "at": event.at.isoformat(timespec="microseconds"),
        "user_id": event.user_id,
        "username": event.username,
        "action": event.action,
        "object_type": event.object_type,
        "object_id": event.object_id,
        "outcome": event.outcome,
        "client_ip": event.client_ip,
        "detail": event.detail,
        "prev_hash": event.prev_hash,
    }
    return json.dumps(payload, sort_keys=True, separators=(",", ":"), default=str).encode()


def compute_hash(event: AuditEvent | SimpleNamespace) -> str:
    return hashlib.sha256(_canonical(event)).hexdigest()


def record(
    session: Session,
    actor: Actor | None,
    action: str,
    *,
    object_type: str = "",
    object_id: str | int = "",
    outcome: str = "ok",
    detail: dict[str, Any] | None = None,
) -> None:
    """Appends one event to the chain, in the session's transaction (a plain INSERT, written at once).

    What the session holds pending is flushed first, as it was when events were ORM objects: callers
    rely on it (a login's new session row, for one), and the event comes after what it records."""
    session.flush()
    if session.get_bind().dialect.name == "postgresql":
        session.execute(_CHAIN_LOCK_SQL, {"key": _CHAIN_LOCK})
    prev = session.scalar(_LAST_HASH)
    event = SimpleNamespace(
        at=utcnow(),
        user_id=actor.user_id if actor else None,
        username=actor.username if actor else "",
        action=action,
        object_type=object_type,
        object_id=str(object_id),
        outcome=outcome,
        client_ip=actor.client_ip if actor else "",
        detail=json.loads(json.dumps(detail or {}, default=str)),
        prev_hash=prev or GENESIS,
    )
    event.hash = compute_hash(event)  # type: ignore[arg-type]
    session.execute(_APPEND, vars(event))


@dataclass
class ChainReport:
    checked: int
    ok: bool
    first_bad_id: int | None = None
    problem: str = ""


def verify_chain(session: Session, batch: int = 5000) -> ChainReport:
    prev = GENESIS
    checked = 0
    last_id = 0
    while True:
        rows = session.scalars(
            select(AuditEvent).where(AuditEvent.id > last_id).order_by(AuditEvent.id).limit(batch)
        ).all()
        if not rows:
            return ChainReport(checked=checked, ok=True)
        for event in rows:
            if event.prev_hash != prev:
                return ChainReport(checked, False, event.id, "previous-hash link broken (a row was removed "
                                   "or inserted out of order)")
            if compute_hash(event) != event.hash:
                return ChainReport(checked, False, event.id, "row content does not match its hash (edited)")
            prev = event.hash
            checked += 1
            last_id = event.id


def query_events(
    session: Session,
    *,
    username: str | None = None,
    action: str | None = None,
    object_type: str | None = None,
    object_id: str | None = None,
    outcome: str | None = None,
    since: datetime | None = None,
    until: datetime | None = None,
    offset: int = 0,
    limit: int = 100,
) -> tuple[list[AuditEvent], int]:
    from sqlalchemy import func

    stmt = select(AuditEvent)
    if username:
        stmt = stmt.where(AuditEvent.username == username)
    if action:
        stmt = stmt.where(AuditEvent.action == action)
    if object_type:
        stmt = stmt.where(AuditEvent.object_type == object_type)
    if object_id:
        stmt = stmt.where(AuditEvent.object_id == object_id)
    if outcome:
        stmt = stmt.where(AuditEvent.outcome == outcome)
    if since:
        stmt = stmt.where(AuditEvent.at >= since)
    if until:
        stmt = stmt.where(AuditEvent.at <= until)
    total = session.scalar(select(func.count()).select_from(stmt.subquery())) or 0
    rows = session.scalars(stmt.order_by(AuditEvent.id.desc()).offset(offset).limit(limit)).all()
    return list(rows), total
