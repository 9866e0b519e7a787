"""The shape of GET /api/vocabulary (app.vocabulary.as_dict), so the console's client is typed from it."""

from __future__ import annotations

from pydantic import BaseModel, ConfigDict, Field


class ValueOut(BaseModel):
    code: int | str
    label: str


class AttributeOut(BaseModel):
    key: str
    label: str
    kind: str
    question: str
    facial: bool
    thesis_table: str
    unit: str | None
    minimum: int | None
    maximum: int | None
    values: list[ValueOut]


class RangeOut(BaseModel):
    model_config = ConfigDict(populate_by_name=True)

    from_: int | float = Field(alias="from", serialization_alias="from")
    to: int | float


class AgeBandOut(BaseModel):
    code: int
    low: float
    high: float
    label: str
    range: RangeOut = Field(description="the answer a pick of this band is sent and stored as")
    said: str = Field(description="how the band is quoted, e.g. '31-35 years'")


class HeightBandOut(BaseModel):
    code: int
    low_cm: float
    high_cm: float
    label: str
    range: RangeOut = Field(description="the answer a pick of this band is sent and stored as (whole cm)")
    said: str = Field(description="how the band is quoted, e.g. '5.7-6.0 ft'")


class VonLuschanOut(BaseModel):
    low: int
    high: int
    face_tone: int


class SpecialMarkOut(BaseModel):
    code: int
    quadrant: int
    kind: str
    kind_label: str


class QuadrantOut(BaseModel):
    quadrant: int
    label: str


class VocabularyOut(BaseModel):
    attributes: list[AttributeOut]
    age_bands: list[AgeBandOut]
    height_bands: list[HeightBandOut]
    von_luschan: list[VonLuschanOut]
    special_marks: list[SpecialMarkOut]
    quadrants: list[QuadrantOut]
    dialogue_order: list[str]
    facial_keys: list[str]
    csv_columns: list[str]
    departures: list[str]
