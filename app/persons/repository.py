"""Every query on person records lives here."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any, NamedTuple

from sqlalchemy import Select, and_, func, select
from sqlalchemy.orm import Session

from app import vocabulary as vocab
from app.db.direct import BulkInsert, DirectStatement, in_ids
from app.persons.models import Person, PersonPhoto, PersonVersion


def get(session: Session, person_id: int) -> Person | None:
    return session.get(Person, person_id)


def by_external_id(session: Session, external_id: str) -> Person | None:
    return session.scalar(select(Person).where(Person.external_id == external_id))


def existing_external_ids(session: Session, external_ids: Sequence[str]) -> set[str]:
    found: set[str] = set()
    ids = list(external_ids)
    for start in range(0, len(ids), 500):
        chunk = ids[start:start + 500]
        found.update(session.scalars(select(Person.external_id).where(Person.external_id.in_(chunk))))
    return found


_INSERT_PERSONS = BulkInsert(Person.__table__, [c.name for c in Person.__table__.columns if c.name != "id"])
_INSERT_VERSIONS = BulkInsert(PersonVersion.__table__,
                              [c.name for c in PersonVersion.__table__.columns if c.name != "id"])


def insert_many(session: Session, people: list[dict[str, Any]]) -> dict[str, int]:
    """Inserts person rows (every column but the id, all with the transaction's ``change_version``) in one
    executemany; {external_id: new id}. The ORM's bulk insert with RETURNING took 14 s for 150,000 rows
    under SQLite's write lock, a login waiting behind it."""
    if not people:
        return {}
    _INSERT_PERSONS.run(session, people)
    rows = session.execute(select(Person.external_id, Person.id)
                           .where(Person.change_version == people[0]["change_version"]))
    return {external_id: person_id for external_id, person_id in rows}


def insert_versions(session: Session, versions: list[dict[str, Any]]) -> None:
    _INSERT_VERSIONS.run(session, versions)


def ids_by_external_id(session: Session, external_ids: Sequence[str]) -> dict[str, int]:
    out: dict[str, int] = {}
    ids = list(external_ids)
    for start in range(0, len(ids), 500):
        chunk = ids[start:start + 500]
        rows = session.execute(select(Person.external_id, Person.id)
                               .where(Person.external_id.in_(chunk), Person.deleted_at.is_(None)))
        out.update({external_id: person_id for external_id, person_id in rows})
    return out


def filtered(stmt: Select, *, search: str | None, include_deleted: bool,
             filters: dict[str, object], age_min: int | None, age_max: int | None,
             height_min: float | None, height_max: float | None) -> Select:
    if not include_deleted:
        stmt = stmt.where(Person.deleted_at.is_(None))
    if search:
        stmt = stmt.where(Person.external_id.contains(search, autoescape=True))
    for key, value in filters.items():
        if value is not None:
            stmt = stmt.where(getattr(Person, key) == value)
    if age_min is not None:
        stmt = stmt.where(Person.age >= age_min)
    if age_max is not None:
        stmt = stmt.where(Person.age <= age_max)
    if height_min is not None:
        stmt = stmt.where(Person.height_cm >= height_min)
    if height_max is not None:
        stmt = stmt.where(Person.height_cm <= height_max)
    return stmt


def page(session: Session, *, offset: int, limit: int, sort: str, **criteria) -> tuple[list[Person], int]:  # noqa: ANN003
    base = filtered(select(Person), **criteria)
    total = session.scalar(filtered(select(func.count(Person.id)), **criteria)) or 0
    column = {"external_id": Person.external_id, "created_at": Person.created_at,
              "updated_at": Person.updated_at, "age": Person.age, "id": Person.id}[sort.lstrip("-")]
    order = column.desc() if sort.startswith("-") else column.asc()
    rows = session.scalars(base.order_by(order, Person.id).offset(offset).limit(limit)).all()
    return list(rows), total


def active_batch(session: Session, after_id: int, batch: int) -> list[tuple[Any, ...]]:
    """Up to ``batch`` active records with ids above ``after_id``, in id order, as (id, external_id,
    attribute...) rows: the export reads one such batch per short read transaction."""
    columns = [Person.id, Person.external_id, *(getattr(Person, key) for key in vocab.ATTRIBUTE_KEYS)]
    return [tuple(row) for row in session.execute(
        select(*columns).where(Person.deleted_at.is_(None), Person.id > after_id).order_by(Person.id).limit(batch))]


def versions(session: Session, person_id: int) -> list[PersonVersion]:
    return list(session.scalars(select(PersonVersion).where(PersonVersion.person_id == person_id)
                                .order_by(PersonVersion.version)))


# Built once and run directly: a search reads the records and photos of its 30 results on every request,
# and SQLAlchemy's building, keying and executing of the statements cost more than running them
# (docs/findings.md B10, B12).
_PERSONS, _PHOTOS = Person.__table__, PersonPhoto.__table__
# A record with k photos is k rows (most have none: one row); the photos in upload order.
_SHOWN = DirectStatement(
    select(_PERSONS, *[_PHOTOS.c[name].label(f"photo_{name}")
                       for name in ("id", "content_type", "width", "height", "size_bytes")])
    .outerjoin(_PHOTOS, and_(_PHOTOS.c.person_id == _PERSONS.c.id, _PHOTOS.c.deleted_at.is_(None)))
    .where(in_ids(_PERSONS.c.id, "ids"))
    .order_by(_PHOTOS.c.id))
_PHOTOS_OF = DirectStatement(
    select(_PHOTOS.c.id, _PHOTOS.c.person_id, _PHOTOS.c.content_type, _PHOTOS.c.width, _PHOTOS.c.height,
           _PHOTOS.c.size_bytes)
    .where(in_ids(_PHOTOS.c.person_id, "person_ids"), _PHOTOS.c.deleted_at.is_(None))
    .order_by(_PHOTOS.c.id))


class Photo(NamedTuple):
    id: int
    content_type: str
    width: int
    height: int
    size_bytes: int


def shown(session: Session, person_ids: Sequence[int]) -> dict[int, tuple[Any, list[Photo]]]:
    """The records of ``person_ids`` with their photos, in one read: {id: (record, photos)}; records are
    named tuples of the persons table's columns (and the photo columns of the read)."""
    out: dict[int, tuple[Any, list[Photo]]] = {}
    for row in _SHOWN.rows(session, {"ids": person_ids}):
        entry = out.get(row.id)
        if entry is None:
            entry = out[row.id] = (row, [])
        if row.photo_id is not None:
            entry[1].append(Photo(row.photo_id, row.photo_content_type, row.photo_width, row.photo_height,
                                  row.photo_size_bytes))
    return out


def photos(session: Session, person_ids: Sequence[int]) -> dict[int, list[PersonPhoto]]:
    out: dict[int, list[PersonPhoto]] = {pid: [] for pid in person_ids}
    if not person_ids:
        return out
    for row in _PHOTOS_OF.rows(session, {"person_ids": person_ids}):
        out[row.person_id].append(row)  # type: ignore[arg-type]
    return out


def photo(session: Session, person_id: int, photo_id: int) -> PersonPhoto | None:
    return session.scalar(select(PersonPhoto).where(PersonPhoto.id == photo_id,
                                                    PersonPhoto.person_id == person_id,
                                                    PersonPhoto.deleted_at.is_(None)))


def count_active(session: Session) -> int:
    return session.scalar(select(func.count(Person.id)).where(Person.deleted_at.is_(None))) or 0


def external_ids(session: Session, person_ids: Sequence[int]) -> list[tuple[int, str]]:
    """(id, external_id) of the active records among ``person_ids``, in id order."""
    if not person_ids:
        return []
    rows = session.execute(select(Person.id, Person.external_id).where(Person.id.in_(list(person_ids)),
                                                                       Person.deleted_at.is_(None))
                           .order_by(Person.id)).all()
    return [(int(r[0]), str(r[1])) for r in rows]
