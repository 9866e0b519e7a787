from __future__ import annotations

from datetime import datetime
from typing import Any

from sqlalchemy import Float, ForeignKey, Integer, LargeBinary, SmallInteger, String, Text
from sqlalchemy.orm import Mapped, mapped_column

from app.common.types import JSONType, UTCDateTime, utcnow
from app.db import Base


class AttributeColumns:
    """The ten attributes of Table 3.3.10 as columns (None = unknown)."""

    gender: Mapped[str | None] = mapped_column(String(1), nullable=True)
    age: Mapped[int | None] = mapped_column(SmallInteger, nullable=True)
    height_cm: Mapped[float | None] = mapped_column(Float, nullable=True)
    face_type: Mapped[int | None] = mapped_column(SmallInteger, nullable=True)
    face_tone: Mapped[int | None] = mapped_column(SmallInteger, nullable=True)
    eye_shape: Mapped[int | None] = mapped_column(SmallInteger, nullable=True)
    eyebrow: Mapped[int | None] = mapped_column(SmallInteger, nullable=True)
    lip: Mapped[int | None] = mapped_column(SmallInteger, nullable=True)
    nose: Mapped[int | None] = mapped_column(SmallInteger, nullable=True)
    special_mark: Mapped[int | None] = mapped_column(SmallInteger, nullable=True)


class Person(AttributeColumns, Base):
    """A record of the symbolic criminal database. Never deleted: soft-deleted, with every version kept."""

    __tablename__ = "persons"

    id: Mapped[int] = mapped_column(Integer, primary_key=True)
    external_id: Mapped[str] = mapped_column(String(64), unique=True)
    notes: Mapped[str] = mapped_column(Text, default="")
    version: Mapped[int] = mapped_column(Integer, default=1)
    created_at: Mapped[datetime] = mapped_column(UTCDateTime, default=utcnow)
    created_by: Mapped[str] = mapped_column(String(64), default="")
    updated_at: Mapped[datetime] = mapped_column(UTCDateTime, default=utcnow)
    updated_by: Mapped[str] = mapped_column(String(64), default="")
    deleted_at: Mapped[datetime | None] = mapped_column(UTCDateTime, nullable=True, index=True)
    # The persons change counter of the transaction that last changed the record (versions.bump): the
    # search gallery reloads only records above the counter it has seen (migration 0002).
    change_version: Mapped[int] = mapped_column(Integer, default=0, server_default="0", index=True)


class PersonVersion(Base):
    """Every state a record has been in (create, update, delete, restore)."""

    __tablename__ = "person_versions"

    id: Mapped[int] = mapped_column(Integer, primary_key=True)
    person_id: Mapped[int] = mapped_column(ForeignKey("persons.id"), index=True)
    version: Mapped[int] = mapped_column(Integer)
    change: Mapped[str] = mapped_column(String(16))
    data: Mapped[dict[str, Any]] = mapped_column(JSONType)
    changed_at: Mapped[datetime] = mapped_column(UTCDateTime, default=utcnow)
    changed_by: Mapped[str] = mapped_column(String(64), default="")
    reason: Mapped[str] = mapped_column(Text, default="")


class PersonPhoto(Base):
    """A photo linked to the symbolic record by reference key (section 3.3.3), stored in the database."""

    __tablename__ = "person_photos"

    id: Mapped[int] = mapped_column(Integer, primary_key=True)
    person_id: Mapped[int] = mapped_column(ForeignKey("persons.id"), index=True)
    content_type: Mapped[str] = mapped_column(String(32))
    data: Mapped[bytes] = mapped_column(LargeBinary)
    sha256: Mapped[str] = mapped_column(String(64))
    width: Mapped[int] = mapped_column(Integer)
    height: Mapped[int] = mapped_column(Integer)
    size_bytes: Mapped[int] = mapped_column(Integer)
    created_at: Mapped[datetime] = mapped_column(UTCDateTime, default=utcnow)
    created_by: Mapped[str] = mapped_column(String(64), default="")
    deleted_at: Mapped[datetime | None] = mapped_column(UTCDateTime, nullable=True)


class DataVersion(Base):
    """A counter per dataset, bumped in the same transaction as every change to it.

    Searches compare it with the version their in-memory gallery or trained model was built from: one
    primary-key read instead of scanning a million rows to notice nothing changed.
    """

    __tablename__ = "data_versions"

    name: Mapped[str] = mapped_column(String(32), primary_key=True)
    version: Mapped[int] = mapped_column(Integer, default=0)
    # A fresh random stamp per change: a cache keyed on it can never mistake a rolled-back change for
    # a later one that happens to reach the same counter value.
    stamp: Mapped[str] = mapped_column(String(32), default="")
