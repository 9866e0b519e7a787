"""Top-k evaluation of the ranking methods on simulated witnesses (``python -m app evaluate``).

The thesis's protocol (sections 3.3.3.3-3.3.3.4), one experiment per condition: the learned methods
are fitted on that condition's training views, and every test view, from a witness who gave no
training view, is ranked alone (with ``fusion``, a person's test views also together). Reported:
cumulative top-1/10/20/30, false negatives, the share of the gallery kept, beside the thesis's own
figures and the ``oracle`` ceiling. Definitions and sources: docs/evaluation.md.
"""

from __future__ import annotations

import json
import time
from collections.abc import Sequence
from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np

from app.evaluation import witnesses
from app.evaluation.oracle import OracleMethod
from app.search.gallery import EncodedDescription, Gallery, TrainingViews
from app.search.methods import QueryMethod, RoughSetMethod, WitnessModel
from app.search.methods.base import Method, Ranking

TOP_K = (1, 10, 20, 30)
TEST_WITNESS_OFFSET = 1_000_000  # test witnesses are never training witnesses


def _method_factories() -> dict[str, Any]:
    return {
        "query": lambda: QueryMethod(use_confidence=False),
        "query_trusted": lambda: QueryMethod(use_confidence=True, name="query_trusted"),
        # A range said by the witness as the filter's window itself (the default widens it by +-5 too).
        "query_range_only": lambda: QueryMethod(use_confidence=False, widen_ranges=False, name="query_range_only"),
        "roughset": RoughSetMethod,
        "witness_model": WitnessModel,
        "witness_model_dirichlet": lambda: WitnessModel(perception="dirichlet", name="witness_model_dirichlet"),
        "witness_model_none": lambda: WitnessModel(perception="none", name="witness_model_none"),
        "oracle": None,
        "oracle_views": None,
    }


EVALUATION_METHODS: tuple[str, ...] = tuple(_method_factories())
DEFAULT_METHODS: tuple[str, ...] = ("query", "query_trusted", "roughset", "witness_model", "oracle_views", "oracle")

# What the thesis reports (percentages), with where it says it; None = not reported.
THESIS_REFERENCE: list[dict[str, Any]] = [
    {"method": "query", "condition": "viewed", "top1": None, "top10": 55.2, "top20": 81.7, "top30": 97.7,
     "fn": 2.33, "source": "conclusion 3.5 (top 10/20/30 = 55.2/26.5/16 per band, summed here); FN: results text "
     "(conclusion: 2.3); 240 persons, 5 views"},
    {"method": "query", "condition": "forensic", "top1": None, "top10": 42.0, "top20": 76.8, "top30": 96.3,
     "fn": 8.42, "source": "conclusion 3.5 (42/34.8/19.5 per band, summed here); FN 8.42 in the results text but "
     "3.8 in the conclusion"},
    {"method": "query+refinements", "condition": "viewed", "top1": None, "top10": 61.6, "top20": None, "top30": None,
     "fn": 1.42, "source": "conclusion (top 10); FN 1.42 text / 1.4 conclusion"},
    {"method": "query+refinements", "condition": "forensic", "top1": None, "top10": 56.2, "top20": None,
     "top30": None, "fn": 4.25, "source": "conclusion (top 10); FN 4.25 text but 2.2 conclusion"},
    {"method": "roughset", "condition": "viewed", "top1": 60.32, "top10": 92.29, "top20": None, "top30": None,
     "fn": None, "source": "results text (443 of 480 test views; the setup says 300 persons / 600 test views); "
     "conclusion says 92.67"},
    {"method": "roughset", "condition": "forensic", "top1": 47.28, "top10": 89.36, "top20": None, "top30": None,
     "fn": None, "source": "results text (92.29 - 2.92); conclusion says 73.83"},
]
THESIS_INCONSISTENCIES: tuple[str, ...] = (
    "Query top-30 (cumulative) viewed: 97.7 from the conclusion's bands, 98.58 in section 3.4, 98.6 in 3.4.1.",
    "Query top-30 forensic: 96.3 from the bands, 95.75 in section 3.4, 97.8 in 3.4.1.",
    "Query FN forensic: 8.42 (results) vs 3.8 (conclusion); refined: 4.25 vs 2.2.",
    "Rough set top-10: 92.29 / 89.36 (results) vs 92.67 / 73.83 (conclusion); 480 test views vs the 600 "
    "(300 x 2) of the set-up.",
    "The query worked example: 3/7 is 42.86 %, printed as 23.34 %.",
)


@dataclass
class MethodResult:
    method: str
    condition: str
    fused: bool
    queries: int
    top: dict[int, float]  # k -> share of queries with the true person within the first k
    false_negatives: float
    kept: float  # mean share of the gallery in the candidate set
    fit_seconds: float
    rank_ms: float  # mean wall time per ranking


@dataclass
class EvaluationResult:
    persons: int
    train_views: int
    test_views: int
    seed: int
    simulator: str = witnesses.DEFAULT_PRESET  # the simulator preset the views come from
    results: list[MethodResult] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)

    def to_dict(self) -> dict[str, Any]:
        out = asdict(self)
        for row in out["results"]:
            row["top"] = {f"top{k}": v for k, v in row["top"].items()}
        out["thesis_reference"] = THESIS_REFERENCE
        out["thesis_inconsistencies"] = list(THESIS_INCONSISTENCIES)
        params = witnesses.PRESETS.get(self.simulator)
        out["simulator"] = {"preset": self.simulator} if params is None else {
            "preset": params.name, "knobs": {c: asdict(k) for c, k in params.knobs.items()},
            "parameters": {c: asdict(p) for c, p in params.conditions.items()},
            "perception": asdict(params.perception)}
        return out

    def to_json(self) -> dict[str, Any]:
        """The result as plain JSON types (``json.dumps`` it): results, thesis reference, simulator parameters."""
        return json.loads(json.dumps(self.to_dict()))

    def format_table(self) -> str:
        head = (f"{'method':<26}{'condition':<10}{'n':>5}{'top-1':>8}{'top-10':>8}{'top-20':>8}{'top-30':>8}"
                f"{'FN':>7}{'kept':>7}{'fit s':>7}{'ms/q':>7}")
        lines = [f"Simulated gallery ({self.simulator} simulator): {self.persons} persons, {self.train_views} "
                 f"training + {self.test_views} test views per person and condition, seed {self.seed} "
                 f"(percentages, cumulative top-k)", head,
                 "-" * len(head)]
        for fused in (False, True):
            rows = [r for r in self.results if r.fused == fused]
            if not rows:
                continue
            if fused:
                lines.append(f"-- the {self.test_views} test views of each person fused as several witnesses --")
            for r in sorted(rows, key=lambda r: (r.condition != "viewed", r.method)):
                lines.append(f"{r.method:<26}{r.condition:<10}{r.queries:>5}"
                             + "".join(f"{100 * r.top[k]:>8.2f}" for k in TOP_K)
                             + f"{100 * r.false_negatives:>7.2f}{r.kept:>7.3f}{r.fit_seconds:>7.2f}{r.rank_ms:>7.1f}")
        lines.append("-- thesis (reported on its own data; top-20/30 made cumulative) --")
        for ref in THESIS_REFERENCE:
            cells = "".join(f"{ref[f'top{k}']:>8.2f}" if ref[f"top{k}"] is not None else f"{'-':>8}" for k in TOP_K)
            fn = f"{ref['fn']:>7.2f}" if ref["fn"] is not None else f"{'-':>7}"
            lines.append(f"{'thesis ' + ref['method']:<26}{ref['condition']:<10}{'':>5}{cells}{fn}")
        lines.append("Sources and inconsistencies of the thesis figures:")
        lines += [f"  {ref['method']} / {ref['condition']}: {ref['source']}" for ref in THESIS_REFERENCE]
        lines += [f"  {text}" for text in THESIS_INCONSISTENCIES]
        lines += [f"Note: {note}" for note in self.notes]
        return "\n".join(lines)


def _score(rankings: list[tuple[Ranking, int]], n: int) -> tuple[dict[int, float], float, float]:
    top = {k: 0 for k in TOP_K}
    fn = 0
    kept = 0.0
    for ranking, truth in rankings:
        position = ranking.rank_of(truth)
        for k in TOP_K:
            top[k] += position is not None and position <= k
        if not ranking.is_candidate(truth):
            fn += 1
        kept += 1.0 if ranking.candidates is None else len(ranking.candidates) / n
    q = max(len(rankings), 1)
    return {k: v / q for k, v in top.items()}, fn / q, kept / q


def run_evaluation(persons: int = 300, train_views: int = 5, test_views: int = 2, seed: int = 2024,
                   methods: Sequence[str | Method] | None = None, conditions: Sequence[str] = ("viewed", "forensic"),
                   fusion: bool = True, limit: int = 30,
                   simulator: str | witnesses.SimulatorParams = witnesses.DEFAULT_PRESET,
                   answers: str = "exact") -> EvaluationResult:
    """Simulate, fit every method per condition, rank every test view (docs/evaluation.md).

    ``methods``: names from ``EVALUATION_METHODS`` or (unfitted) Method instances; default
    ``DEFAULT_METHODS``. ``simulator``: the simulator preset, "calibrated" (default) or
    "first_principles" (``witnesses.PRESETS``). Deterministic for a given seed and preset.
    ``answers``: "exact" (the test witnesses say a number), or "bands" (they pick the Table 3.3.2 band of
    the age and height they would have said, as in the console: a range as said).
    """
    if answers not in ANSWER_FORMS:
        raise ValueError(f"answers must be one of {', '.join(ANSWER_FORMS)}, got {answers!r}")
    if persons < 2 or train_views < 0 or test_views < 1:
        raise ValueError("need persons >= 2, train_views >= 0 and test_views >= 1")
    params = witnesses.SimulatorParams.preset(simulator)  # ValueError naming the presets
    factories = _method_factories()
    wanted = list(methods) if methods is not None else list(DEFAULT_METHODS)
    for m in wanted:
        if isinstance(m, str) and m not in factories:
            raise ValueError(f"unknown method {m!r}; known: {', '.join(factories)}")
    population = witnesses.simulate_population(persons, seed, params=params)
    gallery = population.gallery()
    result = EvaluationResult(persons, train_views, test_views, seed, params.name)
    for condition in conditions:
        train = witnesses.simulate_views(population, train_views, condition, seed=seed + 1, witness_offset=0)
        test = witnesses.simulate_views(population, test_views, condition, seed=seed + 2,
                                        witness_offset=TEST_WITNESS_OFFSET)
        views = train.training_views()
        test_encoded = test.training_views()
        descriptions = [test_encoded.description(i) for i in range(len(test))]
        if answers == "bands":
            descriptions = [as_band_picks(d) for d in descriptions]
        order = np.argsort(test.person, kind="stable")
        groups = np.split(order, np.cumsum(np.bincount(test.person, minlength=persons))[:-1])
        for m in wanted:
            if m in ("oracle", "oracle_views"):
                oracle = OracleMethod(population, test, train if m == "oracle_views" else None)
                _evaluate(result, oracle.name, condition, gallery, None, descriptions, test, groups, fusion, limit,
                          0.0, oracle)
                continue
            method = factories[m]() if isinstance(m, str) else m
            start = time.perf_counter()
            method.fit(gallery, views)
            fit_seconds = time.perf_counter() - start
            _evaluate(result, method.name, condition, gallery, method, descriptions, test, groups, fusion, limit,
                      fit_seconds, None)
    if any(r.method == "oracle" for r in result.results):
        result.notes.append("oracle = the simulator's likelihood knowing every person's hidden perceived values "
                            "(witness identity integrated approximately): a ceiling no method can reach.")
    if any(r.method == "oracle_views" for r in result.results):
        result.notes.append("oracle_views = the simulator's likelihood with the perceived values inferred from the "
                            "same training views under the true model: about the best any method can do here.")
    return result


ANSWER_FORMS = ("exact", "bands")


def as_band_picks(d: EncodedDescription) -> EncodedDescription:
    """The description with its age and height said as the Table 3.3.2 band each falls in (the band's
    range, ``vocabulary.band_range``), as a witness picking bands in the console says them."""
    from dataclasses import replace

    from app import vocabulary as vocab

    changes: dict[str, Any] = {}
    ranges = dict(d.ranges)
    if d.known("age"):
        said = vocab.band_range("age", vocab.AGE_BANDS[vocab.age_band(d.age)])
        ranges["age"] = said
        changes.update(age_low=float(said["from"]), age_high=float(said["to"]),
                       age=int((said["from"] + said["to"]) // 2))
    if d.known("height_cm"):
        said = vocab.band_range("height_cm", vocab.HEIGHT_BANDS[vocab.height_band(d.height)])
        ranges["height_cm"] = said
        changes.update(height_low=float(said["from"]), height_high=float(said["to"]),
                       height=(said["from"] + said["to"]) / 2)
    return replace(d, ranges=ranges, **changes)


def _evaluate(result: EvaluationResult, name: str, condition: str, gallery: Gallery, method: Method | None,
              descriptions: list[EncodedDescription], test: witnesses.SimulatedViews, groups: list[np.ndarray],
              fusion: bool, limit: int, fit_seconds: float, oracle: OracleMethod | None) -> None:
    for fused in ((False, True) if fusion else (False,)):
        rankings = []
        start = time.perf_counter()
        if not fused:
            for i, d in enumerate(descriptions):
                ranking = (oracle.rank_views([i], limit) if oracle
                           else method.rank(gallery, [d], limit=limit))  # type: ignore[union-attr]
                rankings.append((ranking, int(test.person[i])))
        else:
            for person, rows in enumerate(groups):
                if len(rows) < 2:
                    continue
                ranking = (oracle.rank_views(rows.tolist(), limit) if oracle
                           else method.rank(gallery, [descriptions[i] for i in rows], limit=limit))  # type: ignore[union-attr]
                rankings.append((ranking, person))
        if not rankings:
            continue
        elapsed = (time.perf_counter() - start) / len(rankings) * 1000
        top, fn, kept = _score(rankings, len(gallery))
        result.results.append(MethodResult(name, condition, fused, len(rankings), top, fn, kept, fit_seconds, elapsed))


SPREAD_SEEDS: tuple[int, ...] = (2024, 3024, 4024)  # the evaluation seed and two more, none a calibration seed


@dataclass
class SeedSpread:
    """The same evaluation on several seeds: mean, sample SD and range of each figure (percent)."""

    seeds: list[int]
    results: list[EvaluationResult]

    def rows(self, fused: bool = False) -> list[dict[str, Any]]:
        """Per (method, condition): {"method", "condition", "top1": (mean, sd, min, max), "top10": ..., "fn": ...}."""
        groups: dict[tuple[str, str], list[MethodResult]] = {}
        for result in self.results:
            for r in result.results:
                if r.fused == fused:
                    groups.setdefault((r.method, r.condition), []).append(r)
        out = []
        for (method, condition), rs in groups.items():
            row: dict[str, Any] = {"method": method, "condition": condition, "seeds": len(rs)}
            for name, values in (("top1", [r.top[1] for r in rs]), ("top10", [r.top[10] for r in rs]),
                                 ("fn", [r.false_negatives for r in rs])):
                v = 100 * np.asarray(values)
                row[name] = (float(v.mean()), float(v.std(ddof=1)) if len(v) > 1 else 0.0, float(v.min()),
                             float(v.max()))
            out.append(row)
        return sorted(out, key=lambda row: (row["condition"] != "viewed", row["method"]))

    def format_table(self, fused: bool = False) -> str:
        first = self.results[0]
        lines = [f"{first.simulator} simulator, {first.persons} persons, {first.train_views} + {first.test_views} "
                 f"views, seeds {', '.join(map(str, self.seeds))}{' (test views fused)' if fused else ''}: "
                 "mean +- SD [min, max], percent",
                 f"{'method':<16}{'condition':<10}{'top-1':>26}{'top-10':>26}{'FN':>26}"]

        def cell(t: tuple[float, float, float, float]) -> str:
            return f"{t[0]:6.2f} +-{t[1]:5.2f} [{t[2]:6.2f},{t[3]:6.2f}]"

        for row in self.rows(fused):
            lines.append(f"{row['method']:<16}{row['condition']:<10}{cell(row['top1']):>26}{cell(row['top10']):>26}"
                         f"{cell(row['fn']):>26}")
        return "\n".join(lines)


def run_evaluation_seeds(seeds: Sequence[int] = SPREAD_SEEDS, **options: Any) -> SeedSpread:
    """``run_evaluation(seed=s, **options)`` for every seed, to tell a met target from noise."""
    return SeedSpread(list(seeds), [run_evaluation(seed=seed, **options) for seed in seeds])


def training_views_for(population: witnesses.Population, per_person: int, condition: str,
                       seed: int) -> TrainingViews:
    """Convenience for tests and benchmarks: simulated training views in gallery encoding."""
    return witnesses.simulate_views(population, per_person, condition, seed=seed).training_views()
