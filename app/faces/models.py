"""Face enrolment of record photos: the face chosen on each photo and its stored encodings (migration 0006)."""

from __future__ import annotations

from datetime import datetime
from typing import Any

from sqlalchemy import ForeignKey, Integer, LargeBinary, String, Text, UniqueConstraint
from sqlalchemy.orm import Mapped, mapped_column

from app.common.types import JSONType, UTCDateTime, utcnow
from app.db import Base


class PhotoFace(Base):
    """Where the face of a record photo is: every face found, the one enrolled for search, or a warning."""

    __tablename__ = "photo_faces"

    photo_id: Mapped[int] = mapped_column(ForeignKey("person_photos.id"), primary_key=True)
    person_id: Mapped[int] = mapped_column(ForeignKey("persons.id"), index=True)
    faces: Mapped[list[Any]] = mapped_column(JSONType)  # every box found, [x, y, w, h], largest first
    chosen: Mapped[int | None] = mapped_column(Integer, nullable=True)  # index into faces; None: no face
    eyes: Mapped[list[Any] | None] = mapped_column(JSONType, nullable=True)  # [[x, y], [x, y]] of the chosen face
    found_by: Mapped[str] = mapped_column(String(16), default="")
    warning: Mapped[str | None] = mapped_column(Text, nullable=True)
    enrolled_at: Mapped[datetime] = mapped_column(UTCDateTime, default=utcnow)
    enrolled_by: Mapped[str] = mapped_column(String(64), default="")


class FaceEncoding(Base):
    """One photo's stored features for one method: a float matrix whose rows are named in ``parts``.

    ``parts`` lists [name, rows] in row order: the condition templates of the embedding, the eyes/nose/
    mouth descriptor counts of SIFT, or the one ROI of the eigenface methods.
    """

    __tablename__ = "face_encodings"
    __table_args__ = (UniqueConstraint("photo_id", "feature"),)

    id: Mapped[int] = mapped_column(Integer, primary_key=True)
    photo_id: Mapped[int] = mapped_column(ForeignKey("person_photos.id"), index=True)
    person_id: Mapped[int] = mapped_column(ForeignKey("persons.id"), index=True)
    feature: Mapped[str] = mapped_column(String(32))  # see app.faces.encoders.FEATURES
    model_name: Mapped[str] = mapped_column(String(128))
    model_version: Mapped[str] = mapped_column(String(64))
    parts: Mapped[list[Any]] = mapped_column(JSONType)
    dim: Mapped[int] = mapped_column(Integer)
    dtype: Mapped[str] = mapped_column(String(8))  # numpy dtype of ``data``: float32 or uint8
    data: Mapped[bytes] = mapped_column(LargeBinary)
    created_at: Mapped[datetime] = mapped_column(UTCDateTime, default=utcnow)
