"""Training of every learned search method at a force's scale: wall / CPU time and peak memory of
``Method.fit(gallery, views)`` (what the search service runs on its training thread) at 1,500 / 50,000
/ 500,000 views, beside the exact rough-set training where it finishes.

Data (seeded, app.evaluation.witnesses, the calibrated simulator): P = views / 5 persons, the gallery
of all of them, 5 training views each ("viewed" condition); held-out test views of the same persons
from other witnesses (top-1 / top-10 of ``--test-vectors`` of them, single witness, at sizes up to
``--accuracy-max``).

Rows (each training in a fresh child process, so its peak RSS is its own: interpreter, data, model):
- every learned method of ``app.search.methods.METHODS`` (today ``roughset`` and ``witness_model``),
  with its defaults, as the search service trains it;
- ``roughset_exact`` (the baseline): the same ``roughset`` method with ``exact_objects`` unbounded, the
  clauses of every pair of views: the exact (quadratic) rough-set training the service ran before issue
  20. Run at ``--exact-sizes``; a size where it does not finish within ``--exact-timeout`` seconds or
  ``--exact-memory-mb`` of address space is reported as such (the child is stopped there);
  ``roughset`` runs beside it at those sizes too;
- ``query`` learns nothing (its fit is a no-op): listed for completeness with its fit time.
The ratio column is the baseline's CPU time / the method's at the same size (roughset rows).

``--accuracy``: the held-out accuracy criterion of issue 20 (the thesis protocol at 300 persons, seeds
2024 / 3024 / 4024, both conditions, single and fused; bench_roughset_training.accuracy_table): the
default ``roughset`` against ``roughset_exact``; printed with whether every difference is within one point.

Goals (issue 20): roughset 50,000 views <= 10 s and 500,000 <= 2 min on this 2-core machine, memory
<= 2 GB; held-out accuracy within one point of the exact training at 300 persons.
Run: python tests/benchmarks/bench_method_training.py [--sizes 1500 50000 500000]
     [--exact-sizes 1500 5000 10000 50000] [--accuracy]
"""

from __future__ import annotations

import argparse
import gc
import json
import os
import resource
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))

from app.evaluation import witnesses  # noqa: E402
from app.search.methods import METHODS, create_method  # noqa: E402

VIEWS_PER_PERSON = 5
UNBOUNDED = 10**12  # exact_objects: every pair's clauses, whatever the size
BASELINE = "roughset_exact"
GOALS_S = {50_000: 10.0, 500_000: 120.0}  # issue 20, roughset
GOAL_MB = 2048.0


def max_rss_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024  # KiB on Linux


def learned_methods() -> list[str]:
    return [name for name, factory in METHODS.items() if getattr(factory, "learned", False)]


def make_data(views: int, seed: int, test_vectors: int):
    persons = max(2, views // VIEWS_PER_PERSON)
    population = witnesses.simulate_population(persons, seed)
    train = witnesses.simulate_views(population, VIEWS_PER_PERSON, "viewed", seed=seed + 1).training_views()
    tests = []
    if test_vectors:
        test = witnesses.simulate_views(population, 1, "viewed", seed=seed + 2, witness_offset=10**8)
        encoded = test.training_views()
        pick = np.random.default_rng(seed).choice(len(test), size=min(test_vectors, len(test)), replace=False)
        tests = [(encoded.description(int(i)), int(test.person[i])) for i in pick]
    return population.gallery(), train, tests


def child(spec: dict) -> dict:
    """One training in this process (run as a child): its time, memory and held-out accuracy."""
    gallery, views, tests = make_data(spec["views"], spec["seed"], spec["test_vectors"])
    name = spec["method"]
    method = create_method("roughset", exact_objects=UNBOUNDED) if name == BASELINE else create_method(name)
    import app.roughset  # noqa: F401, PLC0415 - (imported by the fit, before any memory limit)

    gc.collect()
    if spec.get("memory_mb"):  # the address space the training may take (the exact one grows quadratically)
        limit = int(spec["memory_mb"]) * 2**20
        resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
    rss_before = max_rss_mb()
    wall, cpu = time.perf_counter(), time.process_time()
    method.fit(gallery, views)
    wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
    out = {**spec, "wall_s": wall, "cpu_s": cpu, "rss_before_mb": rss_before, "rss_peak_mb": max_rss_mb(),
           "top1": None, "top10": None, "rank_ms": None, "finished": True,
           "reducts": getattr(method, "report", {}).get("reduct_method")}
    if tests:
        ranks, times = [], []
        for description, person in tests:
            start = time.perf_counter()
            ranking = method.rank(gallery, [description], limit=10)
            times.append(time.perf_counter() - start)
            ranks.append(ranking.rank_of(person))
        out["top1"] = float(np.mean([r == 1 for r in ranks]))
        out["top10"] = float(np.mean([r is not None and r <= 10 for r in ranks]))
        out["rank_ms"] = 1e3 * float(np.median(times))
    return out


def run_child(spec: dict, timeout: float | None) -> dict:
    started = time.perf_counter()
    try:
        done = subprocess.run([sys.executable, __file__, "--child", json.dumps(spec)], capture_output=True,
                              text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return {**spec, "finished": False, "why": f"did not finish in {timeout:.0f} s (stopped)"}
    if done.returncode != 0:
        if "MemoryError" in done.stderr or "Unable to allocate" in done.stderr:
            return {**spec, "finished": False,
                    "why": f"out of memory at {spec.get('memory_mb')} MB after {time.perf_counter() - started:.0f} s"}
        raise RuntimeError(f"child {spec} failed:\n{done.stderr[-3000:]}")
    return json.loads(done.stdout.strip().splitlines()[-1])


HEADER = (f"{'views':>8} {'method':<15} {'wall s':>8} {'cpu s':>8} {'ratio':>7} {'peak RSS MB':>12} "
          f"{'(before fit)':>12} {'top-1':>6} {'top-10':>6} {'rank ms':>8}  notes")


def format_row(r: dict, rows: list[dict]) -> str:
    if not r["finished"]:
        return f"{r['views']:>8} {r['method']:<15} {r['why']}"
    ratio = ""
    if r["method"] == "roughset":
        base = next((q for q in rows if q["views"] == r["views"] and q["method"] == BASELINE and q["finished"]), None)
        ratio = f"{base['cpu_s'] / r['cpu_s']:6.1f}x" if base else ""
    acc = f"{r['top1']:6.3f} {r['top10']:6.3f}" if r["top1"] is not None else f"{'':6} {'':6}"
    rank = f"{r['rank_ms']:8.1f}" if r["rank_ms"] is not None else f"{'':8}"
    notes = []
    if r["reducts"]:
        notes.append(f"reducts {r['reducts']}")
    if r["method"] == "roughset" and r["views"] in GOALS_S:
        ok = r["wall_s"] <= GOALS_S[r["views"]] and r["rss_peak_mb"] <= GOAL_MB
        notes.append(f"goal <= {GOALS_S[r['views']]:.0f} s, <= {GOAL_MB:.0f} MB: {'met' if ok else 'NOT met'}")
    return (f"{r['views']:>8} {r['method']:<15} {r['wall_s']:8.2f} {r['cpu_s']:8.2f} {ratio:>7} "
            f"{r['rss_peak_mb']:12.0f} {r['rss_before_mb']:12.0f} {acc} {rank}  {'; '.join(notes)}")


def training_table(sizes: list[int], exact_sizes: list[int], methods: list[str], seed: int, test_vectors: int,
                   accuracy_max: int, exact_timeout: float, exact_memory_mb: int, log=print) -> list[dict]:  # noqa: ANN001
    rows: list[dict] = []
    for views in sorted(set(sizes) | set(exact_sizes)):
        # (where the baseline runs, roughset runs beside it whatever the sizes: the ratio needs both)
        names = ([BASELINE] if views in exact_sizes else []) + (
            methods if views in sizes else ["roughset"] if "roughset" in methods else [])
        for name in names:
            spec = {"views": views, "method": name, "seed": seed,
                    "test_vectors": test_vectors if views <= accuracy_max else 0}
            if name == BASELINE:
                spec["memory_mb"] = exact_memory_mb
            rows.append(run_child(spec, exact_timeout if name == BASELINE else None))
            log(format_row(rows[-1], rows))
    return rows


def accuracy_criterion(log=print) -> bool:  # noqa: ANN001
    """Issue 20's held-out criterion at 300 persons: roughset within one point of roughset_exact."""
    from tests.benchmarks.bench_roughset_training import accuracy_table  # noqa: PLC0415

    out = accuracy_table(None, 300, [5, 20])
    worst = 0.0
    for (tv, condition, fused, method), values in out.items():
        if method != "roughset":
            continue
        ref = np.array([v[:2] for v in out[(tv, condition, fused, "roughset_exact")]]).mean(axis=0)
        worst = max(worst, float(np.max(np.abs(np.array([v[:2] for v in values]).mean(axis=0) - ref))))
    met = worst <= 1.0
    log(f"held-out accuracy criterion (roughset within one point of {BASELINE}, top-1 and top-10, every "
        f"condition and test, 300 persons): largest difference {worst:.2f} points: {'met' if met else 'NOT met'}")
    return met


def test_bench_method_training_small():
    # Every learned method trains through the search method interface and ranks its held-out views
    # better than chance; the exact baseline stopped by a tiny memory limit is reported, not raised.
    rows = training_table([1_500], [1_500], learned_methods(), 1, 40, 50_000, 300, 4096, log=lambda *_: None)
    assert {r["method"] for r in rows} == {BASELINE, *learned_methods()}
    for r in rows:
        assert r["finished"] and r["cpu_s"] > 0 and r["rss_peak_mb"] >= r["rss_before_mb"], r
        assert r["top10"] > 10 / 300, r  # chance is 10 in 300 persons
    stopped = run_child({"views": 1_500, "method": BASELINE, "seed": 1, "test_vectors": 0, "memory_mb": 64}, 300)
    assert not stopped["finished"] and "out of memory" in stopped["why"]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="*", default=[1_500, 50_000, 500_000])
    parser.add_argument("--exact-sizes", type=int, nargs="*", default=[1_500, 5_000, 10_000, 50_000])
    parser.add_argument("--methods", nargs="*", default=learned_methods() + ["query"],
                        choices=list(METHODS))
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--test-vectors", type=int, default=200)
    parser.add_argument("--accuracy-max", type=int, default=50_000, help="largest size with held-out accuracy")
    parser.add_argument("--exact-timeout", type=float, default=600.0, help="seconds for one exact training")
    parser.add_argument("--exact-memory-mb", type=int, default=6144, help="address space of an exact training")
    parser.add_argument("--accuracy", action="store_true", help="also the held-out criterion at 300 persons")
    parser.add_argument("--child", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.child:
        print(json.dumps(child(json.loads(args.child))))
        return
    print(f"training per method, calibrated simulator, viewed, {VIEWS_PER_PERSON} views per person, seed "
          f"{args.seed}; load average {os.getloadavg()[0]:.1f} on {len(os.sched_getaffinity(0))} cores; "
          f"baseline {BASELINE} (the exact rough-set training before issue 20); ratio = its CPU time / "
          f"roughset's at the same size")
    print(HEADER)
    training_table(args.sizes, args.exact_sizes, args.methods, args.seed, args.test_vectors, args.accuracy_max,
                   args.exact_timeout, args.exact_memory_mb)
    print(f"load average at the end {os.getloadavg()[0]:.1f}")
    if args.accuracy:
        accuracy_criterion()


if __name__ == "__main__":
    main()
