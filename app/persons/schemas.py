from __future__ import annotations

from datetime import datetime
from typing import Any, Literal

from pydantic import BaseModel, Field

from app.common.attributes import ExactDescription, PersonAttributes
from app.common.text import InputModel

EXTERNAL_ID_PATTERN = r"^[A-Za-z0-9][A-Za-z0-9._:/-]{0,63}$"
EXTERNAL_ID = Field(min_length=1, max_length=64, pattern=EXTERNAL_ID_PATTERN,
                    description="The reference key shared with the photo database")


class PersonCreate(PersonAttributes):
    external_id: str = EXTERNAL_ID
    notes: str = Field(default="", max_length=10_000)


class PersonUpdate(ExactDescription):
    """Only the fields sent are changed; a reason is kept in the record's history."""

    notes: str | None = Field(default=None, max_length=10_000)
    reason: str = Field(default="", max_length=2_000)


class PhotoOut(BaseModel):
    id: int
    content_type: str
    width: int
    height: int
    size_bytes: int
    url: str


class PersonOut(BaseModel):
    id: int
    external_id: str
    gender: Literal["M", "F"] | None
    age: int | None
    height_cm: float | None
    face_type: int | None
    face_tone: int | None
    eye_shape: int | None
    eyebrow: int | None
    lip: int | None
    nose: int | None
    special_mark: int | None
    age_band: int | None = None
    height_band: int | None = None
    notes: str = ""
    version: int
    created_at: datetime
    created_by: str
    updated_at: datetime
    updated_by: str
    deleted_at: datetime | None = None
    photos: list[PhotoOut] = []


class PersonPage(BaseModel):
    items: list[PersonOut]
    total: int
    offset: int
    limit: int


class PersonVersionOut(BaseModel):
    version: int
    change: str
    data: dict[str, Any]
    changed_at: datetime
    changed_by: str
    reason: str


class ImportResult(BaseModel):
    created: int
    errors: list[dict[str, Any]] = []


class DeleteIn(InputModel):
    reason: str = Field(default="", max_length=2_000)
