"""Search latency of every ranking method at a force's scale and beyond, in-process: p50 / p95 of one
witness, and of a fused three-witness search, at 10,000 and 1,000,000 persons.

Why: issue 20 (every method at a city's scale) asks for search p95 per method at 10,000 and 1,000,000
persons and a fused three-witness search at 10,000; bench_search.py covers only ``query`` and
``witness_model``, with training views for 1 % of the persons.

Data (seeded, app.evaluation.witnesses, the calibrated simulator): a gallery of P persons; 5 training
views ("viewed") for each of min(P, ``--max-trained``) persons (default 100,000: at 10,000 persons
everyone has views, 50,000 views, as in bench_city_scale.py; at 1,000,000 persons 100,000 of them,
500,000 views, the largest training of the issue); each method trained once on them
(``Method.fit``, as the search service does). Test descriptions from other witnesses of persons with
training views (``roughset`` ranks only those): Q single "viewed" descriptions, and F searches of three
"forensic" witnesses of one person each.

Measured per method, in-process (no HTTP, no database; bench_city_scale.py measures those at 10,000
persons): wall and CPU p50 / p95 / max of ``rank(limit=30)`` with explanations, the share of searches
whose true person is in the top 10, and the fit time. Baseline in the same run: ``query``, which learns
nothing.

Goal (issue 20): no search slower than 10 s.
Run: python tests/benchmarks/bench_search_methods.py [--persons 10000 1000000] [--queries 100] [--fused 50]
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))

from app.evaluation import witnesses  # noqa: E402
from app.search.methods import METHODS, create_method  # noqa: E402
from tests.benchmarks.bench_search import rss_mb, trained_views  # noqa: E402

LIMIT = 30
GOAL_SLOWEST_S = 10.0


def build(persons: int, max_trained: int, queries: int, fused: int, seed: int):
    population = witnesses.simulate_population(persons, seed)
    rng = np.random.default_rng(seed)
    trained, views = trained_views(population, max_trained, rng, seed)
    single_rows = rng.choice(trained, queries)
    single = witnesses.simulate_views(population.subset(single_rows), 1, "viewed", seed=seed + 2,
                                      witness_offset=10**7).training_views()
    singles = [([single.description(i)], int(single_rows[single.person[i]])) for i in range(queries)]
    fused_rows = rng.choice(trained, fused)
    three = [witnesses.simulate_views(population.subset(fused_rows), 1, "forensic", seed=seed + 3 + k,
                                      witness_offset=2 * 10**7 + k).training_views() for k in range(3)]
    at = [np.argsort(v.person) for v in three]  # (the simulator shuffles its views) person i's view in each
    triples = [([three[k].description(int(at[k][i])) for k in range(3)], int(fused_rows[i])) for i in range(fused)]
    return population.gallery(), views, singles, triples


def time_searches(method, gallery, searches) -> dict:  # noqa: ANN001
    wall, cpu, hits = [], [], 0
    for descriptions, person in searches:
        start, start_cpu = time.perf_counter(), time.process_time()
        ranking = method.rank(gallery, descriptions, limit=LIMIT)
        wall.append(time.perf_counter() - start)
        cpu.append(time.process_time() - start_cpu)
        rank = ranking.rank_of(person)
        hits += rank is not None and rank <= 10
    wall_ms, cpu_ms = 1e3 * np.array(wall), 1e3 * np.array(cpu)
    return {"p50_ms": float(np.percentile(wall_ms, 50)), "p95_ms": float(np.percentile(wall_ms, 95)),
            "max_ms": float(wall_ms.max()), "cpu_p50_ms": float(np.percentile(cpu_ms, 50)),
            "cpu_p95_ms": float(np.percentile(cpu_ms, 95)), "top10": hits / len(searches), "n": len(searches)}


def run(persons: int, max_trained: int = 100_000, queries: int = 100, fused: int = 50, seed: int = 2026,
        methods: list[str] | None = None, log=print) -> dict:  # noqa: ANN001
    start = time.perf_counter()
    gallery, views, singles, triples = build(persons, max_trained, queries, fused, seed)
    log(f"[{persons:,} persons] gallery and {len(views):,} training views of {min(max_trained, persons):,} "
        f"persons built in {time.perf_counter() - start:.1f} s; load average {os.getloadavg()[0]:.1f}")
    out: dict = {"persons": persons, "views": len(views), "methods": {}}
    for name in methods or list(METHODS):
        method = create_method(name)
        start = time.perf_counter()
        method.fit(gallery, views)
        fit_s = time.perf_counter() - start
        method.rank(gallery, singles[0][0], limit=LIMIT)  # per-gallery caches, as a server's first search
        entry = {"fit_s": fit_s, "single": time_searches(method, gallery, singles),
                 "fused3": time_searches(method, gallery, triples), "rss_mb": rss_mb()}
        out["methods"][name] = entry
        for kind, label in (("single", "one witness"), ("fused3", "three witnesses")):
            m = entry[kind]
            log(f"[{persons:,} persons] {name:14s} {label:15s} p50 {m['p50_ms']:8.1f} ms  p95 {m['p95_ms']:8.1f} ms"
                f"  max {m['max_ms']:8.1f} ms  (CPU p50 {m['cpu_p50_ms']:.1f} / p95 {m['cpu_p95_ms']:.1f} ms)  "
                f"true person in top 10: {m['top10']:.2f} of {m['n']}")
        log(f"[{persons:,} persons] {name:14s} fit {fit_s:.2f} s; process RSS {entry['rss_mb']:.0f} MB")
    slowest = max(max(e["single"]["max_ms"], e["fused3"]["max_ms"]) for e in out["methods"].values()) / 1e3
    out["goal_met"] = slowest <= GOAL_SLOWEST_S
    base = out["methods"].get("query")
    if base:
        for name, e in out["methods"].items():
            log(f"[{persons:,} persons] {name:14s} p95 x{e['single']['p95_ms'] / base['single']['p95_ms']:.1f} "
                f"(one witness), x{e['fused3']['p95_ms'] / base['fused3']['p95_ms']:.1f} (three) of query's")
    log(f"[{persons:,} persons] goal (no search slower than {GOAL_SLOWEST_S:.0f} s): "
        f"{'met' if out['goal_met'] else 'NOT met'} (slowest {slowest:.2f} s)")
    return out


def test_bench_search_methods_small():
    out = run(3_000, max_trained=1_000, queries=8, fused=4, log=lambda *_: None)
    assert set(out["methods"]) == set(METHODS)
    for name, e in out["methods"].items():
        for kind in ("single", "fused3"):
            assert 0 < e[kind]["p50_ms"] <= e[kind]["p95_ms"] <= e[kind]["max_ms"], (name, kind)
    # Three witnesses of a person with training views: the learned methods find them in the top 10.
    assert out["methods"]["witness_model"]["fused3"]["top10"] >= 0.5, out["methods"]["witness_model"]
    assert out["goal_met"]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--persons", type=int, nargs="*", default=[10_000, 1_000_000])
    parser.add_argument("--max-trained", type=int, default=100_000, help="persons with training views at most")
    parser.add_argument("--queries", type=int, default=100)
    parser.add_argument("--fused", type=int, default=50)
    parser.add_argument("--methods", nargs="*", choices=list(METHODS))
    parser.add_argument("--seed", type=int, default=2026)
    args = parser.parse_args()
    results = [run(p, args.max_trained, args.queries, args.fused, args.seed, args.methods) for p in args.persons]
    raise SystemExit(0 if all(r["goal_met"] for r in results) else 1)


if __name__ == "__main__":
    main()
