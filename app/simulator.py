"""Seeded witness simulator: a population of person records and witness views of them.

The thesis tested its methods on views that volunteers gave of photographed persons, in two test cases
(section 3.3.3.3, "Result and Discussion"; section 3.3.3.4, "Results and discussions"): ``viewed``, the
photograph in front of the witness, and ``forensic``, the photograph shown one day before. That data is
not available, so ``python -m app evaluate`` and the benchmarks run on this simulation instead.
Everything is deterministic from the seed. Two presets (``SimulatorParams``; ``simulate_population(...,
params="calibrated" | "first_principles")``, and every view of a population uses its preset):

- ``first_principles`` ("harsh"): every parameter documented below, chosen with the reason next to it
  before any method was measured on it, and never changed since.
- ``calibrated``, the default: the same model with knobs (``CalibrationKnobs``) fitted so that the
  thesis's OWN methods reproduce the thesis's OWN figures on its real witnesses
  (``app.simulator_calibration``): two per condition for the witnesses' errors, and one for the
  population's perception (how often the expert's label is not what lay witnesses see). The
  first-principles witnesses are far noisier than the thesis's: on them the thesis's rough-set method
  reaches top-10 70 % viewed / 40 % forensic against the 92.29 / 89.36 % it reports, and the query's
  +-5 year / +-5 cm filter loses 61 / 71 % of the true persons against 2.33 / 8.42 %.
- ``calibrated_v1``: the first calibration (three figures, the perception following ``categorical``),
  kept for comparison; on it the labels agree with what witnesses see far more than the thesis's
  query figures allow, and the query ranks better than rough sets.

Calibrated preset. ``categorical`` multiplies every categorical error probability of a condition
(P(facial answer wrong) = k (1 - min(accuracy x skill, 0.98)); gender errors), ``interval`` every age
and height error magnitude (noise and witness-bias SDs, regression to the middle, gross-error rate);
the viewed ``interval`` also scales the perceived age/height offset SDs, and the viewed ``perception``
the facial shift probabilities (0.25 x knob, special mark 0.10 x knob, capped at 1). Unchanged:
marginals, error shapes (similar categories, prototype pull, tone steps), don't-know rates,
confidences, rounding habits. Targets, four per condition: rough-set top-1 and top-10 and the query's
false negatives (results texts of sections 3.3.3.4 / 3.3.3.3; the conclusion's 92.67 / 73.83 and
2.3 / 3.8 come without counts) and the query's top-10 (conclusion 3.5: 55.2 / 42.0, on 1200 views of
its 240-person gallery). Fit: interval by bisection on the query FN, categorical and perception by
minimum chi-square over the four figures (the thesis's binomial errors on 480 / 1200 views plus ours),
on 300 persons x (5 training + 2 test) views; rough sets and the query's top-10 on calibration seeds
7001, 7011, ..., 7051 (3,600 test views), the FN on 24 seeds 7001-7231 (50,400 views); none is an
evaluation seed and no other method was run. Produced by ``python -m app.simulator_calibration``
(379 s wall here):

=========  =====  ========  ==========  ==============  ===============  ==========  ============  =====
condition  categ  interval  perception  roughset top-1  roughset top-10  query FN    query top-10  chi2
=========  =====  ========  ==========  ==============  ===============  ==========  ============  =====
viewed     0.800  0.302     4.0         66.64 (60.32)   90.92 (92.29)    2.34 (2.33) 60.36 (55.2)  17.9
forensic   0.580  0.297     (viewed)    55.64 (47.28)   85.61 (89.36)    8.37 (8.42) 49.61 (42.0)  39.5
=========  =====  ========  ==========  ==============  ===============  ==========  ============  =====

(thesis in brackets; first principles on the same seeds: 34.94 / 70.31 / 60.97 / 35.00 viewed, 11.94 /
39.81 / 71.13 / 22.50 forensic). What pins the perception knob: the rough sets learn from views and do
not notice it, the query matches labels. With every other knob as calibrated, a perception of 1 / 2 /
3 / 3.75 / 4 (facial shift 0.25 / 0.5 / 0.75 / 0.94 / 1.0) gives the query's top-10 about 96 / 90 / 79
/ 66 / 60 % viewed, rough sets 91-92 % throughout. The fit sits at the grid's end, 4: every categorical
facial label reads to lay witnesses as a look-alike category (a rounder face, the next tone), and it
still leaves the query 5 / 8 points above the thesis's top-10. That is a strong statement about the
thesis's labels, and it is the one the thesis's own figures make: its witnesses agree with each other
(rough sets, trained on their views, rank well) far more than with the expert's labels (the query,
matching labels, ranks the true person in its top 10 only 55 % of the time although its filter keeps
him 97.7 % of the time). The thesis says as much in its conclusion (the query "requires an expert to
label the database, while the rough set based approach utilizes general/common man views"). Not fitted
and matched anyway: the query's cumulative top-20, 82.5 % viewed against the thesis's 81.7 (seed
2024). The rough-set pair is still off in one direction (true person less often first but more often
in the top 10 on the thesis's witnesses than one error scale gives: +6.3 / -1.4 points viewed, +8.4 /
-3.8 forensic). Consequences worth knowing: the calibrated forensic facial answers are about as
accurate as the viewed ones (the thesis's forensic figures are only a little below its viewed ones);
forensic stays worse through don't-knows, gender, age and height. The first calibration (three
figures; ``calibrated_v1``: categorical 0.84 viewed, shift 0.21) left the query's top-10 at 96 / 88 %.

First-principles parameters (the ``first_principles`` preset).

Population (``simulate_population(n, seed)``), attributes independent unless stated:

- gender: P(F) = 0.5 (the brief; the thesis's galleries are near 50/50).
- age: 15 + Gamma(shape 2, scale 7.5) years, clipped to 15-70, whole years: mean 30, mode 22.5, a long
  tail to 70, the shape of the age-crime curve (offending peaks in the late teens/twenties).
- height: men N(171, 7.0) cm, women N(158, 6.5) cm, clipped to 140-205, to 0.1 cm: between South Asian
  and European adult means, with the usual 6-7 cm spread of anthropometric surveys.
- face tone 1-6: (.10, .20, .28, .22, .13, .07): a mixed population, intermediate tones most frequent.
- the categorical facial attributes are non-uniform, the commonest category 2-5 times the rarest
  (``FACIAL_DISTRIBUTIONS``); special mark: 70 % none, the rest moles (60 %) > birthmarks (25 %) >
  cuts (15 %), quadrant uniform.
- the records are complete (the expert labelled every attribute); ``record_unknown`` can blank some.

Person-specific perception (hidden from the methods): a face reads differently to lay witnesses than
to the expert labeller, consistently across witnesses. For each person and facial attribute, with
probability ``shift_probability`` (0.25; 0.10 for the special mark, a discrete salient feature) the
"perceived" value is a similar category of the label (``SIMILAR``; for face tone one step up or down);
witnesses then describe the perceived value. Inter-rater agreement on face-shape categories is only
moderate, so one attribute in four reading differently is a middle-of-the-road choice. Perceived age =
age + N(0, 3.0) years (people look older or younger than they are; apparent-age studies report person-
level spreads of 3-5 years); perceived height = height + N(0, 2.0) cm (build, posture, footwear).

Witness views (``simulate_views(population, per_person, condition, seed, witness_offset)``): each
witness describes ``views_per_witness`` = 15 different persons (the thesis's volunteers described 15-20
each); witnesses have a skill factor N(1, 0.10) clipped to 0.7-1.2 that scales their accuracy, an age
bias N(0, 2.0) years, a height bias N(0, 3.0) cm and a confidence offset U(-0.1, 0.1). Per answer,
with condition parameters ``CONDITIONS[condition]``:

- "don't know" with probability ``unknown`` (per attribute; more for forensic).
- gender: wrong with probability ``gender_error`` (0.5 % viewed, 2 % forensic).
- a categorical facial attribute: the perceived value with probability ``accuracy[key]`` x skill;
  otherwise an error: in the forensic case, with probability ``prototype_pull`` (0.15) the commonest
  category (memory drifts to the prototype); else with probability ``similar_error`` (0.7) a similar
  category, else any other category uniformly. Face tone errors are one step (80 %) or two steps.
  Viewed accuracies run from 0.50 (nose, 9 look-alike categories) to 0.85 (special mark, salient);
  forensic ones are 0.15 lower (0.35-0.70), the loss of feature recall after a day's delay.
- age: perceived age + witness bias + rho (30 - perceived age) + N(0, sigma(t)^2), sigma(t) =
  (2.5 + 0.08 t) years viewed, x 1.4 forensic; rho (regression towards the middle: the young are
  over-, the old under-estimated) 0.10 viewed, 0.20 forensic; a gross error (uniform 15-70) with
  probability 1 % / 3 %; rounded to a multiple of 5 with probability 0.35 / 0.5 (age heaping).
- height: perceived height + witness bias + rho (gender mean - perceived height) + N(0, sigma^2),
  sigma 5 cm viewed / 7 cm forensic, rho 0.2 / 0.3; given in whole inches (2.54 cm steps) with
  probability 0.5 (people think in feet and inches). A face photograph shows height poorly, so even
  the viewed case is noisy and often "don't know" (8 % / 15 %).
- confidence: "sure" with probability 0.80 (viewed) / 0.70 (forensic) when the answer is what the
  witness perceived (for age and height: within 5 years / 5 cm of the perceived value) and 0.45 / 0.40
  when it is not, plus the witness's offset: correlated with correctness, but far from a reliable
  signal (a witness cannot know where the expert's label differs from what everyone perceives).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from app import vocabulary as vocab
from app.search.gallery import (
    ATTRIBUTE_KEYS,
    CONDITION_CODES,
    CONFIDENCE_LABELS,
    FACIAL_KEYS,
    GENDER_LABELS,
    Gallery,
    TrainingViews,
)

FACIAL_DISTRIBUTIONS: dict[str, tuple[float, ...]] = {
    # Oblong, Rectangle, Round, Oval, Square, Diamond, Inverted triangle, Triangle
    "face_type": (0.12, 0.08, 0.17, 0.28, 0.13, 0.08, 0.09, 0.05),
    "face_tone": (0.10, 0.20, 0.28, 0.22, 0.13, 0.07),
    # Deep set, Monolid, Hooded, Protruding, Upturned, Downturned, Close set, Wide set
    "eye_shape": (0.14, 0.07, 0.20, 0.08, 0.14, 0.14, 0.11, 0.12),
    # Round, Hard angled, Soft angled, S-shaped, Flat
    "eyebrow": (0.22, 0.14, 0.30, 0.10, 0.24),
    # Heavy upper, Heavy lower, Thin, Wide, Round, Full
    "lip": (0.12, 0.20, 0.22, 0.14, 0.10, 0.22),
    # Roman, Monroe, Flat, Hooked, Greek, Big, Small, Sean Penn, Wavy
    "nose": (0.15, 0.08, 0.14, 0.08, 0.14, 0.12, 0.17, 0.06, 0.06),
    # 1 = none; 2-13 = quadrant 1-4 x (mole, cut, birthmark), Table 3.3.9 order
    "special_mark": (0.70,) + tuple(0.30 * w / 4 for _q in range(4) for w in (0.60, 0.15, 0.25)),
}


def _mark_similar() -> dict[int, tuple[int, ...]]:
    """Special marks: the same kind in the mirrored quadrant (left/right confusion), the same quadrant
    with another kind, and "no mark" (a mark overlooked); "no mark" is similar to the commonest marks."""
    out: dict[int, tuple[int, ...]] = {1: (2, 5, 8, 11)}  # moles in any quadrant, the likeliest invented mark
    for code, (q, kind) in ((c, vocab.special_mark_parts(c)) for c in range(2, 14)):  # type: ignore[misc]
        mirror = {1: 2, 2: 1, 3: 4, 4: 3}[q]
        others = [vocab.special_mark_code(q, k) for k in vocab.MARK_KINDS if k != kind]
        out[code] = (vocab.special_mark_code(mirror, kind), *others, 1)
    return out


# Similar categories: the likely confusions, from the pictures of Tables 3.3.3-3.3.9 (symmetric-ish).
SIMILAR: dict[str, dict[int, tuple[int, ...]]] = {
    # 1 Oblong, 2 Rectangle, 3 Round, 4 Oval, 5 Square, 6 Diamond, 7 Inverted triangle, 8 Triangle
    "face_type": {1: (2, 4), 2: (1, 5), 3: (4, 5), 4: (1, 3, 6), 5: (2, 3, 8), 6: (4, 7), 7: (6, 4), 8: (5, 6)},
    "face_tone": {t: tuple(u for u in (t - 1, t + 1) if 1 <= u <= 6) for t in range(1, 7)},
    # 1 Deep set, 2 Monolid, 3 Hooded, 4 Protruding, 5 Upturned, 6 Downturned, 7 Close set, 8 Wide set
    "eye_shape": {1: (3, 7), 2: (3,), 3: (1, 2, 6), 4: (8, 5), 5: (4, 8), 6: (3, 1), 7: (1,), 8: (4, 5)},
    # 1 Round, 2 Hard angled, 3 Soft angled, 4 S-shaped, 5 Flat
    "eyebrow": {1: (3, 5), 2: (3, 4), 3: (1, 2), 4: (2, 3), 5: (1,)},
    # 1 Heavy upper, 2 Heavy lower, 3 Thin, 4 Wide, 5 Round, 6 Full
    "lip": {1: (6, 2), 2: (6, 1), 3: (4,), 4: (3, 6), 5: (6,), 6: (5, 1, 2)},
    # 1 Roman, 2 Monroe, 3 Flat, 4 Hooked, 5 Greek, 6 Big, 7 Small, 8 Sean Penn, 9 Wavy
    "nose": {1: (4, 5), 2: (7, 5), 3: (6, 7), 4: (1, 6), 5: (1, 2), 6: (3, 4), 7: (2, 3), 8: (9, 1), 9: (8,)},
    "special_mark": _mark_similar(),
}

_FP_SHIFT_PROBABILITY: dict[str, float] = {key: 0.25 for key in FACIAL_KEYS} | {"special_mark": 0.10}
_FP_PERCEIVED_AGE_SD = 3.0  # years
_FP_PERCEIVED_HEIGHT_SD = 2.0  # cm
MEAN_AGE_ANCHOR = 30.0  # years: where age estimates regress to
HEIGHT_MEAN = {0: 171.0, 1: 158.0}  # cm, by gender code
HEIGHT_SD = {0: 7.0, 1: 6.5}
VIEWS_PER_WITNESS = 15


@dataclass(frozen=True)
class ConditionParameters:
    accuracy: dict[str, float]
    unknown: dict[str, float]
    gender_error: float
    prototype_pull: float
    similar_error: float
    age_sd_intercept: float
    age_sd_slope: float
    age_regression: float
    age_gross_error: float
    age_heaping: float
    height_sd: float
    height_regression: float
    height_inches: float
    sure_if_right: float
    sure_if_wrong: float
    witness_skill_sd: float = 0.10
    witness_age_bias_sd: float = 2.0
    witness_height_bias_sd: float = 3.0
    witness_confidence_offset: float = 0.10
    # Calibration: P(facial answer wrong) = scale x (1 - min(accuracy x skill, 0.98)); 1 = as documented.
    categorical_error_scale: float = 1.0

    def p_right(self, key: str, skill: np.ndarray | float = 1.0) -> np.ndarray | float:
        """Chance that a witness of this skill names the perceived value of facial attribute ``key``."""
        p = np.minimum(self.accuracy[key] * skill, 0.98)
        if self.categorical_error_scale != 1.0:  # the branch keeps the first-principles draws bit-exact
            p = np.clip(1 - self.categorical_error_scale * (1 - p), 0.0, 1.0)
        return p


@dataclass(frozen=True)
class PerceptionParameters:
    """How faces read to lay witnesses, shared by every witness and condition (the population's part)."""

    shift_probability: dict[str, float]
    age_sd: float  # years, SD of the perceived-age offset
    height_sd: float  # cm, SD of the perceived-height offset


@dataclass(frozen=True)
class CalibrationKnobs:
    """The calibration's knobs for one condition, relative to the first-principles preset.

    ``categorical`` multiplies every categorical error probability of the condition (facial answers,
    after the witness's skill; gender); ``interval`` multiplies every age and height error magnitude
    (noise SDs, witness bias SDs, regression to the middle, gross-error rate). The viewed knobs also
    scale the population's perception (shift probabilities; perceived age/height offset SDs): the
    population is shared by both conditions, and the viewed case is the one closest to perception
    itself. Don't-know rates, confidences, rounding habits and the shapes of the errors are unchanged.

    ``perception`` (viewed knobs only; None = ``categorical``, as the first calibration had it) scales the
    facial shift probabilities on their own, each capped at 1: how often the expert's label is not what
    lay witnesses see. The query's top-10 is the one thesis figure that pins it (``simulator_calibration``).
    """

    categorical: float = 1.0
    interval: float = 1.0
    perception: float | None = None

    @property
    def shift_scale(self) -> float:
        return self.categorical if self.perception is None else self.perception


@dataclass(frozen=True)
class SimulatorParams:
    """One complete, named parameter set of the simulator (a preset)."""

    name: str
    perception: PerceptionParameters
    conditions: dict[str, ConditionParameters]
    knobs: dict[str, CalibrationKnobs]  # per condition, relative to first principles (1, 1 = unchanged)

    @staticmethod
    def first_principles() -> SimulatorParams:
        """Every value chosen from the literature before any measurement (the module docstring): harsh."""
        return FIRST_PRINCIPLES

    @staticmethod
    def calibrated() -> SimulatorParams:
        """First principles with the knobs fitted to the thesis's own figures (the default)."""
        return CALIBRATED

    @staticmethod
    def preset(name: str | SimulatorParams | None) -> SimulatorParams:
        """The preset called ``name`` (None = the default); a SimulatorParams passes through."""
        if isinstance(name, SimulatorParams):
            return name
        if name is None:
            return DEFAULT_PARAMS
        try:
            return PRESETS[name]
        except KeyError:
            raise ValueError(f"unknown simulator preset {name!r}; known: {', '.join(PRESETS)}") from None


_FP_VIEWED_ACCURACY = {"face_type": 0.65, "face_tone": 0.70, "eye_shape": 0.55, "eyebrow": 0.60, "lip": 0.55,
                       "nose": 0.50, "special_mark": 0.85}
_FP_CONDITIONS: dict[str, ConditionParameters] = {
    "viewed": ConditionParameters(
        accuracy=_FP_VIEWED_ACCURACY,
        unknown={"gender": 0.003, "age": 0.01, "height_cm": 0.08, "special_mark": 0.02}
        | {key: 0.04 for key in FACIAL_KEYS if key != "special_mark"},
        gender_error=0.005, prototype_pull=0.0, similar_error=0.7,
        age_sd_intercept=2.5, age_sd_slope=0.08, age_regression=0.10, age_gross_error=0.01, age_heaping=0.35,
        height_sd=5.0, height_regression=0.2, height_inches=0.5,
        sure_if_right=0.80, sure_if_wrong=0.45,
    ),
    "forensic": ConditionParameters(
        accuracy={key: value - 0.15 for key, value in _FP_VIEWED_ACCURACY.items()},
        unknown={"gender": 0.01, "age": 0.05, "height_cm": 0.15, "special_mark": 0.10}
        | {key: 0.15 for key in FACIAL_KEYS if key != "special_mark"},
        gender_error=0.02, prototype_pull=0.15, similar_error=0.7,
        age_sd_intercept=2.5 * 1.4, age_sd_slope=0.08 * 1.4, age_regression=0.20, age_gross_error=0.03,
        age_heaping=0.5, height_sd=7.0, height_regression=0.3, height_inches=0.5,
        sure_if_right=0.70, sure_if_wrong=0.40,
    ),
}
FIRST_PRINCIPLES = SimulatorParams(
    "first_principles",
    PerceptionParameters(_FP_SHIFT_PROBABILITY, _FP_PERCEIVED_AGE_SD, _FP_PERCEIVED_HEIGHT_SD),
    _FP_CONDITIONS,
    {condition: CalibrationKnobs() for condition in _FP_CONDITIONS},
)


def scaled_params(knobs: dict[str, CalibrationKnobs], name: str = "scaled") -> SimulatorParams:
    """The first-principles preset with ``knobs`` per condition applied (see ``CalibrationKnobs``)."""
    conditions = {}
    for condition, base in FIRST_PRINCIPLES.conditions.items():
        k = knobs.get(condition, CalibrationKnobs())
        c, i = k.categorical, k.interval
        if c <= 0 or i <= 0 or k.shift_scale <= 0:
            raise ValueError(f"calibration knobs must be positive, got {k}")
        conditions[condition] = replace(
            base, gender_error=min(c * base.gender_error, 0.5),
            categorical_error_scale=c * base.categorical_error_scale,
            age_sd_intercept=i * base.age_sd_intercept, age_sd_slope=i * base.age_sd_slope,
            age_regression=i * base.age_regression, age_gross_error=min(i * base.age_gross_error, 1.0),
            height_sd=i * base.height_sd, height_regression=i * base.height_regression,
            witness_age_bias_sd=i * base.witness_age_bias_sd, witness_height_bias_sd=i * base.witness_height_bias_sd)
    viewed = knobs.get("viewed", CalibrationKnobs())
    base_p = FIRST_PRINCIPLES.perception
    perception = PerceptionParameters(
        {key: min(viewed.shift_scale * p, 1.0) for key, p in base_p.shift_probability.items()},
        viewed.interval * base_p.age_sd, viewed.interval * base_p.height_sd)
    return SimulatorParams(name, perception, conditions,
                           {condition: knobs.get(condition, CalibrationKnobs()) for condition in conditions})


# CALIBRATED_KNOBS: see the module docstring ("Calibrated preset") for the run that produced them.
CALIBRATED_KNOBS: dict[str, CalibrationKnobs] = {
    "viewed": CalibrationKnobs(categorical=0.8, interval=0.302, perception=4.0),
    "forensic": CalibrationKnobs(categorical=0.58, interval=0.297),
}
CALIBRATED = scaled_params(CALIBRATED_KNOBS, "calibrated")
# The first calibration (three figures, no perception knob: the shift followed ``categorical``), kept to
# show what the query's top-10 changes: on it the expert's labels agree with what witnesses see.
CALIBRATED_V1_KNOBS: dict[str, CalibrationKnobs] = {
    "viewed": CalibrationKnobs(categorical=0.84, interval=0.302),
    "forensic": CalibrationKnobs(categorical=0.58, interval=0.297),
}
CALIBRATED_V1 = scaled_params(CALIBRATED_V1_KNOBS, "calibrated_v1")
PRESETS: dict[str, SimulatorParams] = {"calibrated": CALIBRATED, "calibrated_v1": CALIBRATED_V1,
                                       "first_principles": FIRST_PRINCIPLES}
DEFAULT_PRESET = "calibrated"
DEFAULT_PARAMS = PRESETS[DEFAULT_PRESET]
# The default preset's values under their old module-level names.
CONDITIONS: dict[str, ConditionParameters] = DEFAULT_PARAMS.conditions
SHIFT_PROBABILITY: dict[str, float] = DEFAULT_PARAMS.perception.shift_probability
PERCEIVED_AGE_SD = DEFAULT_PARAMS.perception.age_sd
PERCEIVED_HEIGHT_SD = DEFAULT_PARAMS.perception.height_sd


def _similar_table(key: str) -> tuple[np.ndarray, np.ndarray]:
    """(K+1, max) padded neighbour codes and (K+1,) neighbour counts, for vectorised sampling."""
    size = len(FACIAL_DISTRIBUTIONS[key])
    similar = SIMILAR[key]
    width = max(len(v) for v in similar.values())
    table = np.zeros((size + 1, width), dtype=np.int8)
    counts = np.zeros(size + 1, dtype=np.int64)
    for code, neighbours in similar.items():
        table[code, : len(neighbours)] = neighbours
        counts[code] = len(neighbours)
    return table, counts


def _pick_similar(rng: np.random.Generator, key: str, codes: np.ndarray) -> np.ndarray:
    table, counts = _similar_table(key)
    slot = np.floor(rng.random(len(codes)) * counts[codes]).astype(np.int64)
    return table[codes, slot]


def _pick_other(rng: np.random.Generator, size: int, codes: np.ndarray) -> np.ndarray:
    """A code uniformly among the other size-1 codes."""
    draw = rng.integers(1, size, len(codes))  # 1..size-1
    return np.where(draw >= codes, draw + 1, draw).astype(np.int8)


@dataclass(frozen=True, eq=False)
class Population:
    """Simulated person records (gallery encoding) plus the hidden perception the witnesses see."""

    gender: np.ndarray  # int8 0 = M, 1 = F
    age: np.ndarray  # int16 years
    height: np.ndarray  # float32 cm
    codes: np.ndarray  # (n, 7) int8, FACIAL_KEYS order, 0 = unknown
    perceived_codes: np.ndarray  # (n, 7) int8: what witnesses see
    perceived_age_offset: np.ndarray  # float32 years
    perceived_height_offset: np.ndarray  # float32 cm
    seed: int = 0
    params: SimulatorParams = DEFAULT_PARAMS  # the preset its views are simulated with

    def __len__(self) -> int:
        return len(self.gender)

    def subset(self, rows: np.ndarray) -> Population:
        """The persons at ``rows`` (e.g. to simulate views of only some of a large population)."""
        rows = np.asarray(rows)
        return Population(self.gender[rows], self.age[rows], self.height[rows], self.codes[rows],
                          self.perceived_codes[rows], self.perceived_age_offset[rows],
                          self.perceived_height_offset[rows], self.seed, self.params)

    def gallery(self, ids: np.ndarray | None = None) -> Gallery:
        n = len(self)
        return Gallery(np.arange(1, n + 1, dtype=np.int64) if ids is None else ids, self.gender, self.age,
                       self.height, self.codes)

    def records(self) -> list[dict[str, Any]]:
        """The expert records in vocabulary form (what ``POST /api/persons`` takes)."""
        return _rows(self.gender, self.age, self.height, self.codes)


@dataclass(frozen=True, eq=False)
class SimulatedViews:
    person: np.ndarray  # (v,) row of the described person in the population
    gender: np.ndarray
    age: np.ndarray
    height: np.ndarray
    codes: np.ndarray
    confidence: np.ndarray  # (v, 10) int8, ATTRIBUTE_KEYS order: 0 none, 1 sure, 2 unsure
    condition: str
    witness: np.ndarray
    correct: dict[str, np.ndarray] = field(default_factory=dict)  # per attribute: answer right (for tests)

    def __len__(self) -> int:
        return len(self.person)

    def descriptions(self) -> list[dict[str, Any]]:
        return _rows(self.gender, self.age, self.height, self.codes)

    def confidences(self) -> list[dict[str, str]]:
        return [{key: CONFIDENCE_LABELS[c] for key, c in zip(ATTRIBUTE_KEYS, row) if c} for row in self.confidence]

    def training_views(self) -> TrainingViews:
        return TrainingViews(self.person, self.gender, self.age, self.height, self.codes, self.confidence,
                             np.full(len(self), CONDITION_CODES[self.condition], dtype=np.int8), self.witness)


def _rows(gender, age, height, codes) -> list[dict[str, Any]]:
    rows = []
    for i in range(len(gender)):
        row: dict[str, Any] = {
            "gender": GENDER_LABELS[gender[i]] if gender[i] >= 0 else None,
            "age": int(age[i]) if age[i] >= 0 else None,
            "height_cm": round(float(height[i]), 2) if np.isfinite(height[i]) else None,
        }
        for j, key in enumerate(FACIAL_KEYS):
            row[key] = int(codes[i, j]) if codes[i, j] > 0 else None
        rows.append(row)
    return rows


def simulate_population(n: int, seed: int = 0, *, record_unknown: float = 0.0,
                        params: str | SimulatorParams | None = None) -> Population:
    """n person records with the marginals of the module docstring, and their hidden perception.

    ``params``: a preset name ("calibrated", the default, or "first_principles") or a SimulatorParams;
    the population keeps it, and every view of it is simulated with it.
    """
    params = SimulatorParams.preset(params)
    perception = params.perception
    rng = np.random.default_rng(np.random.SeedSequence([seed, 1]))
    gender = (rng.random(n) < 0.5).astype(np.int8)
    age = np.clip(np.round(15 + rng.gamma(2.0, 7.5, n)), 15, 70).astype(np.int16)
    mean = np.where(gender == 1, HEIGHT_MEAN[1], HEIGHT_MEAN[0])
    sd = np.where(gender == 1, HEIGHT_SD[1], HEIGHT_SD[0])
    height = np.round(np.clip(rng.normal(mean, sd), 140, 205), 1).astype(np.float32)
    codes = np.zeros((n, len(FACIAL_KEYS)), dtype=np.int8, order="F")
    perceived = np.zeros_like(codes)
    for j, key in enumerate(FACIAL_KEYS):
        p = np.asarray(FACIAL_DISTRIBUTIONS[key])
        codes[:, j] = rng.choice(len(p), size=n, p=p / p.sum()) + 1
        shifted = rng.random(n) < perception.shift_probability[key]
        perceived[:, j] = np.where(shifted, _pick_similar(rng, key, codes[:, j]), codes[:, j])
    age_offset = rng.normal(0, perception.age_sd, n).astype(np.float32)
    height_offset = rng.normal(0, perception.height_sd, n).astype(np.float32)
    if record_unknown > 0:
        blank = rng.random(codes.shape) < record_unknown
        codes[blank] = 0
    return Population(gender, age, height, codes, perceived, age_offset, height_offset, seed, params)


def _assign_witnesses(rng: np.random.Generator, n: int, per_person: int, witness_offset: int):
    """Views person-major; in each round every person is seen once, by witnesses of 15 distinct persons."""
    person = np.empty(n * per_person, dtype=np.int64)
    witness = np.empty(n * per_person, dtype=np.int64)
    next_witness = witness_offset
    per_round = -(-n // VIEWS_PER_WITNESS)
    for k in range(per_person):
        order = rng.permutation(n)
        person[k * n:(k + 1) * n] = order
        witness[k * n:(k + 1) * n] = next_witness + np.arange(n) // VIEWS_PER_WITNESS
        next_witness += per_round
    return person, witness, next_witness - witness_offset


def simulate_views(population: Population, per_person: int, condition: str, seed: int = 0,
                   witness_offset: int = 0) -> SimulatedViews:
    """``per_person`` views of every person under ``condition`` ("viewed" / "forensic").

    Different ``witness_offset`` (or seed) values give different witnesses: the evaluation draws its
    test views from witnesses who gave no training view. The parameters are the population's preset.
    """
    conditions = population.params.conditions
    if condition not in conditions:
        raise ValueError(f"condition must be one of {', '.join(conditions)}, got {condition!r}")
    params = conditions[condition]
    rng = np.random.default_rng(np.random.SeedSequence([seed, 2, witness_offset, CONDITION_CODES[condition]]))
    n = len(population)
    person, witness, n_witnesses = _assign_witnesses(rng, n, per_person, witness_offset)
    v = len(person)
    w_index = witness - witness_offset
    skill = np.clip(rng.normal(1.0, params.witness_skill_sd, n_witnesses), 0.7, 1.2)[w_index]
    age_bias = rng.normal(0, params.witness_age_bias_sd, n_witnesses)[w_index]
    height_bias = rng.normal(0, params.witness_height_bias_sd, n_witnesses)[w_index]
    conf_offset = rng.uniform(-params.witness_confidence_offset, params.witness_confidence_offset,
                              n_witnesses)[w_index]
    correct: dict[str, np.ndarray] = {}  # the answer matches the expert record
    hit: dict[str, np.ndarray] = {}  # the answer matches what the witness perceived (drives confidence)
    unknown: dict[str, np.ndarray] = {}

    # Gender.
    true_gender = population.gender[person]
    flip = rng.random(v) < params.gender_error
    gender = np.where(flip, 1 - true_gender, true_gender).astype(np.int8)
    unknown["gender"] = rng.random(v) < params.unknown["gender"]
    correct["gender"] = hit["gender"] = ~flip
    gender[unknown["gender"]] = -1

    # Age (eq.-free: the witness model of the docstring).
    perceived_age = population.age[person] + population.perceived_age_offset[person].astype(np.float64)
    sd = params.age_sd_intercept + params.age_sd_slope * perceived_age
    estimate = (perceived_age + age_bias + params.age_regression * (MEAN_AGE_ANCHOR - perceived_age)
                + rng.normal(0, 1, v) * sd)
    gross = rng.random(v) < params.age_gross_error
    estimate = np.where(gross, rng.uniform(15, 70, v), estimate)
    heap = rng.random(v) < params.age_heaping
    estimate = np.where(heap, np.round(estimate / 5) * 5, np.round(estimate))
    age = np.clip(estimate, vocab.AGE.minimum, vocab.AGE.maximum).astype(np.int16)
    correct["age"] = np.abs(age - population.age[person]) <= 5
    hit["age"] = np.abs(age - perceived_age) <= 5
    unknown["age"] = rng.random(v) < params.unknown["age"]
    age[unknown["age"]] = -1

    # Height.
    g = population.gender[person]
    mean = np.where(g == 1, HEIGHT_MEAN[1], HEIGHT_MEAN[0])
    perceived_height = population.height[person] + population.perceived_height_offset[person].astype(np.float64)
    estimate = (perceived_height + height_bias + params.height_regression * (mean - perceived_height)
                + rng.normal(0, params.height_sd, v))
    inches = rng.random(v) < params.height_inches
    estimate = np.where(inches, np.round(estimate / 2.54) * 2.54, np.round(estimate, 1))
    height = np.round(np.clip(estimate, vocab.HEIGHT.minimum, vocab.HEIGHT.maximum), 2).astype(np.float32)
    correct["height_cm"] = np.abs(height - population.height[person]) <= 5.0 + 1e-3
    hit["height_cm"] = np.abs(height - perceived_height) <= 5.0 + 1e-3
    unknown["height_cm"] = rng.random(v) < params.unknown["height_cm"]
    height[unknown["height_cm"]] = np.nan

    # Facial attributes.
    codes = np.zeros((v, len(FACIAL_KEYS)), dtype=np.int8, order="F")
    for j, key in enumerate(FACIAL_KEYS):
        size = len(FACIAL_DISTRIBUTIONS[key])
        target = population.perceived_codes[person, j]
        right = rng.random(v) < params.p_right(key, skill)
        if key == "face_tone":
            step = np.where(rng.random(v) < 0.8, 1, 2) * np.where(rng.random(v) < 0.5, -1, 1)
            wrong = target + step
            wrong = np.where((wrong < 1) | (wrong > size), target - step, wrong)
            wrong = np.clip(wrong, 1, size).astype(np.int8)
        else:
            similar = _pick_similar(rng, key, target)
            other = _pick_other(rng, size, target)
            wrong = np.where(rng.random(v) < params.similar_error, similar, other).astype(np.int8)
        if params.prototype_pull > 0:
            prototype = np.int8(int(np.argmax(FACIAL_DISTRIBUTIONS[key])) + 1)
            pulled = rng.random(v) < params.prototype_pull
            wrong = np.where(pulled, prototype, wrong)
        answer = np.where(right, target, wrong).astype(np.int8)
        correct[key] = answer == population.codes[person, j]
        hit[key] = answer == target
        unknown[key] = rng.random(v) < params.unknown[key]
        answer[unknown[key]] = 0
        codes[:, j] = answer

    # Confidence: correlated with correctness, shifted per witness.
    confidence = np.zeros((v, len(ATTRIBUTE_KEYS)), dtype=np.int8)
    for i, key in enumerate(ATTRIBUTE_KEYS):
        p_sure = np.where(hit[key], params.sure_if_right, params.sure_if_wrong) + conf_offset
        sure = rng.random(v) < p_sure
        confidence[:, i] = np.where(unknown[key], 0, np.where(sure, 1, 2))
    return SimulatedViews(person, gender, age, height, codes, confidence, condition, witness,
                          {key: value & ~unknown[key] for key, value in correct.items()})


@dataclass(frozen=True, eq=False)
class PerceptionPosterior:
    """What the simulator's own model infers about every person's hidden perception from training views."""

    codes: list[np.ndarray]  # per facial attribute, (n, K+1) posterior over the perceived code
    age_offset: tuple[np.ndarray, np.ndarray]  # posterior mean and variance of the perceived-age offset
    height_offset: tuple[np.ndarray, np.ndarray]


def _perceived_prior(key: str, perception: PerceptionParameters) -> np.ndarray:
    """Q(perceived | label) of the simulator, (K+1, K+1)."""
    size = len(FACIAL_DISTRIBUTIONS[key])
    q = np.zeros((size + 1, size + 1))
    shift = perception.shift_probability[key]
    for label in range(1, size + 1):
        q[label, label] = 1 - shift
        for other in SIMILAR[key][label]:
            q[label, other] += shift / len(SIMILAR[key][label])
    return q


def _age_noise(params: ConditionParameters, age: np.ndarray) -> np.ndarray:
    return ((params.age_sd_intercept + params.age_sd_slope * age) ** 2 + params.witness_age_bias_sd ** 2
            + params.age_heaping * 25 / 12 + 1 / 12)


def _height_noise(params: ConditionParameters) -> float:
    return params.height_sd ** 2 + params.witness_height_bias_sd ** 2 + params.height_inches * 2.54 ** 2 / 12


def perception_posterior(population: Population, training: SimulatedViews) -> PerceptionPosterior:
    """Posterior over each person's perceived values given its training views, under the true model."""
    params = population.params.conditions[training.condition]
    perception = population.params.perception
    n = len(population)
    p = training.person
    codes = []
    for j, key in enumerate(FACIAL_KEYS):
        table = _answer_table(key, params)
        log_w = np.log(np.maximum(_perceived_prior(key, perception)[population.codes[:, j]], 1e-300))
        a = training.codes[:, j].astype(np.int64)
        known = a > 0
        c = training.confidence[known, 3 + j]
        for v in range(1, table.shape[0]):
            hit = a[known] == v
            p_sure = np.where(hit, params.sure_if_right, params.sure_if_wrong)
            term = np.log(table[v, a[known]]) + np.where(c == 1, np.log(p_sure), np.log(1 - p_sure))
            log_w[:, v] += np.bincount(p[known], weights=term, minlength=n)
        log_w[:, 0] = -np.inf
        w = np.exp(log_w - log_w.max(axis=1, keepdims=True))
        codes.append(w / w.sum(axis=1, keepdims=True))
    offsets = []
    for key, prior_sd in (("age", perception.age_sd), ("height_cm", perception.height_sd)):
        if key == "age":
            known = training.age >= 0
            t = population.age[p[known]].astype(np.float64)
            rho, anchor, noise = params.age_regression, MEAN_AGE_ANCHOR, _age_noise(params, t)
            y = training.age[known].astype(np.float64)
        else:
            known = np.isfinite(training.height)
            t = population.height[p[known]].astype(np.float64)
            rho = params.height_regression
            anchor = np.where(population.gender[p[known]] == 1, HEIGHT_MEAN[1], HEIGHT_MEAN[0])
            noise = np.full(len(t), _height_noise(params))
            y = training.height[known].astype(np.float64)
        # y = (1 - rho)(t + offset) + rho anchor + e: conjugate Gaussian update of the offset.
        resid = y - (1 - rho) * t - rho * anchor
        precision = 1 / prior_sd ** 2 + np.bincount(p[known], weights=(1 - rho) ** 2 / noise, minlength=n)
        mean = np.bincount(p[known], weights=(1 - rho) * resid / noise, minlength=n) / precision
        offsets.append((mean, 1 / precision))
    return PerceptionPosterior(codes, offsets[0], offsets[1])


def oracle_log_likelihood(population: Population, views: SimulatedViews, i: int,
                          posterior: PerceptionPosterior | None = None) -> np.ndarray:
    """log P(view i | person) for every person under the simulator's own model.

    Without ``posterior`` it knows each person's hidden perceived values: a ceiling no method that sees
    only records and views can reach. With a ``perception_posterior`` of the training views it infers
    them as well as the true model can: the best a method can do with the same training data. Only the
    witness's identity is integrated out approximately (skill 1, biases as extra variance, rounding as
    uniform variance), so both are estimates, not exact bounds.
    """
    params = population.params.conditions[views.condition]
    n = len(population)
    ll = np.zeros(n)
    conf = views.confidence[i]

    def confidence_term(hit: np.ndarray, c: int) -> np.ndarray:
        p_sure = np.where(hit, params.sure_if_right, params.sure_if_wrong)
        return np.log(p_sure if c == 1 else 1 - p_sure) if c else 0.0

    g = int(views.gender[i])
    if g >= 0:
        hit = population.gender == g
        ll += np.where(hit, math.log(1 - params.gender_error), math.log(params.gender_error))
        ll += confidence_term(hit, int(conf[0]))
    if views.age[i] >= 0:
        a = float(views.age[i])
        offset, extra = ((population.perceived_age_offset.astype(np.float64), 0.0) if posterior is None
                         else posterior.age_offset)
        pa = population.age + offset
        mu = pa + params.age_regression * (MEAN_AGE_ANCHOR - pa)
        sd2 = _age_noise(params, pa) + (1 - params.age_regression) ** 2 * extra
        dens = np.exp(-0.5 * (a - mu) ** 2 / sd2) / np.sqrt(2 * math.pi * sd2)
        ll += np.log((1 - params.age_gross_error) * dens + params.age_gross_error / 55)
        ll += confidence_term(np.abs(a - pa) <= 5, int(conf[1]))
    if np.isfinite(views.height[i]):
        h = float(views.height[i])
        offset, extra = ((population.perceived_height_offset.astype(np.float64), 0.0) if posterior is None
                         else posterior.height_offset)
        ph = population.height + offset
        mean = np.where(population.gender == 1, HEIGHT_MEAN[1], HEIGHT_MEAN[0])
        mu = ph + params.height_regression * (mean - ph)
        sd2 = _height_noise(params) + (1 - params.height_regression) ** 2 * extra
        ll += -0.5 * (h - mu) ** 2 / sd2 - 0.5 * np.log(sd2)
        ll += confidence_term(np.abs(h - ph) <= 5 + 1e-3, int(conf[2]))
    for j, key in enumerate(FACIAL_KEYS):
        a = int(views.codes[i, j])
        if a <= 0:
            continue
        table = _answer_table(key, params)
        c = int(conf[3 + j])
        if posterior is None:
            perceived = population.perceived_codes[:, j]
            ll += np.log(table[perceived, a])
            ll += confidence_term(perceived == a, c)
        else:
            per_v = table[:, a] * np.exp(confidence_term(np.arange(table.shape[0]) == a, c))
            ll += np.log(np.maximum(posterior.codes[j] @ per_v, 1e-300))
    return ll


def _answer_table(key: str, params: ConditionParameters) -> np.ndarray:
    """P(answer | perceived value) of the simulator, (K+1, K+1), for witness skill 1."""
    size = len(FACIAL_DISTRIBUTIONS[key])
    acc = float(params.p_right(key))
    table = np.zeros((size + 1, size + 1))
    prototype = int(np.argmax(FACIAL_DISTRIBUTIONS[key])) + 1
    similar, counts = _similar_table(key)
    for v in range(1, size + 1):
        wrong = np.zeros(size + 1)
        if key == "face_tone":
            for step, p_step in ((1, 0.8), (2, 0.2)):
                for sign in (-1, 1):
                    u = v + sign * step
                    if not 1 <= u <= size:
                        u = v - sign * step
                    wrong[min(max(u, 1), size)] += p_step / 2
        else:
            for u in similar[v, : counts[v]]:
                wrong[u] += params.similar_error / counts[v]
            for u in range(1, size + 1):
                if u != v:
                    wrong[u] += (1 - params.similar_error) / (size - 1)
        if params.prototype_pull:
            wrong = (1 - params.prototype_pull) * wrong
            wrong[prototype] += params.prototype_pull
        table[v] = (1 - acc) * wrong
        table[v, v] += acc
    table[0] = 1.0 / size
    return np.maximum(table, 1e-12)
