"""Cases, immutable witness statements (corrections are new versions) and server-side dialogue drafts."""

from __future__ import annotations

import json

from sqlalchemy.orm import Session

from app import vocabulary as vocab
from app.audit.service import record
from app.auth.principal import Principal
from app.cases import repository
from app.cases.models import Case, Statement, StatementDraft
from app.cases.schemas import (
    CaseCreate,
    CaseOut,
    CaseUpdate,
    StatementCorrection,
    StatementCreate,
    StatementOut,
)
from app.common.types import utcnow
from app.errors import Conflict, InvalidInput, NotFound

MAX_DRAFT_BYTES = 64 * 1024


def _opened_by(principal: Principal) -> int | None:
    """Officers see the cases they opened; analysts and admins see every case (None)."""
    return principal.user.id if principal.role == "officer" else None


def get_case(session: Session, case_id: int, principal: Principal) -> Case:
    case = repository.get(session, case_id)
    if case is None or (principal.role == "officer" and case.created_by_id != principal.user.id):
        raise NotFound(f"no case with id {case_id}")  # 404, not 403: don't reveal other officers' cases
    return case


def to_out(session: Session, case: Case) -> CaseOut:
    count = repository.statement_count(session, case.id)
    return CaseOut(id=case.id, reference=case.reference, title=case.title, notes=case.notes, status=case.status,
                   created_by=case.created_by, created_at=case.created_at, statement_count=count)


def create_case(session: Session, data: CaseCreate, principal: Principal) -> Case:
    if repository.reference_taken(session, data.reference):
        raise Conflict(f"reference {data.reference!r} is already used by another case", {"field": "reference"})
    case = Case(reference=data.reference, title=data.title, notes=data.notes, created_by_id=principal.user.id,
                created_by=principal.user.username)
    session.add(case)
    session.flush()
    record(session, principal.actor, "case.create", object_type="case", object_id=case.id,
           detail={"reference": case.reference})
    return case


def list_cases(session: Session, principal: Principal, status: str | None) -> list[Case]:
    return repository.cases(session, opened_by=_opened_by(principal), status=status)


def update_case(session: Session, case_id: int, data: CaseUpdate, principal: Principal) -> Case:
    case = get_case(session, case_id, principal)
    changes = {}
    for key in data.model_fields_set:
        value = getattr(data, key)
        if value is not None and getattr(case, key) != value:
            changes[key] = [getattr(case, key), value]
            setattr(case, key, value)
    if changes:
        record(session, principal.actor, "case.update", object_type="case", object_id=case.id,
               detail={"changes": changes})
    return case


def statement_out(statement: Statement, superseded_by: int | None) -> StatementOut:
    return StatementOut(
        id=statement.id, case_id=statement.case_id, witness=statement.witness, version=statement.version,
        supersedes_id=statement.supersedes_id, superseded_by_id=superseded_by, is_current=superseded_by is None,
        description=vocab.in_order(statement.answers or {}), confidences=statement.confidences or {}, free_recall=statement.free_recall,
        viewing_condition=statement.viewing_condition, condition_notes=statement.condition_notes,
        correction_reason=statement.correction_reason, entered_by=statement.entered_by,
        entered_at=statement.entered_at,
    )


def statements_out(session: Session, statements: list[Statement]) -> list[StatementOut]:
    later = repository.superseded(session, [s.id for s in statements])
    return [statement_out(s, later.get(s.id)) for s in statements]


def add_statement(session: Session, case_id: int, data: StatementCreate, principal: Principal,
                  *, supersedes: Statement | None = None, reason: str = "") -> Statement:
    case = get_case(session, case_id, principal)
    if case.status != "open":
        raise Conflict("this case is closed; reopen it to add statements", {"field": "status"})
    statement = Statement(
        case_id=case.id, witness=data.witness, version=(supersedes.version + 1) if supersedes else 1,
        supersedes_id=supersedes.id if supersedes else None, answers=data.description.answers(),
        confidences=data.confidences, free_recall=data.free_recall, viewing_condition=data.viewing_condition,
        condition_notes=data.condition_notes, correction_reason=reason, entered_by_id=principal.user.id,
        entered_by=principal.user.username, entered_at=utcnow(),
    )
    session.add(statement)
    session.flush()
    record(session, principal.actor, "statement.correct" if supersedes else "statement.create",
           object_type="statement", object_id=statement.id,
           detail={"case_id": case.id, "witness": data.witness, "supersedes": statement.supersedes_id,
                   "answers": statement.answers, "reason": reason})
    # Submitting ends this officer's draft for the case.
    draft = repository.draft(session, case.id, principal.user.id)
    if draft is not None:
        session.delete(draft)
    return statement


def get_statement(session: Session, statement_id: int, principal: Principal) -> Statement:
    statement = repository.get_statement(session, statement_id)
    try:
        if statement is None:
            raise NotFound("")
        get_case(session, statement.case_id, principal)
    except NotFound:  # the same answer for "not there" and "not yours": nothing about whose case it is
        raise NotFound(f"no statement with id {statement_id}") from None
    record(session, principal.actor, "statement.view", object_type="statement", object_id=statement.id)
    return statement


def correct(session: Session, statement_id: int, data: StatementCorrection, principal: Principal) -> Statement:
    original = get_statement(session, statement_id, principal)
    if repository.superseded(session, [original.id]):
        raise Conflict("this statement was already corrected; correct its latest version",
                       {"superseded_by": repository.superseded(session, [original.id])[original.id]})
    return add_statement(session, original.case_id, data, principal, supersedes=original, reason=data.reason)


def case_statements(session: Session, case_id: int, principal: Principal, current_only: bool) -> list[Statement]:
    get_case(session, case_id, principal)
    rows = repository.statements(session, case_id)
    if current_only:
        replaced = {s.supersedes_id for s in rows if s.supersedes_id}
        rows = [s for s in rows if s.id not in replaced]
    return rows


def get_draft(session: Session, case_id: int, principal: Principal) -> StatementDraft | None:
    get_case(session, case_id, principal)
    return repository.draft(session, case_id, principal.user.id)


def save_draft(session: Session, case_id: int, data: dict, principal: Principal) -> StatementDraft:
    if len(json.dumps(data)) > MAX_DRAFT_BYTES:
        raise InvalidInput(f"data: the draft is larger than {MAX_DRAFT_BYTES // 1024} kB", {"field": "data"})
    draft = get_draft(session, case_id, principal)
    if draft is None:
        draft = StatementDraft(case_id=case_id, owner_id=principal.user.id, data=data)
        session.add(draft)
    else:
        draft.data = data
        draft.updated_at = utcnow()
    session.flush()
    return draft


def delete_draft(session: Session, case_id: int, principal: Principal) -> None:
    draft = get_draft(session, case_id, principal)
    if draft is not None:
        session.delete(draft)
