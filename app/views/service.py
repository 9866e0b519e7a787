"""Training views of known persons: create one, import many (all-or-nothing), list, delete."""

from __future__ import annotations

import re
from typing import Any

from sqlalchemy.orm import Session

from app import vocabulary as vocab
from app.audit.service import Actor, record
from app.persons import versions
from app.common.csvio import CsvRejected, parse_csv
from app.common.types import utcnow
from app.config import get_settings
from app.errors import InvalidInput, NotFound
from app.persons import repository as persons
from app.persons.schemas import EXTERNAL_ID_PATTERN
from app.persons.service import validate_row
from app.views import repository
from app.views.models import TrainingView, as_said, range_columns
from app.views.schemas import ViewCreate, ViewOut

CONDITIONS = ("viewed", "forensic")
VIEW_COLUMNS = ("person_external_id",) + vocab.ATTRIBUTE_KEYS
OPTIONAL_COLUMNS = ("condition", "witness")


def to_out(view: TrainingView, external_id: str) -> ViewOut:
    description = {key: getattr(view, key) for key in vocab.ATTRIBUTE_KEYS}
    description["age"], description["height_cm"] = as_said(view.age, view.age_to, view.height_cm, view.height_cm_to)
    return ViewOut(id=view.id, person_id=view.person_id, person_external_id=external_id,
                   condition=view.condition, witness=view.witness,
                   description=description,
                   confidences=view.confidences or {}, created_at=view.created_at, created_by=view.created_by)


def create(session: Session, data: ViewCreate, actor: Actor) -> tuple[TrainingView, str]:
    person = persons.by_external_id(session, data.person_external_id)
    if person is None or person.deleted_at is not None:
        raise InvalidInput(f"person_external_id: no active record {data.person_external_id!r}",
                           {"field": "person_external_id"})
    view = TrainingView(person_id=person.id, condition=data.condition, witness=data.witness,
                        confidences=data.confidences, created_by=actor.username,
                        **range_columns(data.description.answers()))
    session.add(view)
    session.flush()
    versions.bump(session, versions.VIEWS)
    record(session, actor, "view.create", object_type="view", object_id=view.id,
           detail={"person_id": person.id, "condition": data.condition})
    return view, person.external_id


def import_csv(session: Session, body: bytes, actor: Actor) -> int:
    """All-or-nothing. The rows are checked and built before the write transaction begins (the lookup of
    their persons begins it), so SQLite's write lock is held for the lookup and one bulk insert only."""
    settings = get_settings()
    errors: list[dict[str, Any]] = []  # the rows' own problems first (a short row), then every cell's
    rows = parse_csv(body, required=VIEW_COLUMNS, optional=OPTIONAL_COLUMNS,
                     max_bytes=settings.max_csv_bytes, max_rows=settings.max_csv_rows, problems=errors)
    clean: list[tuple[int, int, dict[str, Any]]] = []
    for number, (line, row) in enumerate(rows, start=1):
        if row is None:  # wrong number of cells: reported, its cells cannot be told apart
            continue
        values, row_errors = validate_row(line, number, row, VIEW_COLUMNS, required=(), exact=False)
        condition = (row.get("condition") or "viewed").strip().lower()
        if condition not in CONDITIONS:
            row_errors.append({"row": number, "line": line, "column": "condition", "value": row.get("condition"),
                               "message": f"condition must be one of {', '.join(CONDITIONS)}",
                               "allowed": ", ".join(CONDITIONS)})
        witness = row.get("witness", "")
        if len(witness) > 100:
            row_errors.append({"row": number, "line": line, "column": "witness", "value": witness[:20] + "...",
                               "message": "witness: at most 100 characters", "allowed": "text up to 100 characters"})
        errors.extend(row_errors)
        values.update(condition=condition, witness=witness)
        clean.append((number, line, values))
    # Only well-formed ids are looked up (a NUL, say, is refused by PostgreSQL in any text parameter); a
    # malformed one is not known, so it is reported below like any unknown id.
    wanted = {v.get("person_external_id", "") for _, _, v in clean}
    known = persons.ids_by_external_id(
        session, sorted(i for i in wanted if re.fullmatch(EXTERNAL_ID_PATTERN, i or "")))
    for number, line, values in clean:
        external_id = values.get("person_external_id", "")
        if external_id not in known:
            errors.append({"row": number, "line": line, "column": "person_external_id",
                           "value": external_id, "message": "no active person record with this external_id",
                           "allowed": "an external_id of an existing record"})
    if errors:
        errors.sort(key=lambda e: (e["row"], e["column"] or ""))
        raise CsvRejected(f"{len({e['row'] for e in errors})} row(s) have problems; nothing was imported.",
                          errors)
    now = utcnow()
    repository.insert_many(session, [
        {"person_id": known[v["person_external_id"]], "condition": v["condition"], "witness": v["witness"],
         "confidences": {}, "created_at": now, "created_by": actor.username, "deleted_at": None,
         **range_columns({key: v[key] for key in vocab.ATTRIBUTE_KEYS})} for _, _, v in clean])
    versions.bump(session, versions.VIEWS)
    record(session, actor, "view.import", object_type="view", detail={"created": len(clean)})
    return len(clean)


def page(session: Session, *, person_external_id: str | None, condition: str | None, offset: int,
         limit: int) -> tuple[list[tuple[TrainingView, str]], int]:
    return repository.page(session, person_external_id=person_external_id, condition=condition, offset=offset,
                           limit=limit)


def delete(session: Session, view_id: int, actor: Actor) -> None:
    view = repository.get(session, view_id)
    if view is None or view.deleted_at is not None:
        raise NotFound(f"no training view with id {view_id}")
    view.deleted_at = utcnow()
    versions.bump(session, versions.VIEWS)
    record(session, actor, "view.delete", object_type="view", object_id=view_id)
