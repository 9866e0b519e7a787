"""Dataset change counters (see persons.models.DataVersion)."""

from __future__ import annotations

from sqlalchemy import select, update
from sqlalchemy.orm import Session

from app.persons.models import DataVersion

PERSONS = "persons"
VIEWS = "views"


def bump(session: Session, name: str) -> None:
    result = session.execute(update(DataVersion).where(DataVersion.name == name)
                             .values(version=DataVersion.version + 1))
    if result.rowcount == 0:
        session.add(DataVersion(name=name, version=1))
        session.flush()


def current(session: Session, name: str) -> int:
    return session.scalar(select(DataVersion.version).where(DataVersion.name == name)) or 0
