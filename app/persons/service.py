"""Person records: create, change, soft-delete with full history; CSV import/export; photos."""

from __future__ import annotations

import hashlib
import re
from collections.abc import Callable, Iterable, Iterator
from contextlib import AbstractContextManager as ContextManager
from functools import partial
from typing import Any

from sqlalchemy.orm import Session

from app import vocabulary as vocab
from app.audit import repository as audit
from app.audit.service import Actor, record
from app.persons import versions
from app.common.csvio import CsvRejected, parse_csv, write_csv
from app.common.images import check_upload
from app.common.types import utcnow
from app.config import get_settings
from app.errors import Conflict, InvalidInput, NotFound
from app.persons import repository
from app.persons.models import Person, PersonPhoto, PersonVersion
from app.persons.schemas import EXTERNAL_ID_PATTERN, PersonCreate, PersonOut, PersonUpdate

REQUIRED_ON_RECORD = ("gender", "age", "height_cm")


def snapshot(person: Person) -> dict[str, Any]:
    data: dict[str, Any] = {key: getattr(person, key) for key in vocab.ATTRIBUTE_KEYS}
    data.update(external_id=person.external_id, notes=person.notes,
                deleted=person.deleted_at is not None)
    return data


def _history(session: Session, person: Person, change: str, actor: Actor, reason: str = "") -> None:
    session.add(PersonVersion(person_id=person.id, version=person.version, change=change,
                              data=snapshot(person), changed_by=actor.username, reason=reason))


def to_out(person: Person | Any, photos: Iterable[Any] = ()) -> PersonOut:
    """A stored record as the API shows it (``out_fields``, validated)."""
    return PersonOut.model_validate(out_fields(person, photos))


def out_fields(person: Person | Any, photos: Iterable[Any] = ()) -> dict[str, Any]:
    """``PersonOut``'s fields of a stored record, in its order, as plain values: what a search answer
    serialises without building 30 models (the search's tests compare the bytes with the model's).
    ``person`` is an ORM object, a named tuple of the persons table's columns (app.db.direct), or a
    SQLAlchemy row of them.

    A SQLAlchemy row is read through its mapping: attribute access on one costs about six times a
    mapping lookup (docs/findings.md B10)."""
    get = person._mapping.__getitem__ if hasattr(person, "_mapping") else partial(getattr, person)
    pid, age, height = get("id"), get("age"), get("height_cm")
    return {
        "id": pid, "external_id": get("external_id"),
        **{key: get(key) for key in vocab.ATTRIBUTE_KEYS},
        "height_cm": float(height) if height is not None else None,
        "age_band": vocab.age_band(age) if age is not None else None,
        "height_band": vocab.height_band(height) if height is not None else None,
        "notes": get("notes"), "version": get("version"), "created_at": get("created_at"),
        "created_by": get("created_by"), "updated_at": get("updated_at"), "updated_by": get("updated_by"),
        "deleted_at": get("deleted_at"),
        "photos": [{"id": p.id, "content_type": p.content_type, "width": p.width, "height": p.height,
                    "size_bytes": p.size_bytes, "url": f"/api/persons/{pid}/photos/{p.id}"} for p in photos],
    }


def create(session: Session, data: PersonCreate, actor: Actor, *, audit: bool = True) -> Person:
    if repository.by_external_id(session, data.external_id) is not None:
        raise Conflict(f"external_id {data.external_id!r} already exists", {"field": "external_id"})
    now = utcnow()
    person = Person(external_id=data.external_id, notes=data.notes, created_at=now, updated_at=now,
                    created_by=actor.username, updated_by=actor.username,
                    change_version=versions.bump(session, versions.PERSONS), **data.answers())
    session.add(person)
    session.flush()
    _history(session, person, "create", actor)
    if audit:
        record(session, actor, "person.create", object_type="person", object_id=person.id,
               detail={"external_id": person.external_id})
    return person


def get_active(session: Session, person_id: int, *, include_deleted: bool = False) -> Person:
    person = repository.get(session, person_id)
    if person is None or (person.deleted_at is not None and not include_deleted):
        raise NotFound(f"no person record with id {person_id}")
    return person


def update(session: Session, person_id: int, data: PersonUpdate, actor: Actor) -> Person:
    person = get_active(session, person_id)
    sent = data.model_fields_set - {"reason"}
    changes: dict[str, list[Any]] = {}
    for key in sent:
        value = getattr(data, key)
        if key in REQUIRED_ON_RECORD and value is None:
            raise InvalidInput(f"{key}: a record must keep a known {key}; send a value, not null",
                               {"field": key})
        if key == "notes" and value is None:
            continue
        if getattr(person, key) != value:
            changes[key] = [getattr(person, key), value]
            setattr(person, key, value)
    if not changes:
        return person
    person.version += 1
    person.updated_at = utcnow()
    person.updated_by = actor.username
    _history(session, person, "update", actor, data.reason)
    person.change_version = versions.bump(session, versions.PERSONS)
    record(session, actor, "person.update", object_type="person", object_id=person.id,
           detail={"changes": changes, "reason": data.reason})
    return person


def delete(session: Session, person_id: int, actor: Actor, reason: str) -> Person:
    person = get_active(session, person_id)
    person.deleted_at = utcnow()
    person.version += 1
    person.updated_at = person.deleted_at
    person.updated_by = actor.username
    _history(session, person, "delete", actor, reason)
    person.change_version = versions.bump(session, versions.PERSONS)
    record(session, actor, "person.delete", object_type="person", object_id=person.id,
           detail={"external_id": person.external_id, "reason": reason})
    return person


def restore(session: Session, person_id: int, actor: Actor, reason: str) -> Person:
    person = get_active(session, person_id, include_deleted=True)
    if person.deleted_at is None:
        return person
    person.deleted_at = None
    person.version += 1
    person.updated_at = utcnow()
    person.updated_by = actor.username
    _history(session, person, "restore", actor, reason)
    person.change_version = versions.bump(session, versions.PERSONS)
    record(session, actor, "person.restore", object_type="person", object_id=person.id,
           detail={"reason": reason})
    return person


def validate_row(line: int, row_number: int, row: dict[str, str], columns: Iterable[str],
                 required: Iterable[str], *, exact: bool = True) -> tuple[dict[str, Any], list[dict[str, Any]]]:
    """One CSV row -> normalised values, or every problem in it. ``exact``: age and height are single
    numbers (a record's); else a cell "31-35" is a range as the witness said it (a training view's)."""
    values: dict[str, Any] = {}
    errors: list[dict[str, Any]] = []
    required = set(required)
    for column in columns:
        cell = row.get(column, "")
        if column not in vocab.BY_KEY:
            values[column] = cell
            continue
        try:
            values[column] = vocab.normalize_value(column, cell, exact=exact)
        except vocab.VocabularyError as error:
            errors.append({"row": row_number, "line": line, "column": column, "value": cell,
                           "message": str(error), "allowed": error.allowed})
            continue
        if values[column] is None and column in required:
            errors.append({"row": row_number, "line": line, "column": column, "value": cell,
                           "message": f"{column} is required on a record",
                           "allowed": vocab.BY_KEY[column].domain_text()})
    return values, errors


def import_csv(session: Session, body: bytes, actor: Actor) -> int:
    """All-or-nothing: any bad row refuses the whole file and lists every problem."""
    settings = get_settings()
    errors: list[dict[str, Any]] = []  # the rows' own problems first (a short row), then every cell's
    rows = parse_csv(body, required=vocab.CSV_COLUMNS, max_bytes=settings.max_csv_bytes,
                     max_rows=settings.max_csv_rows, problems=errors)
    clean: list[dict[str, Any]] = []
    seen: dict[str, int] = {}
    for number, (line, row) in enumerate(rows, start=1):
        if row is None:  # wrong number of cells: reported, its cells cannot be told apart
            continue
        values, row_errors = validate_row(line, number, row, vocab.CSV_COLUMNS, REQUIRED_ON_RECORD)
        external_id = values.get("external_id", "")
        if not re.fullmatch(EXTERNAL_ID_PATTERN, external_id or ""):
            row_errors.append({"row": number, "line": line, "column": "external_id", "value": external_id,
                               "message": "external_id: 1-64 characters, letters/digits first, then "
                                          "letters, digits and . _ : / -", "allowed": "[A-Za-z0-9._:/-]"})
        if external_id in seen:
            row_errors.append({"row": number, "line": line, "column": "external_id", "value": external_id,
                               "message": f"duplicate of row {seen[external_id]} in this file",
                               "allowed": "unique external_id"})
        else:
            seen[external_id] = number
        errors.extend(row_errors)
        clean.append(values)
    # Everything is built before the write transaction; in it, two bulk inserts (SQLite's write lock is
    # held that long, and a login waits for it: 150,000 rows as ORM objects held it for 61 s).
    now = utcnow()
    people = [] if errors else [{"external_id": v["external_id"], "notes": "", "version": 1, "created_at": now, "updated_at": now,
               "deleted_at": None,
               "created_by": actor.username, "updated_by": actor.username,
               **{key: v[key] for key in vocab.ATTRIBUTE_KEYS}} for v in clean]
    history = [{"version": 1, "change": "create", "changed_at": now, "changed_by": actor.username,
                "reason": "CSV import", "data": {**{key: p[key] for key in vocab.ATTRIBUTE_KEYS},
                                                 "external_id": p["external_id"], "notes": "", "deleted": False}}
               for p in people]
    # (only well-formed ids are looked up: a malformed one, e.g. with a NUL that PostgreSQL refuses in any
    # text parameter, is already reported above)
    existing = repository.existing_external_ids(
        session, [i for i in seen if re.fullmatch(EXTERNAL_ID_PATTERN, i or "")])
    for external_id in sorted(existing):
        number = seen[external_id]
        errors.append({"row": number, "line": rows[number - 1][0], "column": "external_id",
                       "value": external_id, "message": "a record with this external_id already exists",
                       "allowed": "an external_id not yet in the database"})
    if errors:
        errors.sort(key=lambda e: (e["row"], e["column"] or ""))
        raise CsvRejected(f"{len({e['row'] for e in errors})} row(s) have problems; nothing was imported.",
                          errors)
    change_version = versions.bump(session, versions.PERSONS)
    for person in people:
        person["change_version"] = change_version
    ids = repository.insert_many(session, people)  # (the counter is this transaction's alone: bump locks it)
    repository.insert_versions(session, [{**h, "person_id": ids[h["data"]["external_id"]]} for h in history])
    record(session, actor, "person.import", object_type="person", object_id="",
           detail={"created": len(ids), "bytes": len(body)})
    return len(ids)


EXPORT_BATCH = 5000


def export_csv(session: Session, actor: Actor, read_scope: Callable[[], ContextManager[Session]]) -> Iterator[str]:
    """The export, audited (and committed) before any byte leaves; the rows are then read in batches,
    each in a short read transaction of its own that ends before the batch is sent, so a slow or vanished
    client holds no transaction (and a record changed mid-export is read as of its batch)."""
    count = repository.count_active(session)
    audit.append_committed(session, actor, "person.export", object_type="person", detail={"rows": count})

    def rows() -> Iterator[tuple[Any, ...]]:
        last = 0
        while True:
            with read_scope() as reader:
                batch = repository.active_batch(reader, last, EXPORT_BATCH)
            if not batch:
                return
            last = batch[-1][0]
            for row in batch:
                yield row[1:]

    return iter(write_csv(vocab.CSV_COLUMNS, rows()))


def add_photo(session: Session, person_id: int, data: bytes, actor: Actor) -> PersonPhoto:
    person = get_active(session, person_id)
    info = check_upload(data)  # 413/415/422 before anything is stored
    photo = PersonPhoto(person_id=person.id, content_type=info.content_type, data=data,
                        sha256=hashlib.sha256(data).hexdigest(), width=info.width, height=info.height,
                        size_bytes=len(data), created_by=actor.username)
    session.add(photo)
    session.flush()
    record(session, actor, "person.photo_add", object_type="person", object_id=person.id,
           detail={"photo_id": photo.id, "sha256": photo.sha256})
    return photo
