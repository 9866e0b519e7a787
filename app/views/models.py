from __future__ import annotations

from datetime import datetime
from typing import Any

from sqlalchemy import ForeignKey, Integer, String
from sqlalchemy.orm import Mapped, mapped_column

from app.common.types import JSONType, UTCDateTime, utcnow
from app.db import Base
from app.persons.models import AttributeColumns


class TrainingView(AttributeColumns, Base):
    """A witness's description of a KNOWN person: training data for the learned ranking methods."""

    __tablename__ = "training_views"

    id: Mapped[int] = mapped_column(Integer, primary_key=True)
    person_id: Mapped[int] = mapped_column(ForeignKey("persons.id"), index=True)
    condition: Mapped[str] = mapped_column(String(16))  # viewed | forensic (the thesis's test cases I/II)
    witness: Mapped[str] = mapped_column(String(100), default="")
    confidences: Mapped[dict[str, Any]] = mapped_column(JSONType, default=dict)
    created_at: Mapped[datetime] = mapped_column(UTCDateTime, default=utcnow)
    created_by: Mapped[str] = mapped_column(String(64), default="")
    deleted_at: Mapped[datetime | None] = mapped_column(UTCDateTime, nullable=True)
