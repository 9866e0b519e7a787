"""Every query on liveness challenges."""

from __future__ import annotations

from datetime import datetime
from typing import Any

from sqlalchemy import select, update
from sqlalchemy.orm import Session

from app.liveness.models import LivenessChallenge


def get(session: Session, public_id: str) -> LivenessChallenge | None:
    return session.scalar(select(LivenessChallenge).where(LivenessChallenge.public_id == public_id))


def add(session: Session, challenge: LivenessChallenge) -> LivenessChallenge:
    session.add(challenge)
    session.flush()
    return challenge


def claim(session: Session, challenge_id: int, at: datetime, live: bool, verdict: dict[str, Any]) -> bool:
    """Marks the challenge answered with its verdict, unless it already is: one conditional UPDATE, so of
    two answers racing exactly one claims it (False: someone else answered first)."""
    result = session.execute(
        update(LivenessChallenge)
        .where(LivenessChallenge.id == challenge_id, LivenessChallenge.answered_at.is_(None))
        .values(answered_at=at, live=live, verdict=verdict)
        .execution_options(synchronize_session=False))
    return result.rowcount == 1


def first_preview(session: Session, challenge_id: int, at: datetime) -> bool:
    """Marks the challenge's camera as started, unless it already is (True: this is the first preview)."""
    result = session.execute(
        update(LivenessChallenge)
        .where(LivenessChallenge.id == challenge_id, LivenessChallenge.previewed_at.is_(None))
        .values(previewed_at=at)
        .execution_options(synchronize_session=False))
    return result.rowcount == 1
