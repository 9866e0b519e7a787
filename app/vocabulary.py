"""The attribute vocabulary: the single source of truth for every attribute, code and label.

After the thesis, chapter 3, section 3.3.2, Tables 3.3.1-3.3.10. Everything else (database columns,
CSV import, the search methods, the console's numbered pictures, the sketch composite) reads from here;
the console gets it from ``GET /api/vocabulary`` and never hard-codes it. Where the thesis's tables
disagree with each other: ``THESIS_DEPARTURES`` (served in the vocabulary) and docs/thesis-errata.md.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from typing import Literal

AttributeKind = Literal["nominal", "ordinal", "interval"]


@dataclass(frozen=True)
class Attribute:
    key: str
    label: str
    kind: AttributeKind
    question: str
    # Coded attributes: code -> label, in display order. Interval attributes have none.
    values: dict[int | str, str] = field(default_factory=dict)
    unit: str | None = None
    minimum: int | None = None
    maximum: int | None = None
    facial: bool = False
    thesis_table: str = ""

    @property
    def codes(self) -> list[int | str]:
        return list(self.values)

    def domain_text(self) -> str:
        """What a person reads in an error message: the allowed values of this attribute."""
        if self.values:
            return ", ".join(f"{code} ({label})" for code, label in self.values.items())
        return f"{self.minimum}-{self.maximum} {self.unit}"


GENDER = Attribute(
    key="gender", label="Gender", kind="nominal", thesis_table="3.3.1",
    question="Was the person a man or a woman?",
    values={"M": "Male", "F": "Female"},
)
AGE = Attribute(
    key="age", label="Age", kind="interval", unit="years", minimum=10, maximum=100, thesis_table="3.3.2",
    question="About how old was the person?",
)
HEIGHT = Attribute(
    key="height_cm", label="Height", kind="interval", unit="cm", minimum=120, maximum=230,
    thesis_table="3.3.2", question="About how tall was the person?",
)
FACE_TYPE = Attribute(
    key="face_type", label="Face type", kind="nominal", facial=True, thesis_table="3.3.3",
    question="Which picture is closest to the shape of the face?",
    values={1: "Oblong", 2: "Rectangle", 3: "Round", 4: "Oval", 5: "Square", 6: "Diamond",
            7: "Inverted triangle", 8: "Triangle"},
)
FACE_TONE = Attribute(
    key="face_tone", label="Face tone", kind="ordinal", facial=True, thesis_table="3.3.4",
    question="Which skin tone is closest to the person's face?",
    values={1: "Very light or white", 2: "Light", 3: "Light intermediate",
            4: "Dark intermediate or olive", 5: "Dark or brown", 6: "Very dark or black"},
)
EYE_SHAPE = Attribute(
    key="eye_shape", label="Eye shape", kind="nominal", facial=True, thesis_table="3.3.5",
    question="Which picture is closest to the person's eyes?",
    values={1: "Deep set", 2: "Monolid", 3: "Hooded", 4: "Protruding", 5: "Upturned", 6: "Downturned",
            7: "Close set", 8: "Wide set"},
)
EYEBROW = Attribute(
    key="eyebrow", label="Eyebrows", kind="nominal", facial=True, thesis_table="3.3.7",
    question="Which picture is closest to the person's eyebrows?",
    values={1: "Round", 2: "Hard angled", 3: "Soft angled", 4: "S-shaped", 5: "Flat"},
)
LIP = Attribute(
    key="lip", label="Lips", kind="nominal", facial=True, thesis_table="3.3.8",
    question="Which picture is closest to the person's lips?",
    values={1: "Heavy upper", 2: "Heavy lower", 3: "Thin", 4: "Wide", 5: "Round", 6: "Full"},
)
NOSE = Attribute(
    key="nose", label="Nose", kind="nominal", facial=True, thesis_table="3.3.6",
    question="Which picture is closest to the person's nose?",
    values={1: "Roman", 2: "Monroe", 3: "Flat", 4: "Hooked", 5: "Greek", 6: "Big", 7: "Small",
            8: "Sean Penn", 9: "Wavy"},
)

# Table 3.3.9: quadrant 1-4 x kind, in the order 1M 1C 1B 2M ... 4B, after code 1 = no mark.
MARK_KINDS: dict[str, str] = {"M": "Mole", "C": "Cut", "B": "Birthmark"}
QUADRANTS: dict[int, str] = {1: "upper left", 2: "upper right", 3: "lower left", 4: "lower right"}
_MARKS: dict[int, tuple[int, str]] = {
    2 + 3 * (q - 1) + i: (q, kind) for q in QUADRANTS for i, kind in enumerate(MARK_KINDS)
}
SPECIAL_MARK = Attribute(
    key="special_mark", label="Special mark", kind="nominal", facial=True, thesis_table="3.3.9",
    question="Did the face have a mole, a cut or a birthmark? Where?",
    values={1: "No mark"} | {
        code: f"{MARK_KINDS[kind]}, quadrant {q} ({QUADRANTS[q]})" for code, (q, kind) in _MARKS.items()
    },
)

ATTRIBUTES: tuple[Attribute, ...] = (
    GENDER, AGE, HEIGHT, FACE_TYPE, FACE_TONE, EYE_SHAPE, EYEBROW, LIP, NOSE, SPECIAL_MARK,
)
BY_KEY: dict[str, Attribute] = {a.key: a for a in ATTRIBUTES}
ATTRIBUTE_KEYS: tuple[str, ...] = tuple(a.key for a in ATTRIBUTES)
# The seven facial attributes the thesis's match score compares (section 3.3.3.3).
FACIAL_KEYS: tuple[str, ...] = tuple(a.key for a in ATTRIBUTES if a.facial)
CODED_KEYS: tuple[str, ...] = tuple(a.key for a in ATTRIBUTES if a.values)
# The dialogue's order of questions (section 3.3.1): the physical attributes first, then the face.
DIALOGUE_ORDER: tuple[str, ...] = ATTRIBUTE_KEYS
# CSV column order of the contract.
CSV_COLUMNS: tuple[str, ...] = ("external_id",) + ATTRIBUTE_KEYS


def special_mark_code(quadrant: int | None, kind: str | None) -> int:
    """Table 3.3.9: (quadrant, kind) -> code; no quadrant or no kind means code 1, no mark."""
    if quadrant is None or kind is None:
        return 1
    if quadrant not in QUADRANTS or kind not in MARK_KINDS:
        raise ValueError(f"special mark needs quadrant 1-4 and kind M, C or B, got {quadrant!r}, {kind!r}")
    return 2 + 3 * (quadrant - 1) + list(MARK_KINDS).index(kind)


def special_mark_parts(code: int) -> tuple[int, str] | None:
    """Table 3.3.9: code -> (quadrant, kind), or None for code 1 (no mark)."""
    if code == 1:
        return None
    if code not in _MARKS:
        raise ValueError(f"special mark code must be 1-13, got {code!r}")
    return _MARKS[code]


# Table 3.3.4: Von Luschan chromatic scale 1-36 -> face tone 1-6.
VON_LUSCHAN_BANDS: tuple[tuple[int, int, int], ...] = (
    (1, 5, 1), (6, 10, 2), (11, 15, 3), (16, 21, 4), (22, 28, 5), (29, 36, 6),
)


def face_tone_from_von_luschan(value: int) -> int:
    for low, high, tone in VON_LUSCHAN_BANDS:
        if low <= value <= high:
            return tone
    raise ValueError(f"von_luschan must be 1-36, got {value!r}")


@dataclass(frozen=True)
class Band:
    code: int
    low: float  # inclusive
    high: float  # inclusive for age (whole years); for height the band is (low, high]
    label: str

    @property
    def middle(self) -> float:
        return (self.low + self.high) / 2


def _age_bands() -> tuple[Band, ...]:
    bands = [Band(0, 10, 14, "10-14"), Band(1, 15, 20, "15-20")]
    low = 21
    while low <= AGE.maximum:
        high = min(low + 4, AGE.maximum)
        bands.append(Band(len(bands), low, high, f"{low}-{high}"))
        low += 5
    return tuple(bands)


FOOT_CM = 30.48


def _height_bands() -> tuple[Band, ...]:
    feet = [4.5, 4.8, 5.1, 5.4, 5.7, 6.0, 6.3, 6.6]
    bands = [Band(0, HEIGHT.minimum, round(feet[0] * FOOT_CM, 2), "under 4.5 ft")]
    for i in range(len(feet) - 1):
        bands.append(Band(i + 1, round(feet[i] * FOOT_CM, 2), round(feet[i + 1] * FOOT_CM, 2),
                          f"{feet[i]}-{feet[i + 1]} ft"))
    bands.append(Band(len(bands), round(feet[-1] * FOOT_CM, 2), HEIGHT.maximum, "over 6.6 ft"))
    return tuple(bands)


AGE_BANDS: tuple[Band, ...] = _age_bands()
HEIGHT_BANDS: tuple[Band, ...] = _height_bands()


def _half_up(x: float) -> int:
    return int(math.floor(x + 0.5))


def band_range(key: str, band: Band) -> dict[str, int]:
    """The answer a witness's pick of ``band`` is stored as: its bounds (heights in whole cm, so
    5.7-6.0 ft = 174-183 cm)."""
    if key == "age":
        return {"from": int(band.low), "to": int(band.high)}
    return {"from": _half_up(band.low), "to": _half_up(band.high)}


def bands_for(key: str) -> tuple[Band, ...]:
    return AGE_BANDS if key == "age" else HEIGHT_BANDS


def picked_band(key: str, value: object) -> Band | None:
    """The band whose pick a range answer is (``band_range`` equal to it), else None."""
    if not isinstance(value, dict):
        return None
    for band in bands_for(key):
        given = band_range(key, band)
        if float(given["from"]) == float(value["from"]) and float(given["to"]) == float(value["to"]):
            return band
    return None


def bands_of_range(key: str, low: float, high: float) -> list[int]:
    """Table 3.3.2 bands a range covers. Ages: every band sharing a year with it. Heights: every band it
    overlaps by more than 1 cm (a band pick's whole-cm bounds, 174-183 for (173.74, 182.88], stay one
    band); a range narrower than that: the band of its middle."""
    if key == "age":
        return [b.code for b in AGE_BANDS if b.low <= high and b.high >= low]
    codes = [b.code for b in HEIGHT_BANDS if min(high, b.high) - max(low, b.low) > 1.0]
    return codes or [height_band((low + high) / 2)]


def _number_text(value: float) -> str:
    return str(int(value)) if float(value).is_integer() else f"{float(value):g}"


def said_text(key: str, value: object) -> str:
    """An answer quoted as the witness gave it: "31-35 years", "5.7-6.0 ft", "178 cm", "Protruding (4)";
    "unknown" for no answer."""
    if value is None:
        return "unknown"
    attribute = BY_KEY[key]
    if key in RANGE_KEYS:
        if isinstance(value, dict):
            band = picked_band(key, value)
            if band is not None:
                return band_said(key, band)
            return f"{_number_text(value['from'])}-{_number_text(value['to'])} {attribute.unit}"
        return f"{_number_text(value)} {attribute.unit}"  # type: ignore[arg-type]
    label = attribute.values.get(value)  # type: ignore[arg-type]
    if label is None:
        return str(value)
    return label if key == "gender" else f"{label} ({value})"


def band_said(key: str, band: Band) -> str:
    """How a band is quoted: "31-35 years", "5.7-6.0 ft", "under 4.5 ft"."""
    if key == "age":
        return f"{int(band.low)}-{int(band.high)} years"
    return band.label


def age_band(years: float) -> int:
    """Table 3.3.2 age band of an age in years (extended below 15 and above 60)."""
    for band in AGE_BANDS:
        if years <= band.high:
            return band.code
    return AGE_BANDS[-1].code


def height_band(cm: float) -> int:
    """Table 3.3.2 height band of a height in centimetres (decimal feet, docs/thesis-errata.md)."""
    for band in HEIGHT_BANDS:
        if cm <= band.high:
            return band.code
    return HEIGHT_BANDS[-1].code


class VocabularyError(ValueError):
    """An answer outside an attribute's domain; carries the attribute and its allowed values."""

    def __init__(self, key: str, value: object, message: str | None = None):
        self.key = key
        self.value = value
        attribute = BY_KEY.get(key)
        allowed = attribute.domain_text() if attribute else ", ".join(ATTRIBUTE_KEYS)
        self.allowed = allowed
        super().__init__(message or f"{key}: {value!r} is not allowed; allowed values: {allowed}")


RANGE_KEYS: tuple[str, ...] = ("age", "height_cm")
_RANGE_TEXT = re.compile(r"^\s*(\d+(?:\.\d+)?)\s*[-\u2013]\s*(\d+(?:\.\d+)?)\s*$")


def range_text(key: str) -> str:
    """What a range of ``key`` may be, for an error message."""
    attribute = BY_KEY[key]
    whole = "whole years" if attribute is AGE else "cm"
    return (f"a number {attribute.minimum}-{attribute.maximum} {attribute.unit}, or a range "
            f'{{"from": a, "to": b}} ({whole}, {attribute.minimum} <= a <= b <= {attribute.maximum}; '
            f'in CSV "a-b")')


def _range_value(key: str, value: object) -> dict[str, int | float]:
    """A range answer -> ``{"from": a, "to": b}`` in the attribute's units (ages whole years, heights
    to 0.01 cm); a dict with other keys, a bound out of the domain or from > to is a VocabularyError."""
    attribute = BY_KEY[key]
    allowed = range_text(key)
    if isinstance(value, str):
        match = _RANGE_TEXT.match(value)
        if match is None:
            raise VocabularyError(key, value, f"{key}: {value!r} is not allowed; allowed: {allowed}")
        bounds: list[object] = [match.group(1), match.group(2)]
    else:
        if not isinstance(value, dict) or set(value) != {"from", "to"}:
            raise VocabularyError(key, value, f"{key}: {value!r} is not allowed; a range needs exactly "
                                  f'"from" and "to"; allowed: {allowed}')
        bounds = [value["from"], value["to"]]
    numbers = []
    for bound in bounds:
        if isinstance(bound, bool) or not isinstance(bound, (int, float, str)):
            raise VocabularyError(key, value, f"{key}: {value!r} is not allowed; allowed: {allowed}")
        try:
            number = float(bound)
        except ValueError:
            raise VocabularyError(key, value, f"{key}: {value!r} is not allowed; allowed: {allowed}") from None
        if number != number or not attribute.minimum <= number <= attribute.maximum:  # type: ignore[operator]
            raise VocabularyError(key, value, f"{key}: {value!r} is not allowed; a range's bounds must lie in "
                                  f"{attribute.minimum}-{attribute.maximum} {attribute.unit}; allowed: {allowed}")
        if attribute is AGE and not number.is_integer():
            raise VocabularyError(key, value, f"{key}: {value!r} is not allowed; ages are whole years; "
                                  f"allowed: {allowed}")
        number = round(number, 2)
        numbers.append(int(number) if attribute is AGE or number.is_integer() else number)
    if numbers[0] > numbers[1]:
        raise VocabularyError(key, value, f"{key}: {value!r} is not allowed; \"from\" must not exceed \"to\"; "
                              f"allowed: {allowed}")
    return {"from": numbers[0], "to": numbers[1]}


def bounds(value: object) -> tuple[float, float] | None:
    """(low, high) of a stored age or height answer: an exact value is (v, v); None is unknown."""
    if value is None:
        return None
    if isinstance(value, dict):
        return float(value["from"]), float(value["to"])
    return float(value), float(value)  # type: ignore[arg-type]


def normalize_value(key: str, value: object, *, exact: bool = False) -> int | str | dict | None:
    """One answer -> its stored form, or None for unknown. Raises VocabularyError when out of domain.

    Accepts codes as int or numeric strings (CSV cells, speech), gender as M/F (any case) or
    male/female, ages and heights as numbers (heights rounded to 0.01 cm, ages to whole years), or, as
    the witness said them, as ranges ``{"from": a, "to": b}`` or text "a-b" (CSV), stored as
    ``{"from": a, "to": b}``. ``exact``: a person record's value, never a range.
    """
    attribute = BY_KEY.get(key)
    if attribute is None:
        raise VocabularyError(key, value, f"unknown attribute {key!r}; known: {', '.join(ATTRIBUTE_KEYS)}")
    if value is None or (isinstance(value, str) and value.strip() == ""):
        return None
    if key in RANGE_KEYS and (isinstance(value, dict) or (isinstance(value, str) and _RANGE_TEXT.match(value))):
        if exact:
            raise VocabularyError(key, value, f"{key}: {value!r} is not allowed; a record's {attribute.label.lower()}"
                                  f" is one number: {attribute.minimum}-{attribute.maximum} {attribute.unit}")
        return _range_value(key, value)
    if attribute is GENDER:
        text = str(value).strip().upper()
        text = {"MALE": "M", "FEMALE": "F", "MAN": "M", "WOMAN": "F"}.get(text, text)
        if text not in GENDER.values:
            raise VocabularyError(key, value)
        return text
    # An age or height a witness gave may also be a range: the message says so (a record's may not).
    message = (f"{key}: {value!r} is not allowed; allowed: {range_text(key)}"
               if key in RANGE_KEYS and not exact else None)
    if isinstance(value, bool):
        raise VocabularyError(key, value, message)
    try:
        number = float(str(value).strip()) if isinstance(value, str) else float(value)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        raise VocabularyError(key, value, message) from None
    if number != number:  # NaN
        raise VocabularyError(key, value, message)
    if attribute.values:
        if not number.is_integer() or int(number) not in attribute.values:
            raise VocabularyError(key, value)
        return int(number)
    if not attribute.minimum <= number <= attribute.maximum:  # type: ignore[operator]
        raise VocabularyError(key, value, message)
    if attribute is AGE:
        return int(round(number))
    return round(number, 2)  # type: ignore[return-value]


def normalize_description(raw: dict[str, object]) -> dict[str, int | str | None]:
    """A whole description -> {key: value or None} over every attribute.

    ``von_luschan`` (1-36) is accepted in place of ``face_tone`` and mapped by Table 3.3.4.
    Collects every bad answer and raises one VocabularyGroupError listing them all.
    """
    errors: list[VocabularyError] = []
    out: dict[str, int | str | None] = {key: None for key in ATTRIBUTE_KEYS}
    for key, value in raw.items():
        if key == "von_luschan":
            if value is None or value == "":
                continue
            try:
                number = float(value)  # type: ignore[arg-type]
                if not number.is_integer():
                    raise ValueError
                tone = face_tone_from_von_luschan(int(number))
            except (TypeError, ValueError):
                errors.append(VocabularyError("face_tone", value, f"von_luschan: {value!r} is not allowed; "
                                              "allowed values: 1-36 (Von Luschan chromatic scale)"))
                continue
            if raw.get("face_tone") not in (None, "") and raw.get("face_tone") != tone:
                errors.append(VocabularyError("face_tone", raw.get("face_tone"),
                                              f"face_tone {raw.get('face_tone')!r} disagrees with "
                                              f"von_luschan {value!r} (tone {tone})"))
                continue
            out["face_tone"] = tone
            continue
        try:
            normalized = normalize_value(key, value)
        except VocabularyError as error:
            errors.append(error)
            continue
        if key == "face_tone" and normalized is None and out["face_tone"] is not None:
            continue
        out[key] = normalized
    if errors:
        raise VocabularyGroupError(errors)
    return out


class VocabularyGroupError(ValueError):
    def __init__(self, errors: list[VocabularyError]):
        self.errors = errors
        super().__init__("; ".join(str(e) for e in errors))


def as_dict() -> dict[str, object]:
    """The vocabulary as served at GET /api/vocabulary."""
    return {
        "attributes": [
            {
                "key": a.key,
                "label": a.label,
                "kind": a.kind,
                "question": a.question,
                "facial": a.facial,
                "thesis_table": a.thesis_table,
                "unit": a.unit,
                "minimum": a.minimum,
                "maximum": a.maximum,
                "values": [{"code": code, "label": label} for code, label in a.values.items()],
            }
            for a in ATTRIBUTES
        ],
        "age_bands": [{"code": b.code, "low": b.low, "high": b.high, "label": b.label,
                       "range": band_range("age", b), "said": band_said("age", b)} for b in AGE_BANDS],
        "height_bands": [
            {"code": b.code, "low_cm": b.low, "high_cm": b.high, "label": b.label,
             "range": band_range("height_cm", b), "said": band_said("height_cm", b)} for b in HEIGHT_BANDS
        ],
        "von_luschan": [{"low": lo, "high": hi, "face_tone": tone} for lo, hi, tone in VON_LUSCHAN_BANDS],
        "special_marks": [
            {"code": code, "quadrant": q, "kind": kind, "kind_label": MARK_KINDS[kind]}
            for code, (q, kind) in _MARKS.items()
        ],
        "quadrants": [{"quadrant": q, "label": label} for q, label in QUADRANTS.items()],
        "dialogue_order": list(DIALOGUE_ORDER),
        "facial_keys": list(FACIAL_KEYS),
        "csv_columns": list(CSV_COLUMNS),
        "departures": list(THESIS_DEPARTURES),
    }


THESIS_DEPARTURES: tuple[str, ...] = (
    "Eye shape: Tables 3.3.5 and 3.3.10 state domain 1-9 but list 8 shapes; the domain is 1-8.",
    "Gender: Table 3.3.10 codes it [1-2]; Table 3.3.1 and the API use M and F.",
    "Age: Table 3.3.2 stops at 56-60 but Table 3.3.12 holds a 70-year-old; bands continue every 5 years "
    "to 100, and ages 10-14 form band 0.",
    "Height: the bands of Table 3.3.2 are read as decimal feet (uniform 9.144 cm), extended with "
    "'under 4.5 ft' and 'over 6.6 ft'.",
    "Table 3.3.12, record S18: eyebrow 6 lies outside Table 3.3.7 (1-5); seeded as unknown.",
)


def in_order(answers: dict[str, object]) -> dict[str, object]:
    """A stored description in the vocabulary's order, each range as {"from", "to"} (PostgreSQL's JSONB
    keeps no key order); keys outside the vocabulary follow as they were."""
    out: dict[str, object] = {}
    for key in ATTRIBUTE_KEYS:
        if key in answers:
            value = answers[key]
            out[key] = {"from": value["from"], "to": value["to"]} if isinstance(value, dict) and set(value) == {
                "from", "to"} else value
    out.update({k: v for k, v in answers.items() if k not in out})
    return out
