"""Pydantic shapes of the attribute vocabulary, shared by records, views, statements and searches.

Every value goes through app.vocabulary.normalize_value, so a bad answer is a 422 naming the attribute
and its allowed values, whichever route it arrives by.
"""

from __future__ import annotations

from typing import Any, Literal

from typing_extensions import TypedDict

from pydantic import ConfigDict, Field, field_validator, model_validator

from app import vocabulary as vocab
from app.common.text import InputModel

Confidence = Literal["sure", "unsure", "unknown"]
Condition = Literal["viewed", "forensic"]


def _check_keys(data: Any, known: set[str]) -> Any:
    if isinstance(data, dict):
        unknown = set(data) - known
        if unknown:
            raise ValueError(f"unknown field(s) {', '.join(sorted(map(str, unknown)))}; known fields: "
                             f"{', '.join(sorted(known))}")
    return data


# A range as the witness said it, inclusive (app.vocabulary.normalize_value checks the bounds).
AgeRange = TypedDict("AgeRange", {"from": int, "to": int})
HeightRange = TypedDict("HeightRange", {"from": int | float, "to": int | float})


class Description(InputModel):
    """What a witness said: any answer may be missing or null (unknown)."""

    model_config = ConfigDict(json_schema_extra={"example": {
        "gender": "F", "age": 28, "height_cm": 162, "face_type": 4, "face_tone": 2, "eye_shape": 3,
        "eyebrow": 1, "lip": 6, "nose": 1, "special_mark": 1}})

    gender: Literal["M", "F"] | None = Field(default=None, description="M or F")
    age: int | AgeRange | None = Field(default=None, description=(
        f"years ({vocab.AGE.minimum}-{vocab.AGE.maximum}), or a range as the witness said it: "
        '{"from": 31, "to": 35} (inclusive); kept exactly as given'))
    height_cm: float | HeightRange | None = Field(default=None, description=(
        f"centimetres ({vocab.HEIGHT.minimum}-{vocab.HEIGHT.maximum}), or a range as the witness said it: "
        '{"from": 174, "to": 183}; kept exactly as given'))
    face_type: int | None = Field(default=None, ge=1, le=8)
    face_tone: int | None = Field(default=None, ge=1, le=6)
    eye_shape: int | None = Field(default=None, ge=1, le=8)
    eyebrow: int | None = Field(default=None, ge=1, le=5)
    lip: int | None = Field(default=None, ge=1, le=6)
    nose: int | None = Field(default=None, ge=1, le=9)
    special_mark: int | None = Field(default=None, ge=1, le=13)

    @model_validator(mode="before")
    @classmethod
    def _von_luschan(cls, data: Any) -> Any:
        data = _check_keys(data, set(cls.model_fields) | {"von_luschan"})
        if isinstance(data, dict) and "von_luschan" in data:
            data = dict(data)
            raw = data.pop("von_luschan")
            if raw is not None and raw != "":
                try:
                    number = float(raw)
                    if not number.is_integer():
                        raise ValueError
                    tone = vocab.face_tone_from_von_luschan(int(number))
                except (TypeError, ValueError):
                    raise ValueError(f"von_luschan: {raw!r} is not allowed; allowed values: 1-36 "
                                     "(Von Luschan chromatic scale, mapped to face_tone by Table 3.3.4)") from None
                given = data.get("face_tone")
                if given not in (None, "") and str(given) != str(tone):
                    raise ValueError(f"face_tone {given!r} disagrees with von_luschan {raw!r} (face tone {tone})")
                data["face_tone"] = tone
        return data

    @field_validator(*vocab.ATTRIBUTE_KEYS, mode="before")
    @classmethod
    def _in_domain(cls, value: Any, info: Any) -> Any:
        try:
            return vocab.normalize_value(info.field_name, value)
        except vocab.VocabularyError as error:
            raise ValueError(str(error)) from None

    def answers(self) -> dict[str, Any]:
        return {key: getattr(self, key) for key in vocab.ATTRIBUTE_KEYS}

    def known(self) -> dict[str, Any]:
        return {k: v for k, v in self.answers().items() if v is not None}


class ExactDescription(Description):
    """A person record's attributes: measured, so exact (a range is a 422); any may be missing."""

    age: int | None = Field(default=None, ge=vocab.AGE.minimum, le=vocab.AGE.maximum, description="years")
    height_cm: float | None = Field(default=None, ge=vocab.HEIGHT.minimum, le=vocab.HEIGHT.maximum)

    @field_validator(*vocab.ATTRIBUTE_KEYS, mode="before")
    @classmethod
    def _in_domain(cls, value: Any, info: Any) -> Any:
        try:
            return vocab.normalize_value(info.field_name, value, exact=True)
        except vocab.VocabularyError as error:
            raise ValueError(str(error)) from None


class PersonAttributes(ExactDescription):
    """A record in the symbolic criminal database: gender, age and height are measured, so required."""

    gender: Literal["M", "F"]
    age: int = Field(ge=vocab.AGE.minimum, le=vocab.AGE.maximum, description="years")
    height_cm: float = Field(ge=vocab.HEIGHT.minimum, le=vocab.HEIGHT.maximum)


Confidences = dict[str, Confidence]


def check_confidences(value: Any) -> dict[str, str]:
    """A map of attribute to sure / unsure / unknown (None: no confidences); anything else is a 422."""
    if value is None:
        return {}
    if not isinstance(value, dict):
        raise ValueError(f"confidences: expected a map of attribute to {' / '.join(Confidence.__args__)} "
                         f"(e.g. {{\"age\": \"unsure\"}}), got {type(value).__name__}")
    unknown = set(value) - set(vocab.ATTRIBUTE_KEYS)
    if unknown:
        raise ValueError(f"confidence given for unknown attribute(s) {', '.join(sorted(map(str, unknown)))}; known "
                         f"attributes: {', '.join(vocab.ATTRIBUTE_KEYS)}")
    return value
