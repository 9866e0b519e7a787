from __future__ import annotations

from typing import Any

from pydantic import BaseModel, Field

from app.common.text import InputModel
from app.persons.schemas import PersonOut, PhotoOut


class FaceBox(BaseModel):
    box: list[int] = Field(description="x, y, width, height in the photo's pixels", min_length=4, max_length=4)


class PhotoEnrolledOut(PhotoOut):
    """A stored record photo and its face: the one enrolled for search, every one found, or a warning."""

    face: FaceBox | None
    faces: list[FaceBox] = []
    warning: str | None = None


class FaceChoice(InputModel):
    """Which face of the photo to enrol: its index in ``faces``, or a box around it."""

    face: int | None = Field(default=None, ge=0, le=1000)
    box: list[int] | None = Field(default=None, min_length=4, max_length=4)


class FaceMethodOut(BaseModel):
    name: str
    description: str


class FaceResult(BaseModel):
    rank: int
    score: float
    person: PersonOut
    photo_id: int
    photo_url: str
    explanation: dict[str, Any]


class FaceSearchOut(BaseModel):
    method: str
    disclaimer: str
    face: FaceBox
    faces: list[FaceBox]
    probe_conditions: list[str]
    gallery_photos: int
    witnesses: int = Field(description="descriptions fused with the photo (the given one, or the case's "
                                       "current statements)")
    results: list[FaceResult]
