"""Rough-set classifier: training and ranking time against a row-by-row pure-Python baseline.

Data: P persons (default 300, the thesis's population), each a random prototype over the 10 attributes
of app.vocabulary (gender, age band, height band, 7 facial codes; domain sizes from the vocabulary);
V = 5 training views and 2 held-out views per person, each view copying the prototype and replacing
every answer by a uniformly random code with probability ``--noise`` (0.25). Seeded.

Baseline (same run, same data): the same method written the straightforward way, as the thesis
describes it: nested Python loops over object pairs for the decision-relative discernibility clauses,
absorption and a subset-by-subset search for minimal hitting sets, dict grouping for accuracy and for
the value reducts of every subset of every reduct, and at test time a loop over every rule of every
library (votes, partial matches) and over every training view (nearest view). The two must give the
same reducts, the same rules and the same rankings; the script checks that on the vectors it times.

Goals (brief): fit on 1500 views <= 2 s, rank <= 5 ms per test vector, on this 2-core machine.
Run: python tests/benchmarks/bench_roughset.py [--persons 300] [--baseline-vectors 20] [--no-baseline]
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from itertools import combinations
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))

from app import vocabulary  # noqa: E402
from app.roughset import UNKNOWN, RoughSetClassifier  # noqa: E402

NAMES = list(vocabulary.ATTRIBUTE_KEYS)
DOMAINS = [len(vocabulary.GENDER.values), len(vocabulary.AGE_BANDS), len(vocabulary.HEIGHT_BANDS)] + [
    len(vocabulary.BY_KEY[key].values) for key in vocabulary.FACIAL_KEYS]
TIE_DECIMALS = 12


def make_views(persons: int, views: int, tests: int, noise: float, seed: int):
    rng = np.random.default_rng(seed)
    proto = np.column_stack([rng.integers(0, d, persons) for d in DOMAINS])

    def noisy(copies: int):
        X = np.repeat(proto, copies, axis=0)
        replace = rng.random(X.shape) < noise
        random = np.column_stack([rng.integers(0, d, X.shape[0]) for d in DOMAINS])
        return np.where(replace, random, X), np.repeat(np.arange(persons), copies)

    X, y = noisy(views)
    Xt, yt = noisy(tests)
    return X, y, Xt, yt


# ------------------------------------------------------------------------------------------------
# Baseline: the same classifier, row by row


class BaselineRoughSet:
    """Pure-Python, loop-by-loop version of RoughSetClassifier's defaults (certainty 1, vote count)."""

    def __init__(self, certainty_threshold=1.0, coverage_threshold=0.0, accuracy_threshold=1.0,
                 max_reducts=32):
        self.certainty_threshold = certainty_threshold
        self.coverage_threshold = coverage_threshold
        self.accuracy_threshold = accuracy_threshold
        self.max_reducts = max_reducts

    def fit(self, X: np.ndarray, y: np.ndarray):
        rows = [tuple(r) for r in X.tolist()]
        labels = y.tolist()
        self.classes = sorted(set(labels))
        code = {c: i for i, c in enumerate(self.classes)}
        ys = [code[c] for c in labels]
        n, m = len(rows), len(rows[0])
        self.rows, self.ys, self.n, self.m = rows, ys, n, m
        self.class_size = [ys.count(c) for c in range(len(self.classes))]

        # Decision of each object's elementary set over A (-1 where the set is mixed).
        block_decisions: dict[tuple, set[int]] = {}
        for r, d in zip(rows, ys):
            block_decisions.setdefault(r, set()).add(d)
        bd = [next(iter(block_decisions[r])) if len(block_decisions[r]) == 1 else -1 for r in rows]

        clauses: set[frozenset[int]] = set()
        for i in range(n):
            ri = rows[i]
            for j in range(i + 1, n):
                if bd[i] == bd[j] or (bd[i] < 0 and bd[j] < 0):
                    continue
                rj = rows[j]
                clause = frozenset(a for a in range(m)
                                   if ri[a] != rj[a] and ri[a] != UNKNOWN and rj[a] != UNKNOWN)
                if clause:
                    clauses.add(clause)
        absorbed: list[frozenset[int]] = []
        for clause in sorted(clauses, key=len):
            if not any(k <= clause for k in absorbed):
                absorbed.append(clause)
        found: list[tuple[int, ...]] = []
        for size in range(1, m + 1):
            for subset in combinations(range(m), size):
                s = set(subset)
                if any(set(f) <= s for f in found):
                    continue
                if all(c & s for c in absorbed):
                    found.append(subset)

        def accuracy(attrs):
            groups: dict[tuple, list[int]] = {}
            for r, d in zip(rows, ys):
                groups.setdefault(tuple(r[a] for a in attrs), []).append(d)
            lower = sum(len(g) for g in groups.values() if len(set(g)) == 1)
            upper = sum(len(g) * len(set(g)) for g in groups.values())
            return lower / upper

        scored = [(accuracy(r), r) for r in found]
        passing = [(acc, r) for acc, r in scored if acc >= self.accuracy_threshold - 1e-12]
        if not passing:
            best = max(acc for acc, _ in scored)
            passing = [(acc, r) for acc, r in scored if acc >= best - 1e-12]
        passing.sort(key=lambda t: (-t[0], len(t[1]), t[1]))
        self.reducts = [r for _, r in passing[: self.max_reducts]]

        self._admissible: dict[tuple, list[bool]] = {}
        self._smaller: dict[tuple, list[bool]] = {}
        self._groups: dict[tuple, dict] = {}
        self.libraries = []
        for reduct in self.reducts:
            library = {}
            for size in range(1, len(reduct) + 1):
                for subset in combinations(reduct, size):
                    adm, smaller, groups = self.admissible(subset), self.smaller(subset), self._groups[subset]
                    for i in range(n):
                        if adm[i] and not smaller[i]:
                            values = tuple(rows[i][a] for a in subset)
                            matches, per_class = groups[values]
                            support = per_class[ys[i]]
                            coverage = support / self.class_size[ys[i]]
                            if support / matches >= self.certainty_threshold - 1e-12 and \
                                    coverage >= self.coverage_threshold - 1e-12:
                                library[(subset, values, ys[i])] = (support / matches, coverage)
            self.libraries.append(library)
        return self

    def admissible(self, subset):
        if subset not in self._admissible:
            groups: dict[tuple, list] = {}
            for r, d in zip(self.rows, self.ys):
                values = tuple(r[a] for a in subset)
                if UNKNOWN in values:
                    continue
                entry = groups.setdefault(values, [0, {}])
                entry[0] += 1
                entry[1][d] = entry[1].get(d, 0) + 1
            self._groups[subset] = groups
            out = []
            for r, d in zip(self.rows, self.ys):
                values = tuple(r[a] for a in subset)
                if UNKNOWN in values:
                    out.append(False)
                else:
                    matches, per_class = groups[values]
                    out.append(per_class[d] >= self.certainty_threshold * matches - 1e-9)
            self._admissible[subset] = out
        return self._admissible[subset]

    def smaller(self, subset):
        if subset not in self._smaller:
            out = [False] * self.n
            if len(subset) > 1:
                for a in subset:
                    sub = tuple(b for b in subset if b != a)
                    adm, smaller = self.admissible(sub), self.smaller(sub)
                    out = [o or p or q for o, p, q in zip(out, adm, smaller)]
            self._smaller[subset] = out
        return self._smaller[subset]

    def rank(self, x) -> list:
        x = list(x)
        n_classes = len(self.classes)
        rules_score = [0.0] * n_classes
        partial_score = [0.0] * n_classes
        for library in self.libraries:
            votes = [0.0] * n_classes
            partial = [0.0] * n_classes
            for (subset, values, d), (certainty, coverage) in library.items():
                satisfied = sum(1 for a, v in zip(subset, values) if x[a] == v)
                if satisfied == len(subset):
                    votes[d] += 1.0
                else:
                    partial[d] += certainty * coverage * satisfied / len(subset)
            for source, target in ((votes, rules_score), (partial, partial_score)):
                total = sum(source)
                if total > 0:
                    for c in range(n_classes):
                        target[c] += source[c] / total
        libraries = max(len(self.libraries), 1)
        used = sorted({a for r in self.reducts for a in r}) or list(range(self.m))
        asked = [a for a in used if x[a] != UNKNOWN]
        similarity = [0.0] * n_classes
        if asked:
            for r, d in zip(self.rows, self.ys):
                similarity[d] = max(similarity[d], sum(1 for a in asked if r[a] == x[a]) / len(asked))
        prior = [s / self.n for s in self.class_size]

        def key(c):
            values = (rules_score[c] / libraries, similarity[c], partial_score[c] / libraries, prior[c])
            return tuple(-round(v, TIE_DECIMALS) for v in values) + (c,)

        return [self.classes[c] for c in sorted(range(n_classes), key=key)]


# ------------------------------------------------------------------------------------------------


def topk(predictions, truth, k):
    return float(np.mean([label in p.classes[:k].tolist() for p, label in zip(predictions, truth)]))


def run(persons: int, views: int, noise: float, seed: int, baseline_vectors: int, baseline: bool,
        repeats: int = 3) -> dict:
    X, y, Xt, yt = make_views(persons, views, 2, noise, seed)
    fit_times = []
    for _ in range(repeats):
        start = time.perf_counter()
        model = RoughSetClassifier().fit(X, y, NAMES)
        fit_times.append(time.perf_counter() - start)
    rank_times = []
    predictions = []
    for row in Xt:
        start = time.perf_counter()
        predictions.append(model.rank(row))
        rank_times.append(time.perf_counter() - start)
    start = time.perf_counter()
    batch = model.rank_many(Xt)
    batch_ms = 1e3 * (time.perf_counter() - start) / len(Xt)
    assert all(p.classes.tolist() == q.classes.tolist() for p, q in zip(batch, predictions))
    thesis = RoughSetClassifier(certainty_threshold=0.9, coverage_threshold=0.9).fit(X, y, NAMES)
    thesis_predictions = thesis.rank_many(Xt)
    unknown_row = Xt[0].copy()
    unknown_row[np.arange(0, len(NAMES), 2)] = UNKNOWN
    result = {
        "persons": persons, "views": views, "noise": noise, "seed": seed,
        "fit_s": statistics.median(fit_times), "rank_ms": 1e3 * statistics.median(rank_times),
        "rank_ms_max": 1e3 * max(rank_times),
        "reducts": len(model.reducts_), "rules": len(model.rules_),
        "top1": topk(predictions, yt, 1), "top10": topk(predictions, yt, 10),
        "majority_top1": float(np.mean([p.majority == label for p, label in zip(predictions, yt)])),
        "test_views": int(len(yt)), "rank_many_ms": batch_ms,
        "thesis_rules": len(thesis.rules_), "thesis_top1": topk(thesis_predictions, yt, 1),
        "thesis_top10": topk(thesis_predictions, yt, 10),
        "thesis_fallback": float(np.mean([p.score_basis != "rules" for p in thesis_predictions])),
        "half_unknown_rank_ms": None,
    }
    start = time.perf_counter()
    model.rank(unknown_row)
    result["half_unknown_rank_ms"] = 1e3 * (time.perf_counter() - start)
    if baseline:
        start = time.perf_counter()
        base = BaselineRoughSet().fit(X, y)
        result["baseline_fit_s"] = time.perf_counter() - start
        checked = Xt[:baseline_vectors]
        base_times, same = [], True
        for row, p in zip(checked, predictions):
            start = time.perf_counter()
            order = base.rank(row)
            base_times.append(time.perf_counter() - start)
            same &= order == p.classes.tolist()
        result["baseline_rank_ms"] = 1e3 * statistics.median(base_times)
        result["same_reducts"] = [tuple(r) for r in base.reducts] == [tuple(r) for r in model.reducts_]
        result["same_rule_count"] = sum(len(lib) for lib in base.libraries) == sum(
            lib["rules_kept"] for lib in model.report_["libraries"])
        result["same_rankings"] = bool(same)
        result["checked_vectors"] = int(len(checked))
    return result


def report(r: dict) -> None:
    print(f"rough-set classifier: {r['persons']} persons x {r['views']} views x {len(NAMES)} attributes, "
          f"noise {r['noise']}, seed {r['seed']}")
    print(f"  reducts kept {r['reducts']}, distinct rules {r['rules']}")
    print(f"  {'':28s}{'engine':>12s}{'baseline':>12s}{'ratio':>10s}")
    if "baseline_fit_s" in r:
        print(f"  {'fit (s)':28s}{r['fit_s']:12.3f}{r['baseline_fit_s']:12.3f}"
              f"{r['baseline_fit_s'] / r['fit_s']:9.1f}x")
        print(f"  {'rank per vector (ms)':28s}{r['rank_ms']:12.3f}{r['baseline_rank_ms']:12.1f}"
              f"{r['baseline_rank_ms'] / r['rank_ms']:9.1f}x")
        print(f"  same reducts: {r['same_reducts']}, same rule count: {r['same_rule_count']}, "
              f"same rankings on {r['checked_vectors']} vectors: {r['same_rankings']}")
    else:
        print(f"  {'fit (s)':28s}{r['fit_s']:12.3f}")
        print(f"  {'rank per vector (ms)':28s}{r['rank_ms']:12.3f}")
    print(f"  rank_many (vectorised blocks) per vector {r['rank_many_ms']:.3f} ms")
    print(f"  rank slowest vector {r['rank_ms_max']:.3f} ms; "
          f"half-unknown vector {r['half_unknown_rank_ms']:.3f} ms")
    print(f"  held-out noisy views ({r['test_views']}): top-1 {r['top1']:.3f}, top-10 {r['top10']:.3f}, "
          f"majority-vote label correct {r['majority_top1']:.3f}")
    print(f"  thesis thresholds (certainty and coverage >= 0.9): {r['thesis_rules']} rules kept, top-1 "
          f"{r['thesis_top1']:.3f}, top-10 {r['thesis_top10']:.3f}, {r['thesis_fallback']:.0%} of test views "
          f"fire no rule (ranked by the nearest-view / partial fallback)")
    print(f"  goals: fit <= 2 s {'met' if r['fit_s'] <= 2 else 'MISSED'}; "
          f"rank <= 5 ms {'met' if r['rank_ms'] <= 5 else 'MISSED'}")


def test_bench_roughset_small():
    r = run(persons=25, views=5, noise=0.25, seed=3, baseline_vectors=10, baseline=True, repeats=1)
    for key in ("fit_s", "rank_ms", "baseline_fit_s", "baseline_rank_ms"):
        assert np.isfinite(r[key]) and r[key] > 0
    assert r["same_reducts"] and r["same_rule_count"] and r["same_rankings"]
    assert 0.0 <= r["top1"] <= r["top10"] <= 1.0


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--persons", type=int, default=300)
    parser.add_argument("--views", type=int, default=5)
    parser.add_argument("--noise", type=float, default=0.25)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--baseline-vectors", type=int, default=20)
    parser.add_argument("--no-baseline", action="store_true")
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    report(run(args.persons, args.views, args.noise, args.seed, args.baseline_vectors, not args.no_baseline,
               args.repeats))


if __name__ == "__main__":
    main()
