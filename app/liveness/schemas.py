from __future__ import annotations

from datetime import datetime
from typing import Any, Literal

from pydantic import BaseModel, Field

from app.common.text import InputModel
from app.common.types import MAX_ID

Action = Literal["blink", "open_mouth", "turn_left", "turn_right"]


class ChallengeCreate(InputModel):
    person_id: int | None = Field(default=None, ge=1, le=MAX_ID,
                                  description="A record whose photos the face must match (optional)")


class ChallengeOut(BaseModel):
    id: str
    actions: list[Action] = Field(description="In the order they must be done; chosen by the server")
    expires_at: datetime


class ActionOut(BaseModel):
    action: Action
    ok: bool
    at_s: float | None = Field(default=None, description="Seconds from the recording's start")


class MatchOut(BaseModel):
    person: dict[str, Any]
    score: float = Field(description="1 - the face-encoding distance to the record's photos (possible "
                                     "match at or above 1 - threshold)")
    possible_match: bool
    threshold: float


class VerdictOut(BaseModel):
    live: bool
    actions: list[ActionOut]
    reasons: list[str]
    same_face: bool
    match: MatchOut | None = None


class PreviewOut(BaseModel):
    box: list[int] | None = Field(description="x, y, width, height of the largest face in the frame, or null")
    width: int
    height: int


class StereoFeatures(BaseModel):
    vertices: dict[str, list[float]] = Field(description="The nine landmark vertices (x, y) on the left image")
    gradients: list[float] = Field(description="The eight summed disparity gradients from the nose tip "
                                               "(eqs. 6.2-6.4)")
    disparity_coverage: float


class StereoOut(BaseModel):
    live: bool
    method: Literal["lda"]
    score: float = Field(description="Signed distance along the Fisher direction from the decision point; "
                                     "> 0: three-dimensional")
    features: StereoFeatures
    trained_on: str
    reasons: list[str]
