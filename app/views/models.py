from __future__ import annotations

from datetime import datetime
from typing import Any

from sqlalchemy import Float, ForeignKey, Integer, SmallInteger, String
from sqlalchemy.orm import Mapped, mapped_column

from app.common.types import JSONType, UTCDateTime, utcnow
from app.db import Base
from app.persons.models import AttributeColumns


class TrainingView(AttributeColumns, Base):
    """A witness's description of a KNOWN person: training data for the learned ranking methods."""

    __tablename__ = "training_views"

    id: Mapped[int] = mapped_column(Integer, primary_key=True)
    person_id: Mapped[int] = mapped_column(ForeignKey("persons.id"), index=True)
    # Set when the witness gave a range: the answer is age..age_to (height_cm..height_cm_to), migration 0005.
    age_to: Mapped[int | None] = mapped_column(SmallInteger, nullable=True)
    height_cm_to: Mapped[float | None] = mapped_column(Float, nullable=True)
    condition: Mapped[str] = mapped_column(String(16))  # viewed | forensic (the thesis's test cases I/II)
    witness: Mapped[str] = mapped_column(String(100), default="")
    confidences: Mapped[dict[str, Any]] = mapped_column(JSONType, default=dict)
    created_at: Mapped[datetime] = mapped_column(UTCDateTime, default=utcnow)
    created_by: Mapped[str] = mapped_column(String(64), default="")
    deleted_at: Mapped[datetime | None] = mapped_column(UTCDateTime, nullable=True)


def range_columns(answers: dict[str, Any]) -> dict[str, Any]:
    """A description as said -> the view's columns: a range's "from" in ``age`` / ``height_cm``, its
    "to" in ``age_to`` / ``height_cm_to`` (None for an exact value or none)."""
    out = dict(answers)
    for key in ("age", "height_cm"):
        value = out.get(key)
        if isinstance(value, dict):
            out[key], out[f"{key}_to"] = value["from"], value["to"]
        else:
            out[f"{key}_to"] = None
    return out


def as_said(age: Any, age_to: Any, height_cm: Any, height_cm_to: Any) -> tuple[Any, Any]:
    """The view's columns -> (age, height_cm) as said: a range as {"from", "to"}."""
    return (age if age_to is None else {"from": age, "to": age_to},
            height_cm if height_cm_to is None else {"from": height_cm, "to": height_cm_to})
