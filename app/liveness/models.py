from __future__ import annotations

from datetime import datetime
from typing import Any

from sqlalchemy import ForeignKey, Integer, String
from sqlalchemy.orm import Mapped, mapped_column

from app.common.types import JSONType, UTCDateTime, utcnow
from app.db import Base


class LivenessChallenge(Base):
    """One issued challenge (section 6.2): the server's random actions, answered at most once before it expires.
    The verdict is kept with it; the video is not (it is analysed in memory and dropped)."""

    __tablename__ = "liveness_challenges"

    id: Mapped[int] = mapped_column(Integer, primary_key=True)
    public_id: Mapped[str] = mapped_column(String(32), unique=True)  # the id callers see: not guessable
    actions: Mapped[list[str]] = mapped_column(JSONType)
    person_id: Mapped[int | None] = mapped_column(ForeignKey("persons.id"), nullable=True)
    issued_by_id: Mapped[int] = mapped_column(ForeignKey("users.id"), index=True)
    issued_by: Mapped[str] = mapped_column(String(64))
    issued_at: Mapped[datetime] = mapped_column(UTCDateTime, default=utcnow)
    expires_at: Mapped[datetime] = mapped_column(UTCDateTime)
    answered_at: Mapped[datetime | None] = mapped_column(UTCDateTime, nullable=True)
    live: Mapped[bool | None] = mapped_column(nullable=True)
    verdict: Mapped[dict[str, Any] | None] = mapped_column(JSONType, nullable=True)
    # The first preview frame (the camera started for this check): audited once, not once per frame.
    previewed_at: Mapped[datetime | None] = mapped_column(UTCDateTime, nullable=True)
