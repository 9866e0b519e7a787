from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, BackgroundTasks, Depends, Query, Request, Response

from app.audit.service import record
from app.auth.deps import Analyst
from app.common.attributes import Condition
from app.common.bodies import CSV_BODY, csv_body
from app.common.text import Text
from app.common.types import MAX_ID, PathId
from app.config import get_settings
from app.db import SessionDep
from app.errors import responses
from app.views import service
from app.views.schemas import ViewCreate, ViewImportResult, ViewOut, ViewPage

router = APIRouter(prefix="/api/views", tags=["views"])


def _retrain(request: Request, background: BackgroundTasks) -> None:
    """Learned methods retrain after the change commits; a search that comes first trains them itself.
    How is the app's ``after_views_change`` (app.main gives the search engine's: search is above views)."""
    if get_settings().retrain_in_background:
        background.add_task(request.app.state.after_views_change)


@router.post("", response_model=ViewOut, status_code=201, operation_id="create_view", responses=responses())
def create_view(request: Request, session: SessionDep, principal: Analyst, body: ViewCreate,
                background: BackgroundTasks) -> ViewOut:
    """A witness's description of a known person (training data for the learned methods)."""
    view, external_id = service.create(session, body, principal.actor)
    _retrain(request, background)
    return service.to_out(view, external_id)


@router.post("/import", response_model=ViewImportResult, operation_id="import_views", openapi_extra=CSV_BODY,
             responses=responses(413, 415))
def import_views(principal: Analyst, request: Request, body: Annotated[bytes, Depends(csv_body)],
                 session: SessionDep, background: BackgroundTasks) -> ViewImportResult:
    """CSV: person_external_id + the attribute columns (+ optional condition, witness); empty = unknown."""
    created = service.import_csv(session, body, principal.actor)
    _retrain(request, background)
    return ViewImportResult(created=created)


@router.get("", response_model=ViewPage, operation_id="list_views", responses=responses())
def list_views(session: SessionDep, principal: Analyst,
               person_external_id: Annotated[Text | None, Query(max_length=64)] = None,
               condition: Condition | None = None,
               offset: Annotated[int, Query(ge=0, le=MAX_ID)] = 0,
               limit: Annotated[int, Query(ge=1, le=500)] = 50) -> ViewPage:
    """Training views (witness descriptions of known persons), of one person when given. Audited."""
    rows, total = service.page(session, person_external_id=person_external_id, condition=condition,
                               offset=offset, limit=limit)
    record(session, principal.actor, "view.list", object_type="view",
           detail={"person_external_id": person_external_id, "condition": condition, "returned": len(rows)})
    return ViewPage(items=[service.to_out(v, e) for v, e in rows], total=total, offset=offset, limit=limit)


@router.delete("/{view_id}", status_code=204, operation_id="delete_view", responses=responses(404))
def delete_view(request: Request, view_id: PathId, session: SessionDep, principal: Analyst,
                background: BackgroundTasks) -> Response:
    service.delete(session, view_id, principal.actor)
    _retrain(request, background)
    return Response(status_code=204)
