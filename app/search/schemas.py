from __future__ import annotations

from datetime import datetime
from typing import Any, Literal

from pydantic import BaseModel, Field, field_validator, model_validator

from app import vocabulary as vocab
from app.common.attributes import Condition, Confidences, Description, check_confidences
from app.common.text import InputModel
from app.common.types import RefId
from app.persons.schemas import PersonOut
from app.search.methods import METHODS

MethodName = Literal[tuple(METHODS)]  # type: ignore[valid-type]
MAX_WITNESSES = 20


def check_trusted(value: list[str] | None) -> list[str] | None:
    if value is not None:
        unknown = [v for v in value if v not in vocab.ATTRIBUTE_KEYS]
        if unknown:
            raise ValueError(f"unknown attribute(s) {', '.join(unknown)}; allowed: {', '.join(vocab.ATTRIBUTE_KEYS)}")
    return value


class SearchIn(InputModel):
    """One description, or several witnesses' descriptions of one suspect (fused into one ranking)."""

    description: Description | None = None
    descriptions: list[Description] | None = Field(default=None, min_length=1, max_length=MAX_WITNESSES)
    method: MethodName = "query"  # type: ignore[valid-type]
    limit: int = Field(default=30, ge=1, le=100)
    trusted: list[str] | None = Field(default=None, description="attributes the score uses (thesis's "
                                                                "trusted attributes); default all")
    threshold: float | None = Field(default=None, ge=0.0, le=1.0)
    confidences: Confidences | list[Confidences] | None = Field(
        default=None, description="sure / unsure per answer; one map, or one per description")
    condition: Condition | None = Field(default=None, description="viewed or forensic, if known")
    case_id: RefId | None = None

    @field_validator("trusted")
    @classmethod
    def _trusted(cls, value: list[str] | None) -> list[str] | None:
        return check_trusted(value)

    @field_validator("confidences", mode="before")
    @classmethod
    def _confidences(cls, value: Any) -> Any:
        if isinstance(value, list):
            if not all(isinstance(v, dict) for v in value):
                raise ValueError("confidences: each item of the list is a map of attribute to "
                                 "sure / unsure / unknown, one per description")
            return [check_confidences(v) for v in value]
        return check_confidences(value) if value is not None else None

    @model_validator(mode="after")
    def _one_of(self) -> "SearchIn":
        if (self.description is None) == (self.descriptions is None):
            raise ValueError("send either description (one witness) or descriptions (several), not both/neither")
        if isinstance(self.confidences, list) and len(self.confidences) != len(self.all_descriptions()):
            raise ValueError("confidences: give one map per description")
        return self

    def all_descriptions(self) -> list[Description]:
        return [self.description] if self.description is not None else list(self.descriptions or [])

    def all_confidences(self) -> list[dict[str, str]]:
        n = len(self.all_descriptions())
        if isinstance(self.confidences, list):
            return self.confidences
        return [self.confidences or {}] * n


class CaseSearchIn(InputModel):
    method: MethodName = "witness_model"  # type: ignore[valid-type]
    limit: int = Field(default=30, ge=1, le=100)
    statement_ids: list[RefId] | None = Field(default=None, description="default: every current statement")
    trusted: list[str] | None = None
    threshold: float | None = Field(default=None, ge=0.0, le=1.0)
    use_confidences: bool = True
    overrides: dict[str, Any] | None = Field(default=None, description="answers changed for this search "
                                                                      "only (the refinement loop)")

    @field_validator("trusted")
    @classmethod
    def _trusted(cls, value: list[str] | None) -> list[str] | None:
        return check_trusted(value)

    @field_validator("overrides")
    @classmethod
    def _overrides(cls, value: dict[str, Any] | None) -> dict[str, Any] | None:
        return None if value is None else Description.model_validate(value).known() | {
            k: None for k, v in value.items() if v is None}


Verdict = Literal["agrees", "disagrees", "not_compared"]


class GridRow(BaseModel):
    """One attribute of a result: the answers as said beside the record's value."""

    key: str
    label: str
    said: list[Any] = Field(description="each witness's answer exactly as given (a range as {from, to}; null: none)")
    said_text: str = Field(description="the answers quoted as said, e.g. '31-35 years' (witnesses joined by '; ')")
    record: Any = Field(description="the record's value (null: unknown)")
    record_text: str
    verdict: Verdict = Field(description="agrees: every compared answer agrees; disagrees: one does not; "
                                         "not_compared: no answer, record unknown or not trusted")
    verdicts: list[Verdict] = Field(description="per witness")


class SearchResult(BaseModel):
    rank: int
    score: float
    relative_score: float = Field(description="score / the top result's score (1 for the top)")
    tie_group: int = Field(description="results with the same score share it; 1 = tied with the top")
    tied: bool = Field(description="another result has the same score")
    person: PersonOut
    grid: list[GridRow]
    explanation: dict[str, Any]


class UnrankedOut(BaseModel):
    person_id: int
    external_id: str
    reason: str


class ModelOut(BaseModel):
    """The model a search answered from."""

    version: str = Field(description="as model_version: the persons and views counters it was trained at")
    views: int = Field(description="training views it learned from (0 for a method that does not learn)")
    trained_at: datetime
    current: bool = Field(description="false: a previous model answered while one of the current views "
                                      "trains (the search did not wait for it)")


class SearchOut(BaseModel):
    method: str
    disclaimer: str
    search_id: int
    results: list[SearchResult]
    stats: dict[str, Any] = {}
    model_version: str = ""
    model: ModelOut | None = None
    witnesses: int = 1
    top_ties: int = Field(default=0, description="how many results share the top score")
    carrying_weight: int = Field(default=0, description="how many results carry real weight (weight_rule)")
    weight_rule: str = ""
    unranked: list[UnrankedOut] = Field(default=[], description="persons the method cannot rank at all "
                                        "(at most limit of them), with why")
    unranked_total: int = 0


class SearchMethodOut(BaseModel):
    """A ranking method and its training state in the server process that answered."""

    name: str
    description: str
    label: str = Field(default="", description="the method's name in words")
    how_it_works: str = Field(default="", description="a few plain sentences on how it ranks")
    score_meaning: str = Field(default="", description="what its score means")
    learned: bool = False
    state: Literal["ready", "training"] = Field(
        default="ready", description="ready: a model of the current data answers searches; training: not yet "
        "(searches answer from the previous model, saying so, or 503 with Retry-After before the first)")
    status: Literal["ready", "training", "not_trained", "failed"] = Field(
        default="ready", description="in more detail: training: a model is being trained; not_trained: none "
        "yet (the next search starts it); failed: the last training failed (error; the next search retries)")
    views: int | None = Field(default=None, description="training views the model searches use learned from")
    trained_on: int | None = Field(default=None, description="the same count as views (the contract's name)")
    trained_at: datetime | None = None
    model_version: str | None = None
    training_since: datetime | None = None
    training_views: int | None = Field(default=None, description="views the running training learns from")
    stale: bool = Field(default=False, description="a model of newer data is being trained or due")
    error: str | None = Field(default=None, description="why the last training failed")


class SearchRunOut(BaseModel):
    id: int
    method: str
    case_id: int | None
    statement_ids: list[int]
    request: dict[str, Any]
    results: list[dict[str, Any]]
    created_by: str
    created_at: datetime


class LineupIn(InputModel):
    suspect_person_id: RefId
    description: Description | None = None
    descriptions: list[Description] | None = Field(default=None, min_length=1, max_length=MAX_WITNESSES)
    n: int = Field(default=5, ge=1, le=20)
    method: MethodName = "witness_model"  # type: ignore[valid-type]

    @model_validator(mode="after")
    def _one_of(self) -> "LineupIn":
        if (self.description is None) == (self.descriptions is None):
            raise ValueError("send either description or descriptions")
        return self


class LineupOut(BaseModel):
    suspect: PersonOut
    fillers: list[PersonOut]
    rule: str


class StoredResult(BaseModel):
    rank: int
    score: float
    relative_score: float
    tie_group: int
    tied: bool
    person_id: int
    external_id: str
    person: PersonOut | None = Field(description="the record as it is now; null when deleted since")
    changed_since: bool = Field(description="the record changed after the search (its version moved)")
    grid: list[GridRow] = Field(description="the answers searched with beside the record as it is now")


class StoredSearchOut(BaseModel):
    """A past search reopened: what was asked, by whom, and its possible matches."""

    id: int
    method: str
    label: str = Field(description="the method's name in words")
    case_id: int | None
    statement_ids: list[int]
    request: dict[str, Any]
    created_by: str
    created_at: datetime
    model_version: str
    disclaimer: str
    results: list[StoredResult]
    top_ties: int
    carrying_weight: int
    weight_rule: str


class AppearanceSearch(BaseModel):
    search_id: int
    case_id: int | None
    case_reference: str | None
    method: str
    rank: int
    score: float
    created_by: str
    created_at: datetime


class AppearanceCase(BaseModel):
    case_id: int
    reference: str
    title: str


class AppearancesOut(BaseModel):
    """Where a record appeared: the searches it was a possible match in, and their cases."""

    searches: list[AppearanceSearch]
    cases: list[AppearanceCase]
    limited: bool = Field(description="true: only the caller's own searches and cases are shown (officer)")
