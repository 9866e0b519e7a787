from __future__ import annotations

from typing import Literal

from fastapi import APIRouter, Response

from app.audit.service import record
from app.auth.deps import Officer
from app.cases import service
from app.cases.schemas import (
    CaseCreate,
    CaseOut,
    CaseUpdate,
    DraftIn,
    DraftOut,
    StatementCorrection,
    StatementCreate,
    StatementOut,
)
from app.common.types import PathId
from app.db import SessionDep
from app.errors import responses

router = APIRouter(prefix="/api", tags=["cases"])


@router.post("/cases", response_model=CaseOut, status_code=201, operation_id="create_case",
             responses=responses(409))
def create_case(session: SessionDep, principal: Officer, body: CaseCreate) -> CaseOut:
    return service.to_out(session, service.create_case(session, body, principal))


@router.get("/cases", response_model=list[CaseOut], operation_id="list_cases", responses=responses())
def list_cases(session: SessionDep, principal: Officer,
               status: Literal["open", "closed"] | None = None) -> list[CaseOut]:
    """Officers see their own cases; analysts and admins see all."""
    return [service.to_out(session, c) for c in service.list_cases(session, principal, status)]


@router.get("/cases/{case_id}", response_model=CaseOut, operation_id="get_case", responses=responses(404))
def get_case(case_id: PathId, session: SessionDep, principal: Officer) -> CaseOut:
    case = service.get_case(session, case_id, principal)
    record(session, principal.actor, "case.view", object_type="case", object_id=case.id)
    return service.to_out(session, case)


@router.patch("/cases/{case_id}", response_model=CaseOut, operation_id="update_case", responses=responses(404))
def update_case(case_id: PathId, session: SessionDep, principal: Officer, body: CaseUpdate) -> CaseOut:
    return service.to_out(session, service.update_case(session, case_id, body, principal))


@router.get("/cases/{case_id}/statements", response_model=list[StatementOut], operation_id="list_statements",
            responses=responses(404))
def list_statements(case_id: PathId, session: SessionDep, principal: Officer,
                    current_only: bool = False) -> list[StatementOut]:
    rows = service.case_statements(session, case_id, principal, current_only)
    record(session, principal.actor, "statement.list", object_type="case", object_id=case_id,
           detail={"returned": len(rows)})
    return service.statements_out(session, rows)


@router.post("/cases/{case_id}/statements", response_model=StatementOut, status_code=201,
             operation_id="create_statement", responses=responses(404, 409))
def create_statement(case_id: PathId, session: SessionDep, principal: Officer, body: StatementCreate) -> StatementOut:
    """Submits a statement: from now on it is immutable (a correction is a new version)."""
    statement = service.add_statement(session, case_id, body, principal)
    return service.statement_out(statement, None)


@router.get("/statements/{statement_id}", response_model=StatementOut, operation_id="get_statement",
            responses=responses(404))
def get_statement(statement_id: PathId, session: SessionDep, principal: Officer) -> StatementOut:
    statement = service.get_statement(session, statement_id, principal)
    return service.statements_out(session, [statement])[0]


@router.post("/statements/{statement_id}/corrections", response_model=StatementOut, status_code=201,
             operation_id="correct_statement", responses=responses(404, 409))
def correct_statement(statement_id: PathId, session: SessionDep, principal: Officer,
                      body: StatementCorrection) -> StatementOut:
    """A new version that supersedes the statement; the original stays as it was."""
    statement = service.correct(session, statement_id, body, principal)
    return service.statement_out(statement, None)


@router.get("/cases/{case_id}/draft", response_model=DraftOut | None, operation_id="get_draft",
            responses=responses(404))
def get_draft(case_id: PathId, session: SessionDep, principal: Officer) -> DraftOut | None:
    draft = service.get_draft(session, case_id, principal)
    if draft is None:
        return None
    return DraftOut(id=draft.id, case_id=draft.case_id, data=draft.data, updated_at=draft.updated_at)


@router.put("/cases/{case_id}/draft", response_model=DraftOut, operation_id="save_draft",
            responses=responses(404))
def save_draft(case_id: PathId, session: SessionDep, principal: Officer, body: DraftIn) -> DraftOut:
    """Keeps the dialogue in progress so a reload loses no answer."""
    draft = service.save_draft(session, case_id, body.data, principal)
    return DraftOut(id=draft.id, case_id=draft.case_id, data=draft.data, updated_at=draft.updated_at)


@router.delete("/cases/{case_id}/draft", status_code=204, operation_id="delete_draft", responses=responses(404))
def delete_draft(case_id: PathId, session: SessionDep, principal: Officer) -> Response:
    service.delete_draft(session, case_id, principal)
    return Response(status_code=204)
