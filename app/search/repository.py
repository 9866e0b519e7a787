"""Every query of the search domain: the gallery's and the training views' columns, the stored runs and
trained models, and the storing of a run, which commits at once (``insert_run_committed``)."""

from __future__ import annotations

import json
from collections.abc import Iterable
from typing import Any

from sqlalchemy import Row, func, select, text
from sqlalchemy.orm import Session

from app import vocabulary as vocab
from app.audit import repository as audit
from app.audit.chain import Actor
from app.cases.models import Case
from app.persons.models import Person
from app.search.gallery import FACIAL_KEYS
from app.search.models import ModelVersion, SearchRun
from app.views.models import TrainingView

# The gallery's columns, in this order (app.search.service builds it from them).
_GALLERY_COLUMNS = (Person.id, Person.gender, Person.age, Person.height_cm) + tuple(
    getattr(Person, key) for key in FACIAL_KEYS)
_VIEW_COLUMNS = (TrainingView.person_id, TrainingView.condition, TrainingView.confidences) + tuple(
    getattr(TrainingView, key) for key in vocab.ATTRIBUTE_KEYS) + (TrainingView.age_to, TrainingView.height_cm_to)


def gallery_rows(session: Session, after_id: int, batch: int) -> list[Row[Any]]:
    """Up to ``batch`` active records with ids above ``after_id``, in id order, as the gallery's columns."""
    return session.execute(select(*_GALLERY_COLUMNS).where(Person.deleted_at.is_(None), Person.id > after_id)
                           .order_by(Person.id).limit(batch)).all()


def changed_rows(session: Session, since: int, limit: int) -> list[Row[Any]]:
    """Up to ``limit`` records changed after persons counter ``since`` (deleted ones too), in no order,
    as the gallery's columns and ``deleted_at``."""
    # No ORDER BY: SQLite would then walk the primary key instead of the change_version index.
    return session.execute(select(*_GALLERY_COLUMNS, Person.deleted_at).where(Person.change_version > since)
                           .limit(limit)).all()


def active_count(session: Session) -> int | None:
    return session.scalar(select(func.count()).select_from(Person).where(Person.deleted_at.is_(None)))


def view_rows(session: Session) -> list[Row[Any]]:
    """The live training views of live persons, in id order: person id, condition, confidences, the
    answers (``vocab.ATTRIBUTE_KEYS``' order), then ``age_to`` and ``height_cm_to`` (a range's end)."""
    return session.execute(select(*_VIEW_COLUMNS).join(Person, Person.id == TrainingView.person_id)
                           .where(TrainingView.deleted_at.is_(None), Person.deleted_at.is_(None))
                           .order_by(TrainingView.id)).all()


def view_count(session: Session) -> int:
    """How many live training views of live persons there are (``view_rows`` counted)."""
    return int(session.scalar(select(func.count()).select_from(TrainingView)
                              .join(Person, Person.id == TrainingView.person_id)
                              .where(TrainingView.deleted_at.is_(None), Person.deleted_at.is_(None))) or 0)


def viewed_person_changed(session: Session, since: int) -> bool:
    """Whether a record with a training view changed after persons counter ``since``."""
    return session.scalar(select(Person.id).join(TrainingView, TrainingView.person_id == Person.id)
                          .where(Person.change_version > since).limit(1)) is not None


def end_snapshot(reader: Session) -> None:
    """Ends a read session's transaction, so it holds no old snapshot while its request waits for
    something else (a SQLite checkpoint waits for such readers, docs/findings.md B11). It read only: nothing
    is lost, and its next read begins anew."""
    reader.rollback()


def add_model_versions(session: Session, models: Iterable[Any]) -> None:
    """A ModelVersion row for each model trained (``app.search.service.Model``), in the session."""
    for model in models:
        session.add(ModelVersion(method=model.method.name, views_version=model.views_stamp[0],
                                 persons_version=model.persons_stamp[0], n_views=model.n_views,
                                 train_seconds=model.train_seconds))


def last_training(session: Session, method: str) -> tuple[int, float] | None:
    """(views, seconds) of method ``method``'s latest recorded training, by any process; None before one."""
    row = session.execute(select(ModelVersion.n_views, ModelVersion.train_seconds).where(ModelVersion.method == method)
                          .order_by(ModelVersion.id.desc()).limit(1)).first()
    return (int(row[0]), float(row[1])) if row else None


def insert_run_committed(session: Session, values: dict[str, Any], actor: Actor,
                         detail: dict[str, Any]) -> int:
    """Stores a search run (``values``: every column but the id) with its "search.run" audit event and
    commits, with whatever the session holds; returns the run's id. The request's only writes, so they
    come last and commit in there: the write lock (SQLite) / audit-chain lock (PostgreSQL) covers two
    inserts and a commit, not the building and serialising of the answer
    (``audit.insert_with_event_committed``: one round trip on PostgreSQL)."""
    return audit.insert_with_event_committed(session, SearchRun.__table__, values, actor, "search.run",
                                             object_type="search", detail=detail)


def case_runs(session: Session, case_id: int) -> list[SearchRun]:
    """The searches run for a case, newest first."""
    return list(session.scalars(select(SearchRun).where(SearchRun.case_id == case_id)
                                .order_by(SearchRun.id.desc())))


def run(session: Session, search_id: int) -> SearchRun | None:
    return session.get(SearchRun, search_id)


def person_runs(session: Session, person_id: int, *, created_by_id: int | None = None,
                limit: int = 200) -> list[SearchRun]:
    """The searches whose results held person ``person_id``, newest first (only those run by user
    ``created_by_id`` when given, or of cases that user opened)."""
    bind = session.get_bind()
    if bind.dialect.name == "postgresql":
        held = text("search_runs.results @> CAST(:held AS jsonb)").bindparams(
            held=json.dumps([{"person_id": person_id}]))
    else:
        held = text("EXISTS (SELECT 1 FROM json_each(search_runs.results) "
                    "WHERE json_extract(json_each.value, '$.person_id') = :person_id)").bindparams(person_id=person_id)
    stmt = select(SearchRun).where(held)
    if created_by_id is not None:
        stmt = stmt.outerjoin(Case, Case.id == SearchRun.case_id).where(
            (SearchRun.created_by_id == created_by_id) | (Case.created_by_id == created_by_id))
    return list(session.scalars(stmt.order_by(SearchRun.id.desc()).limit(limit)))


def cases_of(session: Session, case_ids: Iterable[int]) -> dict[int, Case]:
    ids = sorted(set(case_ids))
    if not ids:
        return {}
    return {c.id: c for c in session.scalars(select(Case).where(Case.id.in_(ids)))}
