"""POST /api/search and friends: possible matches for a description, never identifications."""

from __future__ import annotations

from fastapi import APIRouter, Response
from sqlalchemy.orm import Session
from starlette.concurrency import run_in_threadpool

from app.auth.deps import Credentials, Officer, OfficerCredentials
from app.common.types import PathId
from app.db import ReadSessionDep, SessionDep
from app.errors import ErrorBody, responses
from app.search import service
from app.search.schemas import (
    AppearancesOut,
    CaseSearchIn,
    LineupIn,
    LineupOut,
    SearchIn,
    SearchMethodOut,
    SearchOut,
    SearchRunOut,
    StoredSearchOut,
)

router = APIRouter(prefix="/api", tags=["search"])
# A search of a learned method before its first model is trained (or with the database down).
SEARCH_RESPONSES = {**responses(404), 503: {"model": ErrorBody, "description": "model_training: the method's "
                    "first model is being trained, try again after Retry-After seconds (or the database is "
                    "unavailable)"}}


@router.get("/search/methods", response_model=list[SearchMethodOut], operation_id="list_search_methods",
            responses=responses())
def list_methods(reader: ReadSessionDep, _: Officer) -> list[SearchMethodOut]:
    """Every ranking method with its training state in this server process."""
    return [SearchMethodOut(**m) for m in service.methods(reader)]


# The two searches authenticate on the thread they search on: one thread hop a search instead of two
# (Credentials, docs/findings.md B18). Their answer is serialised there too: returned as a model, FastAPI
# would validate it again on another thread hop and serialise it on the event loop (response_model
# still documents it).

@router.post("/search", response_model=SearchOut, operation_id="search", responses=SEARCH_RESPONSES)
async def search(body: SearchIn, session: SessionDep, reader: ReadSessionDep, caller: OfficerCredentials) -> Response:
    """Possible matches for one description, or several witnesses' descriptions fused into one ranking."""
    return await run_in_threadpool(_search, body, session, reader, caller)


def _search(body: SearchIn, session: Session, reader: Session, caller: Credentials) -> Response:
    principal = caller.principal(session, reader)
    return Response(service.run_search(session, reader, principal, body), media_type="application/json")


@router.post("/cases/{case_id}/search", response_model=SearchOut, operation_id="search_case",
             responses=SEARCH_RESPONSES)
async def search_case(case_id: PathId, body: CaseSearchIn, session: SessionDep, reader: ReadSessionDep,
                      caller: OfficerCredentials) -> Response:
    """Searches with a case's statements (every current one, or those named), fused into one ranking.

    ``overrides`` changes answers for this search only: the thesis's refinement loop, without
    touching the immutable statements.
    """
    return await run_in_threadpool(_search_case, case_id, body, session, reader, caller)


def _search_case(case_id: int, body: CaseSearchIn, session: Session, reader: Session, caller: Credentials) -> Response:
    principal = caller.principal(session, reader)
    return Response(service.run_case_search(session, reader, principal, case_id, body),
                    media_type="application/json")


@router.get("/cases/{case_id}/searches", response_model=list[SearchRunOut], operation_id="list_case_searches",
            responses=responses(404))
def case_searches(case_id: PathId, session: SessionDep, reader: ReadSessionDep,
                  principal: Officer) -> list[SearchRunOut]:
    """The searches run for a case, newest first, each with its request as said and its results
    (reopen one with GET /api/searches/{id}). Audited ("search.list")."""
    return service.case_searches(session, reader, case_id, principal)


@router.post("/search/lineup", response_model=LineupOut, operation_id="lineup_fillers", responses=SEARCH_RESPONSES)
def lineup(body: LineupIn, session: SessionDep, reader: ReadSessionDep, principal: Officer) -> LineupOut:
    """Fillers for a fair line-up: persons who fit the witness's description but are not the suspect."""
    return service.lineup(session, reader, principal, body)


@router.get("/searches/{search_id}", response_model=StoredSearchOut, operation_id="get_search",
            responses=responses(404))
def get_search(search_id: PathId, session: SessionDep, reader: ReadSessionDep, principal: Officer) -> StoredSearchOut:
    """A past search reopened (e.g. from its case): what was asked and its possible matches, the records
    as they are now. Audited once ("search.view"); its photos' URLs need no audit event of their own."""
    return StoredSearchOut(**service.stored_search(session, reader, search_id, principal))


@router.get("/searches/{search_id}/photos/{person_id}/{photo_id}", operation_id="get_search_photo",
            response_class=Response, responses={200: {"content": {"image/jpeg": {}, "image/png": {}, "image/webp": {}}},
                                                **responses(404)})
def get_search_photo(search_id: PathId, person_id: PathId, photo_id: PathId, reader: ReadSessionDep,
                     principal: Officer) -> Response:
    """A thumbnail of a possible match of that search: covered by the search's own audit event, which
    names every person it showed (one results page, one event)."""
    photo = service.search_photo(reader, search_id, person_id, photo_id, principal)
    return Response(photo.data, media_type=photo.content_type,
                    headers={"Cache-Control": "private, no-store", "X-Content-Type-Options": "nosniff"})


@router.get("/persons/{person_id}/appearances", response_model=AppearancesOut, operation_id="person_appearances",
            responses=responses(404))
def person_appearances(person_id: PathId, session: SessionDep, reader: ReadSessionDep,
                       principal: Officer) -> AppearancesOut:
    """The searches a record was a possible match in and their cases, as the caller's role allows
    (officers: their own). Audited ("person.appearances")."""
    return AppearancesOut(**service.appearances(session, reader, person_id, principal))
