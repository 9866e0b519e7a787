"""POST /api/search and friends: possible matches for a description, never identifications."""

from __future__ import annotations

from typing import Any

import numpy as np
import pydantic_core
from fastapi import APIRouter, Response
from sqlalchemy import select
from sqlalchemy.orm import Session
from starlette.concurrency import run_in_threadpool

from app import vocabulary as vocab
from app.audit.service import commit_insert, record
from app.auth.deps import Credentials, Officer, OfficerCredentials, Principal
from app.cases import service as cases
from app.common.types import PathId, utcnow
from app.db import ReadSessionDep, SessionDep
from app.errors import InvalidInput, NotFound, responses
from app.persons import repository as persons
from app.persons.service import out_fields, to_out
from app.search import service
from app.search.methods import lineup_fillers
from app.search.models import ModelVersion, SearchRun
from app.search.schemas import (
    CaseSearchIn,
    LineupIn,
    LineupOut,
    SearchIn,
    SearchMethodOut,
    SearchOut,
    SearchRunOut,
)

router = APIRouter(prefix="/api", tags=["search"])


def _json(value: Any) -> Any:
    """numpy scalars/arrays inside explanations -> plain JSON."""
    if isinstance(value, dict):
        return {str(k): _json(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_json(v) for v in value]
    if isinstance(value, np.ndarray):
        return _json(value.tolist())
    if isinstance(value, np.generic):
        value = value.item()
    if isinstance(value, float) and not np.isfinite(value):
        return None
    return value


def _execute(session: Session, reader: Session, principal: Principal, *, method: str,
             descriptions: list[dict[str, Any]], confidences: list[dict[str, str]] | None,
             conditions: list[str | None] | None, limit: int, trusted: list[str] | None,
             threshold: float | None, case_id: int | None, statement_ids: list[int]) -> Response:
    try:
        outcome = service.run(reader, method, descriptions, confidences, conditions, limit=limit, trusted=trusted,
                              threshold=threshold)
    except (ValueError, vocab.VocabularyError) as error:
        raise InvalidInput(str(error)) from None
    ranking = outcome.ranking
    person_ids = [int(outcome.gallery.ids[i]) for i in ranking.indices]
    shown = persons.shown(reader, person_ids)
    # The answer is built as plain values in SearchOut's shape and serialised by pydantic's serialiser
    # (answer_json): 30 validated PersonOut models cost ~1 ms of a search's ~9 ms of CPU (FINDINGS.md
    # B13). The methods build explanations from plain Python types (their tests check it).
    results = [{"rank": rank, "score": float(score), "person": out_fields(*shown[pid]),
                "explanation": explanation}
               for rank, (pid, score, explanation) in enumerate(zip(person_ids, ranking.scores,
                                                                    ranking.explanations, strict=True), start=1)
               if pid in shown]
    # Every read is done: end the read snapshot before queueing for the write turn, so no search holds
    # an old snapshot while it waits (a SQLite checkpoint waits for those, FINDINGS.md B11).
    if reader is not session:  # (tests give both the one session of their transaction)
        reader.rollback()
    for model in service.ENGINE.drain_trainings():
        session.add(ModelVersion(method=model.method.name, views_version=model.views_stamp[0],
                                 persons_version=model.persons_stamp[0], n_views=model.n_views,
                                 train_seconds=model.train_seconds))
    request = {"method": method, "descriptions": descriptions, "confidences": confidences, "conditions": conditions,
               "limit": limit, "trusted": trusted, "threshold": threshold}
    # The writes come last and commit in there, so the write lock (SQLite) / audit-chain lock
    # (PostgreSQL) covers two inserts and a commit, not the building and serialising of the answer.
    search_id = commit_insert(session, SearchRun.__table__, {
        "case_id": case_id, "statement_ids": statement_ids, "method": method, "request": request,
        "results": [{"rank": r["rank"], "person_id": r["person"]["id"], "external_id": r["person"]["external_id"],
                     "score": r["score"]} for r in results],
        "model_version": outcome.model.version, "created_by_id": principal.user.id,
        "created_by": principal.user.username, "created_at": utcnow()},
        principal.actor, "search.run", object_type="search",
        detail={"method": method, "descriptions": descriptions, "case_id": case_id, "statement_ids": statement_ids,
                "trusted": trusted, "threshold": threshold, "returned": [r["person"]["id"] for r in results]})
    answer = {"method": method, "disclaimer": service.DISCLAIMER, "search_id": search_id, "results": results,
              "stats": _json(ranking.stats), "model_version": outcome.model.version, "witnesses": len(descriptions)}
    # Serialised here, on the request's thread: returned as a model, FastAPI would validate it again on
    # another thread hop and serialise it on the event loop (response_model still documents it).
    return Response(answer_json(answer), media_type="application/json")


def answer_json(answer: dict[str, Any]) -> bytes:
    """A search answer built in ``SearchOut``'s field order as the JSON ``SearchOut`` gives: the same
    serialiser (pydantic-core), its default of null for non-finite floats."""
    return pydantic_core.to_json(answer, inf_nan_mode="null")


@router.get("/search/methods", response_model=list[SearchMethodOut], operation_id="list_search_methods",
            responses=responses())
def list_methods(_: Officer) -> list[SearchMethodOut]:
    return [SearchMethodOut(**m) for m in service.methods()]


# The two searches authenticate on the thread they search on: one thread hop a search instead of two
# (Credentials, FINDINGS.md B18).

@router.post("/search", response_model=SearchOut, operation_id="search", responses=responses(404))
async def search(body: SearchIn, session: SessionDep, reader: ReadSessionDep, caller: OfficerCredentials) -> Response:
    """Possible matches for one description, or several witnesses' descriptions fused into one ranking."""
    return await run_in_threadpool(_search, body, session, reader, caller)


def _search(body: SearchIn, session: Session, reader: Session, caller: Credentials) -> Response:
    principal = caller.principal(session, reader)
    if body.case_id is not None:
        cases.get_case(reader, body.case_id, principal)
    descriptions = [d.answers() for d in body.all_descriptions()]
    return _execute(session, reader, principal, method=body.method, descriptions=descriptions,
                    confidences=body.all_confidences(), conditions=[body.condition] * len(descriptions),
                    limit=body.limit, trusted=body.trusted, threshold=body.threshold, case_id=body.case_id,
                    statement_ids=[])


@router.post("/cases/{case_id}/search", response_model=SearchOut, operation_id="search_case",
             responses=responses(404))
async def search_case(case_id: PathId, body: CaseSearchIn, session: SessionDep, reader: ReadSessionDep,
                      caller: OfficerCredentials) -> Response:
    """Searches with a case's statements (every current one, or those named), fused into one ranking.

    ``overrides`` changes answers for this search only: the thesis's refinement loop, without
    touching the immutable statements.
    """
    return await run_in_threadpool(_search_case, case_id, body, session, reader, caller)


def _search_case(case_id: int, body: CaseSearchIn, session: Session, reader: Session, caller: Credentials) -> Response:
    principal = caller.principal(session, reader)
    statements = cases.case_statements(reader, case_id, principal, current_only=body.statement_ids is None)
    if body.statement_ids is not None:
        wanted = set(body.statement_ids)
        statements = [s for s in statements if s.id in wanted]
        missing = wanted - {s.id for s in statements}
        if missing:
            raise NotFound(f"statement(s) {sorted(missing)} are not in case {case_id}")
    if not statements:
        raise InvalidInput("this case has no statements yet: take a statement first", {"field": "statement_ids"})
    descriptions = [{**s.answers, **(body.overrides or {})} for s in statements]
    confidences = [s.confidences or {} for s in statements] if body.use_confidences else None
    return _execute(session, reader, principal, method=body.method, descriptions=descriptions,
                    confidences=confidences, conditions=[s.viewing_condition for s in statements],
                    limit=body.limit, trusted=body.trusted, threshold=body.threshold, case_id=case_id,
                    statement_ids=[s.id for s in statements])


@router.get("/cases/{case_id}/searches", response_model=list[SearchRunOut], operation_id="list_case_searches",
            responses=responses(404))
def case_searches(case_id: PathId, reader: ReadSessionDep, principal: Officer) -> list[SearchRunOut]:
    cases.get_case(reader, case_id, principal)
    runs = reader.scalars(select(SearchRun).where(SearchRun.case_id == case_id).order_by(SearchRun.id.desc()))
    return [SearchRunOut.model_validate(r, from_attributes=True) for r in runs]


@router.post("/search/lineup", response_model=LineupOut, operation_id="lineup_fillers", responses=responses(404))
def lineup(body: LineupIn, session: SessionDep, reader: ReadSessionDep, principal: Officer) -> LineupOut:
    """Fillers for a fair line-up: persons who fit the witness's description but are not the suspect."""
    from app.search.gallery import encode_description

    model, gallery = service.ENGINE.prepared(reader, body.method)
    row = gallery.index_of(np.array([body.suspect_person_id]))[0]
    if row < 0:
        raise NotFound(f"no active person record with id {body.suspect_person_id}")
    descriptions = [encode_description(d.answers()) for d in
                    ([body.description] if body.description is not None else body.descriptions or [])]
    rows = lineup_fillers(gallery, int(row), descriptions, body.n, model.method)
    ids = [int(gallery.ids[r]) for r in rows]
    people = persons.shown(reader, ids + [body.suspect_person_id])
    record(session, principal.actor, "search.lineup", object_type="person", object_id=body.suspect_person_id,
           detail={"fillers": ids, "method": body.method})
    from app.search.methods import lineup as lineup_module

    return LineupOut(suspect=to_out(*people[body.suspect_person_id]), fillers=[to_out(*people[i]) for i in ids],
                     rule=(lineup_module.__doc__ or "").strip())
