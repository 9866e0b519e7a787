from __future__ import annotations

from datetime import datetime
from typing import Any

from fastapi import APIRouter, Query
from pydantic import BaseModel, ConfigDict

from app.audit.service import query_events, verify_chain
from app.auth.deps import Admin
from app.common.types import MAX_ID
from app.db import SessionDep
from app.errors import responses

router = APIRouter(prefix="/api/audit", tags=["audit"])


class AuditEventOut(BaseModel):
    model_config = ConfigDict(from_attributes=True)

    id: int
    at: datetime
    user_id: int | None
    username: str
    action: str
    object_type: str
    object_id: str
    outcome: str
    client_ip: str
    detail: dict[str, Any]
    hash: str


class AuditPage(BaseModel):
    items: list[AuditEventOut]
    total: int
    offset: int
    limit: int


class ChainOut(BaseModel):
    ok: bool
    checked: int
    first_bad_id: int | None
    problem: str


@router.get("", response_model=AuditPage, operation_id="list_audit_events", responses=responses())
def list_events(
    session: SessionDep,
    _: Admin,
    username: str | None = None,
    action: str | None = None,
    object_type: str | None = None,
    object_id: str | None = None,
    outcome: str | None = None,
    since: datetime | None = None,
    until: datetime | None = None,
    offset: int = Query(0, ge=0, le=MAX_ID),
    limit: int = Query(100, ge=1, le=1000),
) -> AuditPage:
    """The append-only audit trail, newest first, filterable (admins only)."""
    items, total = query_events(session, username=username, action=action, object_type=object_type,
                                object_id=object_id, outcome=outcome, since=since, until=until,
                                offset=offset, limit=limit)
    return AuditPage(items=[AuditEventOut.model_validate(i) for i in items], total=total, offset=offset,
                     limit=limit)


@router.get("/verify", response_model=ChainOut, operation_id="verify_audit_chain", responses=responses())
def verify(session: SessionDep, _: Admin) -> ChainOut:
    """Recomputes the hash chain over every row; reports the first broken link."""
    report = verify_chain(session)
    return ChainOut(ok=report.ok, checked=report.checked, first_bad_id=report.first_bad_id,
                    problem=report.problem)
