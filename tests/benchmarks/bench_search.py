"""Search at scale: latency and memory of ``query`` and ``witness_model`` on 1,000,000 simulated persons,
against a straightforward row-by-row pure-Python implementation of the same methods in the same run.

Data (seeded, app.evaluation.witnesses): a gallery of P persons (default 1,000,000); training views (viewed
condition, 5 per person) for a random 1 % of them (10,000 persons, 50,000 views), so the witness
model's per-person part is exercised; Q test descriptions from other witnesses, half of them of
persons with training views. Fusion: F queries of two witnesses each.

Measured:
- p50 / p95 wall time of ``rank(limit=30)`` per method, in-process, explanations included.
- memory: tracemalloc (numpy reports its buffers to it) of the gallery alone, of each method's state
  after fitting and a first search (the witness model's per-gallery caches), and the peak of one
  search; plus the process RSS.
- baseline: the same method written row by row in pure Python (records as tuples; per row the
  filters and Hamming score of eqs. 3.1-3.8, or the witness model's per-attribute likelihood from the
  fitted parameters), timed on the first B rows (default 20,000) and scaled per row to P; the fast
  method is also timed on those B rows. The two must agree: the script checks the top-30 of every
  baseline query (identical lists for ``query``; for ``witness_model`` the same top-1 and the scores
  within 1e-3 in log-likelihood except for the fast path's 0.1 cm height grid, reported as a max).

Goals (brief): p95 <= 50 ms for query and witness_model at 1,000,000 persons; gallery + method state
<= 500 MB. Run: python tests/benchmarks/bench_search.py [--persons 1000000] [--baseline-rows 20000]
"""

from __future__ import annotations

import argparse
import math
import sys
import time
import tracemalloc
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))

from app import vocabulary  # noqa: E402
from app.evaluation import witnesses  # noqa: E402
from app.search.gallery import CATEGORICAL_KEYS, FACIAL_KEYS, Gallery  # noqa: E402
from app.search.methods import QueryMethod, WitnessModel  # noqa: E402
from app.search.methods.query import AGE_INTERVAL, AGE_WINDOW, HEIGHT_INTERVAL, HEIGHT_WINDOW  # noqa: E402

LIMIT = 30


def rss_mb() -> float:
    with open("/proc/self/status") as status:
        for line in status:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024
    return float("nan")


def trained_views(population, with_views: int, rng: np.random.Generator, seed: int):  # noqa: ANN001, ANN201
    """``with_views`` persons of ``population`` drawn with ``rng``, and 5 viewed training views of each (their
    person numbers those of the whole population)."""
    persons = len(population)
    trained = np.sort(rng.choice(persons, size=min(with_views, persons), replace=False))
    views = witnesses.simulate_views(population.subset(trained), 5, "viewed", seed=seed + 1).training_views()
    return trained, type(views)(trained[views.person], views.gender, views.age, views.height, views.codes,
                                views.confidence, views.condition, views.witness)


def build(persons: int, with_views: int, queries: int, fused: int, seed: int):
    population = witnesses.simulate_population(persons, seed)
    rng = np.random.default_rng(seed)
    trained, views = trained_views(population, with_views, rng, seed)
    # Test persons: half with training views, half without.
    half = queries // 2
    test_rows = np.concatenate([rng.choice(trained, half), rng.choice(persons, queries - half)])
    test = witnesses.simulate_views(population.subset(test_rows), 2, "viewed", seed=seed + 2, witness_offset=10**7)
    encoded = test.training_views()
    first = [encoded.description(i) for i in range(len(test)) if i < len(test_rows)]  # round 1: one per person
    second = [encoded.description(i) for i in range(len(test_rows), 2 * len(test_rows))]
    singles = first
    pairs = [[first[i], second[int(np.flatnonzero(test.person[len(test_rows):] == test.person[i])[0])]]
             for i in range(min(fused, len(first)))]
    gallery = population.gallery()
    return gallery, views, singles, pairs


def time_ranks(method, gallery, batches, cpu: list | None = None) -> list[float]:
    """Wall ms per search; ``cpu`` collects the process CPU ms too (the machine is shared: wall time
    includes waiting for a core, CPU time is what one free core would take)."""
    times = []
    for descriptions in batches:
        start, start_cpu = time.perf_counter(), time.process_time()
        method.rank(gallery, descriptions, limit=LIMIT)
        times.append((time.perf_counter() - start) * 1000)
        if cpu is not None:
            cpu.append((time.process_time() - start_cpu) * 1000)
    return times


# ---------------------------------------------------------------------------------------------------
# Baselines: the same methods, row by row, pure Python


def as_rows(gallery: Gallery) -> list[tuple]:
    return [(int(g), int(a), float(h), tuple(int(c) for c in codes))
            for g, a, h, codes in zip(gallery.gender, gallery.age, gallery.height, gallery.codes)]


def baseline_query(rows: list[tuple], d) -> list[int]:
    dg, da, dh = d.gender, d.age, d.height
    dcodes = [int(c) for c in d.codes]
    out = []
    for i, (g, age, h, codes) in enumerate(rows):
        if dg >= 0 and g >= 0 and g != dg:
            continue
        if da >= 0 and age >= 0 and abs(age - da) > AGE_WINDOW:
            continue
        if dh == dh and h == h and abs(h - dh) > HEIGHT_WINDOW + 1e-3:
            continue
        agree = compared = 0
        for a, r in zip(dcodes, codes):
            if a and r:
                compared += 1
                agree += a == r
        score = agree / compared if compared else 0.0
        approx = (abs(age - da) / AGE_INTERVAL if da >= 0 and age >= 0 else 1.0)
        approx += abs(h - dh) / HEIGHT_INTERVAL if dh == dh and h == h else 1.0
        out.append((-score, approx, i))
    out.sort()
    return [i for _s, _a, i in out[:LIMIT]]


class BaselineWitnessModel:
    """Pure-Python scoring with the fitted model's parameters, one person and one attribute at a time."""

    def __init__(self, model: WitnessModel, gallery: Gallery):
        self.model = model
        self.rows = as_rows(gallery)
        cache = model._cache(gallery)
        self.slot_of_row = {int(r): int(s) for s, r in enumerate(cache.personal_rows) if r >= 0}
        self.Q = [m.Q.tolist() for m in model._coded]
        self.T = [m.T.tolist() for m in model._coded]
        self.W = [m.weights.tolist() for m in model._coded]
        self.interval = {}
        for key, m in (("age", model._age), ("height_cm", model._height)):
            self.interval[key] = (m.mu.tolist(), m.within.tolist(), m.factor2.tolist(), m.eps.tolist(), m.tau2,
                                  m.span, m.delta.tolist(), m.delta_var.tolist())
        self.gallery = gallery

    def _interval(self, key, given, t, slot):
        mu, within, f2, eps, tau2, span, delta, delta_var = self.interval[key]
        b = vocabulary.age_band(t) if key == "age" else vocabulary.height_band(t)
        shift = delta[slot] if slot is not None else 0.0
        var_p = delta_var[slot] if slot is not None else tau2
        value, c, s = given[0]
        var = within[c][b] * f2[c][s] + var_p
        z = value - (t + mu[c][b] + shift)
        return math.log((1 - eps[c]) * math.exp(-0.5 * z * z / var) / math.sqrt(2 * math.pi * var) + eps[c] / span)

    def scores(self, d) -> list[float]:
        answers = self.model._answers([d])
        cache = self.model._cache(self.gallery)
        backgrounds = {key: self.model._term(key, given, cache)[1] for key, given in answers.items()}
        out = []
        for i, (g, age, h, codes) in enumerate(self.rows):
            slot = self.slot_of_row.get(i)
            record = {"gender": g + 1 if g >= 0 else 0, "age": age, "height_cm": h}
            record.update(zip(FACIAL_KEYS, codes))
            ll = 0.0
            for key, given in answers.items():
                if key in ("age", "height_cm"):
                    t = record[key]
                    known = t >= 0 if key == "age" else t == t
                    ll += self._interval(key, given, float(t), slot) if known else backgrounds[key]
                    continue
                k = CATEGORICAL_KEYS.index(key)
                r = record[key]
                if r == 0:
                    ll += backgrounds[key]
                    continue
                T = self.T[k]
                prior = self.W[k][slot] if slot is not None else self.Q[k][r]
                p = 0.0
                for v in range(1, len(prior)):
                    term = prior[v]
                    for a, c, s in given:
                        term *= T[c][s][v][int(a)]
                    p += term
                ll += math.log(max(p, 1e-300))
            out.append(ll)
        return out

    def rank(self, d) -> tuple[list[int], list[float]]:
        scores = self.scores(d)
        order = sorted(range(len(scores)), key=lambda i: (-scores[i], i))[:LIMIT]
        return order, scores


# ---------------------------------------------------------------------------------------------------


def run(persons: int = 1_000_000, baseline_rows: int = 20_000, queries: int = 100, fused: int = 30,
        baseline_queries: int = 5, with_views: int | None = None, seed: int = 2026, verbose: bool = True) -> dict:
    say = print if verbose else (lambda *a, **k: None)
    with_views = with_views if with_views is not None else max(persons // 100, 10)
    rss0 = rss_mb()
    load = open("/proc/loadavg").read().split()[0]
    say(f"load average at start: {load} on {len(__import__('os').sched_getaffinity(0))} cores")
    tracemalloc.start()
    start = time.perf_counter()
    gallery, views, singles, pairs = build(persons, with_views, queries, fused, seed)
    build_s = time.perf_counter() - start
    mem_gallery = tracemalloc.get_traced_memory()[0] / 1e6
    say(f"gallery: {persons:,} persons, {gallery.nbytes / 1e6:.1f} MB of columns (tracemalloc with views and "
        f"test data: {mem_gallery:.1f} MB); {len(views):,} training views of {with_views:,} persons; built in "
        f"{build_s:.1f} s")
    methods = {"query": QueryMethod(use_confidence=False), "witness_model": WitnessModel()}
    figures: dict = {"persons": persons, "gallery_mb": gallery.nbytes / 1e6, "methods": {}}
    state_total = 0.0
    for name, method in methods.items():
        before = tracemalloc.get_traced_memory()[0]
        start = time.perf_counter()
        method.fit(gallery, views)
        fit_s = time.perf_counter() - start
        method.rank(gallery, singles[:1], limit=LIMIT)  # builds the per-gallery caches
        state = (tracemalloc.get_traced_memory()[0] - before) / 1e6
        tracemalloc.reset_peak()
        base = tracemalloc.get_traced_memory()[0]
        method.rank(gallery, singles[1:2], limit=LIMIT)
        peak = (tracemalloc.get_traced_memory()[1] - base) / 1e6
        state_total += state
        figures["methods"][name] = {"fit_s": fit_s, "state_mb": state, "search_peak_mb": peak}
    tracemalloc.stop()
    total_mb = mem_gallery + state_total + max(m["search_peak_mb"] for m in figures["methods"].values())
    figures["total_mb"] = total_mb
    figures["rss_mb"] = rss_mb() - rss0
    say(f"memory: gallery + views {mem_gallery:.1f} MB, method state "
        + ", ".join(f"{k} {v['state_mb']:.1f} MB (search peak {v['search_peak_mb']:.1f} MB)"
                    for k, v in figures["methods"].items())
        + f"; total {total_mb:.1f} MB (goal <= 500); process RSS grew {figures['rss_mb']:.0f} MB")

    sub = gallery.subset(np.arange(min(baseline_rows, persons)))
    rows = as_rows(sub)
    in_sub = [d for d in singles]  # descriptions of anyone: only timing and agreement are compared
    for name, method in methods.items():
        cpu: list[float] = []
        t1 = time_ranks(method, gallery, [[d] for d in singles], cpu)
        t2 = time_ranks(method, gallery, pairs)
        t_sub = time_ranks(method, sub, [[d] for d in in_sub[:baseline_queries]])
        entry = figures["methods"][name]
        entry.update(p50_ms=float(np.percentile(t1, 50)), p95_ms=float(np.percentile(t1, 95)),
                     cpu_p50_ms=float(np.percentile(cpu, 50)), cpu_p95_ms=float(np.percentile(cpu, 95)),
                     fused_p50_ms=float(np.percentile(t2, 50)) if t2 else None,
                     fused_p95_ms=float(np.percentile(t2, 95)) if t2 else None,
                     subset_ms=float(np.median(t_sub)))
        # Baseline on the subset.
        agree, worst = 0, 0.0
        times = []
        if name == "query":
            for d in in_sub[:baseline_queries]:
                start = time.perf_counter()
                expected = baseline_query(rows, d)
                times.append(time.perf_counter() - start)
                agree += expected == method.rank(sub, [d], limit=LIMIT).indices.tolist()
        else:
            baseline = BaselineWitnessModel(method, sub)
            for d in in_sub[:baseline_queries]:
                start = time.perf_counter()
                order, scores = baseline.rank(d)
                times.append(time.perf_counter() - start)
                fast = method.rank(sub, [d], limit=LIMIT)
                agree += fast.indices[0] == order[0]
                fast_ll = fast.stats["log_normaliser"] + np.log(fast.scores)
                worst = max(worst, float(np.max(np.abs(fast_ll - np.array(scores)[fast.indices]))))
        base_ms = float(np.median(times)) * 1000
        entry.update(baseline_subset_ms=base_ms, baseline_scaled_ms=base_ms * persons / len(sub),
                     baseline_agreement=f"{agree}/{len(times)}", max_loglik_difference=worst)
        say(f"{name:>14}: p50 {entry['p50_ms']:.1f} ms, p95 {entry['p95_ms']:.1f} ms at {persons:,} persons "
            f"(goal p95 <= 50; CPU time p50 {entry['cpu_p50_ms']:.1f} / p95 {entry['cpu_p95_ms']:.1f} ms); two witnesses p50 {entry['fused_p50_ms']:.1f} / p95 {entry['fused_p95_ms']:.1f} ms; "
            f"fit {entry['fit_s']:.2f} s")
        say(f"{'':>14}  baseline row-by-row: {base_ms:.0f} ms on {len(sub):,} rows -> "
            f"{entry['baseline_scaled_ms'] / 1000:.1f} s scaled to {persons:,}; fast on the same rows "
            f"{entry['subset_ms']:.2f} ms: x{base_ms / entry['subset_ms']:.0f} faster on the subset, "
            f"x{entry['baseline_scaled_ms'] / entry['p50_ms']:.0f} at full size; agreement {agree}/{len(times)}"
            + (f", max |log-lik difference| {worst:.2g} (0.1 cm height grid)" if name == "witness_model" else ""))
    return figures


def test_bench_search_small():
    figures = run(persons=20_000, baseline_rows=1_000, queries=6, fused=2, baseline_queries=2, verbose=False)
    for name, entry in figures["methods"].items():
        assert all(math.isfinite(entry[k]) and entry[k] > 0 for k in ("p50_ms", "p95_ms", "baseline_subset_ms"))
        done, total = map(int, entry["baseline_agreement"].split("/"))
        assert done == total, name  # the fast method agrees with the row-by-row one
    assert figures["methods"]["witness_model"]["max_loglik_difference"] < 0.2
    assert 0 < figures["total_mb"] < 500


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--persons", type=int, default=1_000_000)
    parser.add_argument("--baseline-rows", type=int, default=20_000)
    parser.add_argument("--queries", type=int, default=100)
    parser.add_argument("--baseline-queries", type=int, default=5)
    parser.add_argument("--seed", type=int, default=2026)
    args = parser.parse_args()
    run(args.persons, args.baseline_rows, args.queries, baseline_queries=args.baseline_queries, seed=args.seed)


if __name__ == "__main__":
    main()
