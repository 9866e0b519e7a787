"""The in-memory, columnar gallery of person records and the encoded form of witness descriptions.

Every search method works on these arrays, never on ORM rows, so one search over 1,000,000 persons is
a handful of vectorised numpy operations (22 bytes per person). Facial codes are the vocabulary's
(1..K) with 0 = unknown, so a lookup table's row 0 stands for "unknown" and the code is the index;
gender is 0 = M, 1 = F, -1 = unknown; age -1 and height NaN are unknown. Every column, confidence and
condition code: docs/search.md.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from app import vocabulary as vocab

FACIAL_KEYS: tuple[str, ...] = vocab.FACIAL_KEYS
ATTRIBUTE_KEYS: tuple[str, ...] = vocab.ATTRIBUTE_KEYS
# Number of codes (K) of each facial attribute, in FACIAL_KEYS order.
FACIAL_SIZES: tuple[int, ...] = tuple(len(vocab.BY_KEY[key].values) for key in FACIAL_KEYS)
# The eight coded attributes as the methods see them: gender first (codes 1 = M, 2 = F), then the face.
CATEGORICAL_KEYS: tuple[str, ...] = ("gender",) + FACIAL_KEYS
CATEGORICAL_SIZES: tuple[int, ...] = (2,) + FACIAL_SIZES

GENDER_CODES: dict[str, int] = {"M": 0, "F": 1}
GENDER_LABELS: tuple[str, str] = ("M", "F")
UNKNOWN = -1

CONFIDENCE_NONE, CONFIDENCE_SURE, CONFIDENCE_UNSURE = 0, 1, 2
CONFIDENCE_CODES: dict[str | None, int] = {None: 0, "unknown": 0, "": 0, "sure": 1, "unsure": 2}
CONFIDENCE_LABELS: tuple[str | None, ...] = (None, "sure", "unsure")

CONDITIONS: tuple[str, str] = ("viewed", "forensic")
CONDITION_CODES: dict[str | None, int] = {None: -1, "viewed": 0, "forensic": 1}


def _gender_code(value: object) -> int:
    if value is None:
        return UNKNOWN
    code = GENDER_CODES.get(str(value).upper())
    if code is None:
        raise vocab.VocabularyError("gender", value)
    return code


def _confidence_code(key: str, value: object) -> int:
    try:
        return CONFIDENCE_CODES[value]  # type: ignore[index]
    except (KeyError, TypeError):
        raise ValueError(f"confidence of {key}: {value!r} is not allowed; allowed: sure, unsure, unknown") from None


def condition_code(condition: str | int | None) -> int:
    if isinstance(condition, (int, np.integer)) and not isinstance(condition, bool):
        if int(condition) in (-1, 0, 1):
            return int(condition)
    elif condition in CONDITION_CODES:
        return CONDITION_CODES[condition]  # type: ignore[index]
    raise ValueError(f"condition: {condition!r} is not allowed; allowed: viewed, forensic")


def _encode_rows(rows: Sequence[Mapping[str, object]]) -> tuple[np.ndarray, ...]:
    """Vocabulary-form dicts -> (gender, age, height, codes); missing keys and None are unknown."""
    n = len(rows)
    gender = np.full(n, UNKNOWN, dtype=np.int8)
    age = np.full(n, UNKNOWN, dtype=np.int16)
    height = np.full(n, np.nan, dtype=np.float32)
    codes = np.zeros((n, len(FACIAL_KEYS)), dtype=np.int8, order="F")
    for i, row in enumerate(rows):
        gender[i] = _gender_code(row.get("gender"))
        # A range as said stands here by its middle (the training views' columns: docs/search.md); an
        # EncodedDescription keeps its bounds too.
        if row.get("age") is not None:
            low, high = vocab.bounds(row["age"])  # type: ignore[misc]
            age[i] = int(math.floor((low + high) / 2 + 0.5))
        if row.get("height_cm") is not None:
            low, high = vocab.bounds(row["height_cm"])  # type: ignore[misc]
            height[i] = (low + high) / 2
        for j, key in enumerate(FACIAL_KEYS):
            value = row.get(key)
            if value is not None:
                code = int(value)  # type: ignore[call-overload]
                if not 1 <= code <= FACIAL_SIZES[j]:
                    raise vocab.VocabularyError(key, value)
                codes[i, j] = code
    return gender, age, height, codes


@dataclass(frozen=True, eq=False)
class Gallery:
    """Person records as columns (encoding: docs/search.md). Row i is person ``ids[i]``."""

    ids: np.ndarray
    gender: np.ndarray
    age: np.ndarray
    height: np.ndarray
    codes: np.ndarray

    def __post_init__(self) -> None:
        n = len(self.ids)
        object.__setattr__(self, "ids", np.ascontiguousarray(self.ids, dtype=np.int64))
        object.__setattr__(self, "gender", np.ascontiguousarray(self.gender, dtype=np.int8))
        object.__setattr__(self, "age", np.ascontiguousarray(self.age, dtype=np.int16))
        object.__setattr__(self, "height", np.ascontiguousarray(self.height, dtype=np.float32))
        object.__setattr__(self, "codes", np.asfortranarray(self.codes, dtype=np.int8))
        for name in ("gender", "age", "height"):
            if getattr(self, name).shape != (n,):
                raise ValueError(f"gallery column {name} has shape {getattr(self, name).shape}, expected ({n},)")
        if self.codes.shape != (n, len(FACIAL_KEYS)):
            raise ValueError(f"gallery codes have shape {self.codes.shape}, expected ({n}, {len(FACIAL_KEYS)})")

    @classmethod
    def from_records(cls, records: Sequence[Mapping[str, object]], ids: Iterable[int] | None = None) -> Gallery:
        """From dicts keyed like ``app.vocabulary`` (values already normalised; None = unknown).

        The ids come from ``ids`` if given, else from each record's ``"id"``, else 0..n-1.
        """
        gender, age, height, codes = _encode_rows(records)
        if ids is not None:
            id_array = np.fromiter(ids, dtype=np.int64, count=len(records))
        elif records and all("id" in r for r in records):
            id_array = np.array([int(r["id"]) for r in records], dtype=np.int64)  # type: ignore[call-overload]
        else:
            id_array = np.arange(len(records), dtype=np.int64)
        return cls(id_array, gender, age, height, codes)

    @classmethod
    def from_arrays(cls, *, ids: np.ndarray, gender: np.ndarray, age: np.ndarray, height: np.ndarray,
                    codes: np.ndarray) -> Gallery:
        return cls(ids, gender, age, height, codes)

    @classmethod
    def empty(cls) -> Gallery:
        return cls.from_records([])

    def __len__(self) -> int:
        return len(self.ids)

    @property
    def nbytes(self) -> int:
        return sum(a.nbytes for a in (self.ids, self.gender, self.age, self.height, self.codes))

    def record(self, index: int) -> dict[str, object]:
        """Row ``index`` back in vocabulary form (None = unknown)."""
        return self.records([index])[0]

    def records(self, rows: Sequence[int] | np.ndarray) -> list[dict[str, object]]:
        """Each of ``rows`` back in vocabulary form (None = unknown), read column by column."""
        columns = self.columns(rows)
        return [dict(zip(columns, values, strict=True)) for values in zip(*columns.values(), strict=True)]

    def columns(self, rows: Sequence[int] | np.ndarray) -> dict[str, list[object]]:
        """Per attribute (ATTRIBUTE_KEYS order), the values of ``rows`` in vocabulary form (None = unknown)."""
        rows = np.asarray(rows, dtype=np.int64)
        out: dict[str, list[object]] = {
            "gender": [GENDER_LABELS[g] if g >= 0 else None for g in self.gender[rows].tolist()],
            "age": [a if a >= 0 else None for a in self.age[rows].tolist()],
            "height_cm": [round(h, 2) if math.isfinite(h) else None for h in self.height[rows].tolist()]}
        for key, codes in zip(FACIAL_KEYS, self.codes[rows].T.tolist(), strict=True):
            out[key] = [c if c > 0 else None for c in codes]
        return out

    def subset(self, indices: np.ndarray) -> Gallery:
        indices = np.asarray(indices)
        return Gallery(self.ids[indices], self.gender[indices], self.age[indices], self.height[indices],
                       self.codes[indices])

    def replaced(self, changed: np.ndarray, rows: Gallery) -> Gallery:
        """A new gallery: the persons in ``changed`` dropped, then ``rows`` (their current state, the
        ones still active) added; rows stay in id order when they were (as ``load_gallery`` reads them)."""
        at = self.index_of(rows.ids)
        if len(rows) == len(changed) and np.all(at >= 0):  # only updates: same rows, new values
            columns = [self.gender.copy(), self.age.copy(), self.height.copy(), self.codes.copy(order="F")]
            for column, new in zip(columns, (rows.gender, rows.age, rows.height, rows.codes), strict=True):
                column[at] = new
            return Gallery(self.ids, *columns)
        keep = ~np.isin(self.ids, changed) if len(changed) else np.ones(len(self), dtype=bool)
        ids = np.concatenate([self.ids[keep], rows.ids])
        order = np.argsort(ids, kind="stable")
        return Gallery(ids[order], np.concatenate([self.gender[keep], rows.gender])[order],
                       np.concatenate([self.age[keep], rows.age])[order],
                       np.concatenate([self.height[keep], rows.height])[order],
                       np.concatenate([self.codes[keep], rows.codes])[order])

    @cached_property
    def _id_order(self) -> np.ndarray:
        return np.argsort(self.ids, kind="stable")

    def index_of(self, ids: Iterable[int] | np.ndarray) -> np.ndarray:
        """Row of each id, -1 where the id is not in the gallery."""
        wanted = np.asarray(ids if isinstance(ids, np.ndarray) else list(ids), dtype=np.int64)
        if len(self) == 0:
            return np.full(wanted.shape, -1, dtype=np.int64)
        order = self._id_order
        pos = np.searchsorted(self.ids, wanted, sorter=order)
        pos = np.minimum(pos, len(order) - 1)
        rows = order[pos]
        return np.where(self.ids[rows] == wanted, rows, -1).astype(np.int64)

    def categorical_codes(self, k: int) -> np.ndarray:
        """Column k of the eight coded attributes (``CATEGORICAL_KEYS``), 0 = unknown."""
        if k == 0:
            return self.gender_codes
        return self.codes[:, k - 1]

    @cached_property
    def gender_codes(self) -> np.ndarray:
        """Gender as 0 = unknown, 1 = M, 2 = F (the lookup-table convention)."""
        return (self.gender + 1).astype(np.int8)

    @cached_property
    def age_bands(self) -> np.ndarray:
        """Table 3.3.2 age band of every record (vocabulary.age_band), -1 = unknown."""
        return _bands(self.age.astype(np.float64), vocab.AGE_BANDS, self.age < 0)

    @cached_property
    def height_bands(self) -> np.ndarray:
        """Table 3.3.2 height band of every record (vocabulary.height_band), -1 = unknown."""
        return _bands(self.height.astype(np.float64), vocab.HEIGHT_BANDS, ~np.isfinite(self.height))


def _bands(values: np.ndarray, bands: Sequence[vocab.Band], unknown: np.ndarray) -> np.ndarray:
    """Vectorised vocabulary.age_band / height_band: the first band whose upper edge is >= the value."""
    highs = np.array([b.high for b in bands])
    out = np.searchsorted(highs, np.where(unknown, 0.0, values), side="left")
    out = np.minimum(out, len(bands) - 1).astype(np.int8)
    return np.where(unknown, np.int8(UNKNOWN), out).astype(np.int8)


def age_bands_of(age: np.ndarray) -> np.ndarray:
    age = np.asarray(age)
    return _bands(age.astype(np.float64), vocab.AGE_BANDS, age < 0)


def height_bands_of(height: np.ndarray) -> np.ndarray:
    height = np.asarray(height, dtype=np.float64)
    return _bands(height, vocab.HEIGHT_BANDS, ~np.isfinite(height))


@dataclass(frozen=True, eq=False)
class EncodedDescription:
    """One witness's description in gallery encoding, with per-answer confidence and the condition."""

    gender: int = UNKNOWN
    age: int = UNKNOWN
    height: float = float("nan")
    codes: np.ndarray = field(default_factory=lambda: np.zeros(len(FACIAL_KEYS), dtype=np.int8))
    # Per attribute in ATTRIBUTE_KEYS order: 0 = not reported, 1 = sure, 2 = unsure.
    confidence: np.ndarray = field(default_factory=lambda: np.zeros(len(ATTRIBUTE_KEYS), dtype=np.int8))
    condition: int = -1
    # Age and height as said: (low, high), equal for an exact answer, NaN unknown; ``age`` and ``height``
    # above hold a range's middle. ``ranges``: the answers given as ranges, {key: {"from", "to"}}.
    age_low: float = float("nan")
    age_high: float = float("nan")
    height_low: float = float("nan")
    height_high: float = float("nan")
    ranges: Mapping[str, Mapping[str, float]] = field(default_factory=dict)

    def bounds(self, key: str) -> tuple[float, float] | None:
        """(low, high) of the age or height answer as said; None when unknown."""
        low, high = (self.age_low, self.age_high) if key == "age" else (self.height_low, self.height_high)
        if math.isfinite(low):
            return low, high
        point = (float(self.age) if self.age >= 0 else None) if key == "age" else (
            float(self.height) if math.isfinite(self.height) else None)  # built from the columns alone
        return None if point is None else (point, point)

    def is_range(self, key: str) -> bool:
        return key in self.ranges

    def known(self, key: str) -> bool:
        if key == "gender":
            return self.gender >= 0
        if key == "age":
            return self.age >= 0
        if key == "height_cm":
            return bool(np.isfinite(self.height))
        return bool(self.codes[FACIAL_KEYS.index(key)] > 0)

    @property
    def has_confidence(self) -> bool:
        return bool(np.any(self.confidence > 0))

    def confidence_of(self, key: str) -> str | None:
        return CONFIDENCE_LABELS[int(self.confidence[ATTRIBUTE_KEYS.index(key)])]

    @property
    def gender_code(self) -> int:
        """0 = unknown, 1 = M, 2 = F."""
        return self.gender + 1

    def categorical_code(self, k: int) -> int:
        return self.gender_code if k == 0 else int(self.codes[k - 1])

    def answer(self, key: str) -> object:
        """The answer in vocabulary form (None = unknown)."""
        if key == "gender":
            return GENDER_LABELS[self.gender] if self.gender >= 0 else None
        if key in self.ranges:
            return dict(self.ranges[key])
        if key == "age":
            return self.age if self.age >= 0 else None
        if key == "height_cm":
            return round(self.height, 2) if np.isfinite(self.height) else None
        code = int(self.codes[FACIAL_KEYS.index(key)])
        return code if code > 0 else None


def encode_description(description: Mapping[str, object], confidence: Mapping[str, object] | None = None,
                       condition: str | int | None = None) -> EncodedDescription:
    """A description as produced by ``vocabulary.normalize_description`` (None = unknown) -> arrays.

    ``confidence`` maps attribute keys to "sure" / "unsure" / "unknown" / None; keys not given are
    "not reported". ``condition`` is "viewed", "forensic" or None (not stated; the learned method then
    uses its model pooled over both conditions).
    """
    unknown_keys = set(description) - set(ATTRIBUTE_KEYS)
    if unknown_keys:
        raise vocab.VocabularyError(sorted(unknown_keys)[0], None,
                                    f"unknown attribute(s) {', '.join(sorted(unknown_keys))}; known: "
                                    f"{', '.join(ATTRIBUTE_KEYS)}")
    gender, age, height, codes = _encode_rows([description])
    conf = np.zeros(len(ATTRIBUTE_KEYS), dtype=np.int8)
    for key, value in (confidence or {}).items():
        if key not in ATTRIBUTE_KEYS:
            raise ValueError(f"confidence given for unknown attribute {key!r}; known: {', '.join(ATTRIBUTE_KEYS)}")
        conf[ATTRIBUTE_KEYS.index(key)] = _confidence_code(key, value)
    said = {key: vocab.bounds(description.get(key)) for key in ("age", "height_cm")}
    nan = (float("nan"), float("nan"))
    ranges = {key: {"from": value["from"], "to": value["to"]} for key in ("age", "height_cm")
              if isinstance(value := description.get(key), dict)}
    return EncodedDescription(int(gender[0]), int(age[0]), float(height[0]), np.ascontiguousarray(codes[0]),
                              conf, condition_code(condition), *(said["age"] or nan), *(said["height_cm"] or nan),
                              ranges)


@dataclass(frozen=True, eq=False)
class TrainingViews:
    """Witness views of known persons (the learned methods' training data), as columns.

    ``person`` is the row of the described person in the gallery the views were encoded against;
    the answer columns use the gallery encoding; ``confidence`` is (v, 10) as in EncodedDescription;
    ``condition`` 0 = viewed, 1 = forensic, -1 = not stated; ``witness`` an optional witness id (-1 = none).
    """

    person: np.ndarray
    gender: np.ndarray
    age: np.ndarray
    height: np.ndarray
    codes: np.ndarray
    confidence: np.ndarray
    condition: np.ndarray
    witness: np.ndarray

    def __post_init__(self) -> None:
        v = len(self.person)
        object.__setattr__(self, "person", np.ascontiguousarray(self.person, dtype=np.int64))
        object.__setattr__(self, "gender", np.ascontiguousarray(self.gender, dtype=np.int8))
        object.__setattr__(self, "age", np.ascontiguousarray(self.age, dtype=np.int16))
        object.__setattr__(self, "height", np.ascontiguousarray(self.height, dtype=np.float32))
        object.__setattr__(self, "codes", np.asfortranarray(np.asarray(self.codes, dtype=np.int8).reshape(v, len(FACIAL_KEYS))))
        object.__setattr__(self, "confidence",
                           np.ascontiguousarray(np.asarray(self.confidence, dtype=np.int8).reshape(v, len(ATTRIBUTE_KEYS))))
        object.__setattr__(self, "condition", np.ascontiguousarray(self.condition, dtype=np.int8))
        object.__setattr__(self, "witness", np.ascontiguousarray(self.witness, dtype=np.int64))
        if self.codes.shape[1] != len(FACIAL_KEYS) or self.confidence.shape[1] != len(ATTRIBUTE_KEYS):
            raise ValueError("training views: codes must be (v, 7) and confidence (v, 10)")
        for name in ("gender", "age", "height", "condition", "witness"):
            if getattr(self, name).shape != (v,):
                raise ValueError(f"training views column {name} must have shape ({v},)")

    @classmethod
    def from_descriptions(cls, person: Sequence[int] | np.ndarray, descriptions: Sequence[Mapping[str, object]],
                          conditions: Sequence[str | int | None] | str | None = None,
                          confidences: Sequence[Mapping[str, object] | None] | None = None,
                          witnesses: Sequence[int] | None = None) -> TrainingViews:
        """Views in vocabulary form; ``person[i]`` is the gallery row described by ``descriptions[i]``."""
        v = len(descriptions)
        gender, age, height, codes = _encode_rows(descriptions)
        if conditions is None or isinstance(conditions, str):
            condition = np.full(v, condition_code(conditions), dtype=np.int8)
        else:
            condition = np.array([condition_code(c) for c in conditions], dtype=np.int8)
        conf = np.zeros((v, len(ATTRIBUTE_KEYS)), dtype=np.int8)
        for i, answer_conf in enumerate(confidences or []):
            for key, value in (answer_conf or {}).items():
                conf[i, ATTRIBUTE_KEYS.index(key)] = _confidence_code(key, value)
        witness = np.full(v, -1, dtype=np.int64) if witnesses is None else np.asarray(witnesses, dtype=np.int64)
        return cls(np.asarray(person, dtype=np.int64), gender, age, height, codes, conf, condition, witness)

    @classmethod
    def empty(cls) -> TrainingViews:
        return cls.from_descriptions([], [])

    def __len__(self) -> int:
        return len(self.person)

    @property
    def nbytes(self) -> int:
        return sum(getattr(self, name).nbytes for name in
                   ("person", "gender", "age", "height", "codes", "confidence", "condition", "witness"))

    def select(self, mask: np.ndarray) -> TrainingViews:
        return TrainingViews(self.person[mask], self.gender[mask], self.age[mask], self.height[mask],
                             self.codes[mask], self.confidence[mask], self.condition[mask], self.witness[mask])

    def description(self, i: int) -> EncodedDescription:
        """View i as an EncodedDescription (e.g. to rank a held-out view)."""
        return EncodedDescription(int(self.gender[i]), int(self.age[i]), float(self.height[i]),
                                  np.ascontiguousarray(self.codes[i]), self.confidence[i].copy(),
                                  int(self.condition[i]))

    def categorical_codes(self, k: int) -> np.ndarray:
        if k == 0:
            return (self.gender + 1).astype(np.int8)
        return self.codes[:, k - 1]
