"""The rough-set classifier of Figures 3.3.19-3.3.21: reducts -> rule libraries -> votes -> ranking.

fit(X, y, attribute_names):
 1. decision-relative reducts of the training table (``reduct_kind="decision"``, default) or reducts
    of IND(A) (``"indiscernibility"``); an attribute discerns two views only when both answers are
    known (see ``engine``). Exact search up to ``exact_limit`` attributes, greedy beyond.
 2. reducts filtered by classification accuracy (Tables 3.3.20/3.3.24): sum|lower| / sum|upper| over the
    classes must reach ``accuracy_threshold``. On a consistent table every exact reduct scores 1.0,
    so the filter acts on inconsistent tables (a decision reduct may merge boundary sets) and on
    approximate reducts (``hitting_fraction`` < 1). If no reduct passes, those with the best
    accuracy are kept (``report_["accuracy_filter_relaxed"]``). At most ``max_reducts`` are kept
    (best accuracy, then shortest, then attribute order).
 3. one rule library per kept reduct: minimal rules (see ``rules``) whose certainty reaches
    ``certainty_threshold``; then the thesis's filter drops rules whose coverage is below
    ``coverage_threshold``.

rank(x), for a test vector of codes (-1 = unknown answer):
 - Rules: a rule fires when every condition holds. A condition on an attribute the witness did not
   answer is not evaluable: the rule neither fires nor counts against the class.
 - Classification table per library: votes per class of the fired rules (``vote="count"``: one vote
   per rule as in the thesis; ``"support"`` or ``"certainty_coverage"`` weigh each rule). Vote share
   per library = votes for the class / all votes of that library (the thesis's 50/75 example).
 - Majority voting: each library that fired names its top class; ``majority`` is the class named
   by most libraries (Figure 3.3.19).
 - Ranking of every class (Figures 3.3.20/3.3.21), lexicographic and deterministic:
     1. mean vote share over all libraries (``score_basis="rules"``);
     2. classes no rule voted for: partial matching, the same shares computed from the rules that did
        not fire, each weighted by certainty x coverage x (satisfied conditions / conditions);
     3. then nearest training view: the best share of the known test answers that a view of the class
        repeats, over the attributes of the kept reducts (Hamming similarity);
     4. then class frequency in training, then class order.
   ``scores`` are the values of the first of these levels on which this vector has any evidence
   (``score_basis``), so they lie in [0, 1] and never increase down the ranking; ``basis`` says per
   ranked class which level placed it. A vector of only unknowns is ranked by class frequency.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Literal, Sequence

import numpy as np

from app.roughset.engine import (
    EXACT_LIMIT,
    UNKNOWN,
    as_table,
    classification_accuracy,
    decision_reducts,
    reducts,
)
from app.roughset.rules import DONT_CARE, MAX_MINIMAL_ATTRIBUTES, RuleInducer, RuleSet, concat, empty_ruleset

VoteMode = Literal["count", "support", "certainty_coverage"]
ReductKind = Literal["decision", "indiscernibility"]
_NEVER = -3  # stands in for an unknown test answer: equal to no rule code, not even DONT_CARE
_TIE_DECIMALS = 12


@dataclass(frozen=True)
class RoughSetPrediction:
    """The prediction table for one test vector (Figure 3.3.21), every class ranked."""

    classes: np.ndarray  # (k,) class labels, best first; every class exactly once
    scores: np.ndarray  # (k,) in [0, 1], non-increasing; what they measure: ``score_basis``
    basis: np.ndarray  # (k,) per ranked class: "rules" | "partial" | "nearest" | "prior"
    score_basis: str  # evidence level the scores come from for this vector
    votes: np.ndarray  # (libraries, k) vote weight per library and class, in ``RoughSetClassifier.classes_`` order
    library_winners: tuple  # per library: its top class, or None if none of its rules fired
    majority: object | None  # the class most libraries name (None if no rule fired)
    majority_votes: int  # how many libraries name it
    fired: tuple  # per library: ids (into ``RoughSetClassifier.rules_``) of the rules that fired

    def top(self, k: int = 10) -> list[tuple[object, float]]:
        return [(_py(c), float(s)) for c, s in zip(self.classes[:k], self.scores[:k])]


def _shares(table: np.ndarray) -> np.ndarray:
    """Each row divided by its sum (rows summing to zero stay zero)."""
    total = table.sum(axis=1, keepdims=True)
    return np.divide(table, total, out=np.zeros_like(table), where=total > 0)


def _py(value: object) -> object:
    return value.item() if hasattr(value, "item") else value


@dataclass
class _Compiled:
    """The rule libraries flattened for matching.

    Libraries share blocks of rules (the minimal rules over one attribute subset are the same in every
    reduct containing it), so each distinct rule is stored once; ``incidence`` says which libraries
    hold each block. Firing is an AND of packed bitsets, one lookup per attribute; partial matching
    sums, per known answer, a precomputed (library x class) table of the rules that test that value.
    """

    rule_block: np.ndarray  # (u,) block of each rule
    incidence: np.ndarray  # (blocks, libraries) bool
    vote_weight: np.ndarray  # (u,)
    partial_weight: np.ndarray  # (u,) certainty x coverage
    allow: list  # per attribute: (values + 1, bytes) packed bits of the rules a value satisfies; last row = unknown
    value_offset: np.ndarray  # (m + 1,) row offset of each attribute in ``partial``
    partial: np.ndarray | None  # (sum of values, libraries * classes); None when too large (fallback path)


class RoughSetClassifier:
    """Rough-set rule-library classifier; see the module docstring for every step."""

    def __init__(self, *, accuracy_threshold: float = 1.0, certainty_threshold: float = 1.0,
                 coverage_threshold: float = 0.0, reduct_kind: ReductKind = "decision",
                 hitting_fraction: float = 1.0, exact_limit: int = EXACT_LIMIT, max_reducts: int = 32,
                 minimal_rules: bool = True, max_rule_attributes: int = MAX_MINIMAL_ATTRIBUTES,
                 vote: VoteMode = "count", partial_table_limit: int = 8_000_000):
        if reduct_kind not in ("decision", "indiscernibility"):
            raise ValueError(f"reduct_kind must be 'decision' or 'indiscernibility', got {reduct_kind!r}")
        if vote not in ("count", "support", "certainty_coverage"):
            raise ValueError(f"vote must be 'count', 'support' or 'certainty_coverage', got {vote!r}")
        for name, value in (("accuracy_threshold", accuracy_threshold), ("coverage_threshold", coverage_threshold)):
            if not 0.0 <= value <= 1.0:
                raise ValueError(f"{name} must lie in [0, 1], got {value}")
        if not 0.0 < certainty_threshold <= 1.0:
            raise ValueError(f"certainty_threshold must lie in (0, 1], got {certainty_threshold}")
        if max_reducts < 1:
            raise ValueError(f"max_reducts must be at least 1, got {max_reducts}")
        self.accuracy_threshold = accuracy_threshold
        self.certainty_threshold = certainty_threshold
        self.coverage_threshold = coverage_threshold
        self.reduct_kind = reduct_kind
        self.hitting_fraction = hitting_fraction
        self.exact_limit = exact_limit
        self.max_reducts = max_reducts
        self.minimal_rules = minimal_rules
        self.max_rule_attributes = max_rule_attributes
        self.vote = vote
        # Cells of the precomputed partial-match table (8M float64 = 64 MB); above, rank() matches rule by rule.
        self.partial_table_limit = partial_table_limit
        self.report_: dict = {}

    # --- training --------------------------------------------------------------------------------

    def fit(self, X: np.ndarray, y: np.ndarray | Sequence, attribute_names: Sequence[str]) -> "RoughSetClassifier":
        table = as_table(X)
        n, m = table.shape
        names = [str(a) for a in attribute_names]
        if len(names) != m:
            raise ValueError(f"{m} attribute columns but {len(names)} attribute names")
        if n == 0:
            raise ValueError("cannot train on an empty table")
        labels = np.asarray(y)
        if labels.shape != (n,):
            raise ValueError(f"y must hold one label per row ({n}), got shape {labels.shape}")
        self.attribute_names_ = names
        self.classes_, codes = np.unique(labels, return_inverse=True)
        codes = codes.reshape(-1).astype(np.int64)
        n_classes = self.classes_.size

        find = decision_reducts if self.reduct_kind == "decision" else reducts
        args = (table, codes) if self.reduct_kind == "decision" else (table,)
        found = find(*args, exact_limit=self.exact_limit, unknown_discerns=False,
                     hitting_fraction=self.hitting_fraction)
        candidates = [r for r in found.reducts if r]
        accuracy = [classification_accuracy(table, codes, r) for r in candidates]
        passing = [i for i, a in enumerate(accuracy) if a >= self.accuracy_threshold - 1e-12]
        relaxed = bool(candidates) and not passing
        if relaxed:
            best = max(accuracy)
            passing = [i for i, a in enumerate(accuracy) if a >= best - 1e-12]
        passing.sort(key=lambda i: (-accuracy[i], len(candidates[i]), candidates[i]))
        kept = passing[: self.max_reducts]
        self.reducts_ = [candidates[i] for i in kept]
        self.reduct_accuracy_ = [accuracy[i] for i in kept]

        inducer = RuleInducer(table, codes, certainty_threshold=self.certainty_threshold,
                              max_minimal_attributes=self.max_rule_attributes)
        block_of: dict[object, int] = {}
        blocks: list[RuleSet] = []
        generated_per_block: list[int] = []
        self.library_blocks_: list[list[int]] = []
        for reduct in self.reducts_:
            ids = []
            # Objects without a rule reaching the certainty threshold would only add rules that the
            # certainty filter drops, hence possible_rules=False.
            for key, block in inducer.blocks(reduct, minimal=self.minimal_rules, possible_rules=False):
                if key not in block_of:
                    block_of[key] = len(blocks)
                    blocks.append(block.filter(self.certainty_threshold, self.coverage_threshold))
                    generated_per_block.append(len(block))
                ids.append(block_of[key])
            self.library_blocks_.append(ids)
        self._compile(blocks, m, n, n_classes)
        generated = [sum(generated_per_block[b] for b in ids) for ids in self.library_blocks_]
        kept_rules = [sum(len(blocks[b]) for b in ids) for ids in self.library_blocks_]
        rule_kinds = ["minimal" if self.minimal_rules and len(r) <= self.max_rule_attributes else "elementary"
                      for r in self.reducts_]

        self._train = table
        self._train_codes = codes
        used = sorted({a for r in self.reducts_ for a in r}) or list(range(m))
        self._used = np.array(used, dtype=np.int64)
        self._prior = np.bincount(codes, minlength=n_classes) / n
        self.report_ = {
            "reduct_method": found.method,
            "reduct_kind": self.reduct_kind,
            "reducts_found": len(candidates),
            "reducts_truncated": found.truncated,
            "reducts_kept": len(self.reducts_),
            "accuracy_filter_relaxed": relaxed,
            "core": [names[a] for a in found.core],
            "libraries": [
                {"reduct": [names[a] for a in r], "accuracy": acc, "rules_generated": g, "rules_kept": k,
                 "rule_kind": kind}
                for r, acc, g, k, kind in zip(self.reducts_, self.reduct_accuracy_, generated, kept_rules, rule_kinds)
            ],
            "distinct_rules": len(self.rules_),
        }
        return self

    def _compile(self, blocks: list[RuleSet], m: int, n: int, n_classes: int) -> None:
        n_lib = len(self.library_blocks_)
        nonempty = [b for b in blocks if len(b)]
        # The inducer worked on class codes; rules report the original labels.
        self.rules_ = replace(concat(nonempty), classes=self.classes_) if nonempty else empty_ruleset(
            m, n, self.classes_)
        rules = self.rules_
        rule_block = np.repeat(np.arange(len(blocks)), [len(b) for b in blocks])
        incidence = np.zeros((len(blocks), n_lib), dtype=bool)
        for lib, ids in enumerate(self.library_blocks_):
            incidence[ids, lib] = True
        if self.vote == "count":
            vote_weight = np.ones(len(rules))
        elif self.vote == "support":
            vote_weight = rules.support.astype(np.float64)
        else:
            vote_weight = rules.certainty * rules.coverage
        partial_weight = rules.certainty * rules.coverage

        conditions = rules.conditions
        dont_care = conditions == DONT_CARE
        n_values = np.array([int(conditions[:, a].max(initial=-1)) + 1 for a in range(m)], dtype=np.int64)
        allow = []
        for a in range(m):
            rows = [(conditions[:, a] == v) | dont_care[:, a] for v in range(n_values[a])] + [dont_care[:, a]]
            allow.append(np.packbits(np.array(rows, dtype=bool).reshape(len(rows), -1), axis=1))
        value_offset = np.concatenate([[0], np.cumsum(n_values)])

        partial = None
        if value_offset[-1] * n_lib * n_classes <= self.partial_table_limit:
            # partial[offset_a + v, lib * C + c] = sum of certainty x coverage / length over the rules of
            # class c in library lib that test a = v: the weight one satisfied condition earns.
            partial = np.zeros((int(value_offset[-1]), n_lib * n_classes))
            rule_ids, attrs = np.nonzero(~dont_care)
            rows = value_offset[attrs] + conditions[rule_ids, attrs]
            share = partial_weight[rule_ids] / np.maximum(rules.lengths[rule_ids], 1)
            for lib in range(n_lib):
                inside = incidence[rule_block[rule_ids], lib]
                cols = lib * n_classes + rules.decision[rule_ids[inside]]
                np.add.at(partial, (rows[inside], cols), share[inside])
        self._compiled = _Compiled(rule_block=rule_block, incidence=incidence, vote_weight=vote_weight,
                                   partial_weight=partial_weight, allow=allow, value_offset=value_offset,
                                   partial=partial)

    def library(self, index: int) -> RuleSet:
        """The filtered rule library of one kept reduct (``reducts_[index]``)."""
        ids = np.flatnonzero(self._compiled.incidence[self._compiled.rule_block, index])
        return self.rules_.subset(ids)

    # --- prediction ------------------------------------------------------------------------------

    def _vector(self, x: np.ndarray) -> np.ndarray:
        if not hasattr(self, "_compiled"):
            raise RuntimeError("call fit() before rank()")
        vector = np.asarray(x)
        if vector.shape != (len(self.attribute_names_),):
            raise ValueError(f"a test vector has {len(self.attribute_names_)} codes, got shape {vector.shape}")
        vector = vector.astype(np.int64)
        if vector.min(initial=0) < UNKNOWN:
            raise ValueError("test codes must be non-negative, or -1 for unknown")
        return vector

    def _fired(self, vector: np.ndarray) -> np.ndarray:
        """Ids of the rules whose every condition the vector satisfies (unknown answers satisfy none)."""
        c = self._compiled
        u = len(self.rules_)
        if u == 0:
            return np.zeros(0, dtype=np.int64)
        bits = None
        for a, table in enumerate(c.allow):
            v = int(vector[a])
            row = table[v] if 0 <= v < table.shape[0] - 1 else table[-1]  # unknown / unseen value: don't-care only
            bits = row if bits is None else bits & row
        return np.flatnonzero(np.unpackbits(bits, count=u))

    def _partial_table(self, vector: np.ndarray, fired: np.ndarray) -> np.ndarray:
        """(libraries, classes): partial-match weight of the rules that did not fire."""
        c = self._compiled
        n_lib, n_classes = len(self.library_blocks_), self.classes_.size
        rules = self.rules_
        if c.partial is not None:
            known = [a for a in range(vector.size)
                     if 0 <= vector[a] < c.value_offset[a + 1] - c.value_offset[a]]
            rows = c.value_offset[known] + vector[known]
            total = c.partial[rows].sum(axis=0).reshape(n_lib, n_classes)
            if fired.size:  # a fired rule satisfied all its conditions: it earned its full partial weight
                libs, cls, w = self._spread(fired, c.partial_weight[fired])
                np.subtract.at(total, (libs, cls), w)
            return np.maximum(total, 0.0)
        # Fallback when the precomputed table would be too large: match every rule.
        probe = np.where(vector == UNKNOWN, _NEVER, vector)
        satisfied = (rules.conditions == probe).sum(axis=1)
        weight = c.partial_weight * satisfied / np.maximum(rules.lengths, 1)
        weight[fired] = 0.0
        per_block = np.zeros((c.incidence.shape[0], n_classes))
        np.add.at(per_block, (c.rule_block, rules.decision), weight)
        return c.incidence.T.astype(np.float64) @ per_block

    def _spread(self, rule_ids: np.ndarray, weight: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(library, class, weight) for every library that holds each rule."""
        c = self._compiled
        inside = c.incidence[c.rule_block[rule_ids]]  # (rules, libraries)
        r, libs = np.nonzero(inside)
        return libs, self.rules_.decision[rule_ids[r]], weight[r]

    def rank(self, x: np.ndarray) -> RoughSetPrediction:
        """Every class ranked for one test vector (codes, -1 = unknown); see the module docstring."""
        vector = self._vector(x)
        c = self._compiled
        n_lib, n_classes = len(self.library_blocks_), self.classes_.size

        fired = self._fired(vector)
        votes = np.zeros((n_lib, n_classes))
        if fired.size:
            libs, cls, w = self._spread(fired, c.vote_weight[fired])
            np.add.at(votes, (libs, cls), w)
        partial = self._partial_table(vector, fired)
        by_rules, by_partial = np.zeros(n_classes), np.zeros(n_classes)
        if n_lib:
            by_rules = _shares(votes).mean(axis=0)
            by_partial = _shares(partial).mean(axis=0)

        used = self._used
        asked = vector[used] != UNKNOWN
        similarity = np.zeros(n_classes)
        if asked.any():
            agree = (self._train[:, used] == vector[used]) & asked
            np.maximum.at(similarity, self._train_codes, agree.sum(axis=1) / asked.sum())

        # Rounded keys: sums taken in different orders must not break ties that class order should.
        keys = [np.round(v, _TIE_DECIMALS) for v in (by_rules, by_partial, similarity, self._prior)]
        order = np.lexsort((np.arange(n_classes), *(-k for k in reversed(keys))))
        levels = (("rules", by_rules), ("partial", by_partial), ("nearest", similarity), ("prior", self._prior))
        score_basis, score = next(((name, s) for name, s in levels if s.max(initial=0) > 0), levels[-1])
        basis = np.select([by_rules > 0, by_partial > 0, similarity > 0], ["rules", "partial", "nearest"], "prior")

        position = np.empty(n_classes, dtype=np.int64)
        position[order] = np.arange(n_classes)
        shares = _shares(votes)
        spoke = votes.sum(axis=1) > 0
        # Each library's top class; ties go to the class ranked higher overall.
        top = shares >= shares.max(axis=1, initial=0, keepdims=True) - 1e-12
        winner_codes = np.argmin(np.where(top, position[None, :], n_classes), axis=1)[spoke]
        winners = iter(winner_codes.tolist())
        library_winners = tuple(_py(self.classes_[next(winners)]) if s else None for s in spoke.tolist())
        majority, majority_votes = None, 0
        if winner_codes.size:
            counts = np.bincount(winner_codes, minlength=n_classes)
            best = np.flatnonzero(counts == counts.max())
            code = int(best[np.argmin(position[best])])
            majority, majority_votes = _py(self.classes_[code]), int(counts[code])

        holding = c.incidence[c.rule_block[fired]] if fired.size else np.zeros((0, n_lib), dtype=bool)
        fired_ids = tuple(fired[holding[:, lib]] for lib in range(n_lib))
        return RoughSetPrediction(
            classes=self.classes_[order], scores=np.clip(score[order], 0.0, 1.0), basis=basis[order],
            score_basis=score_basis, votes=votes, library_winners=library_winners, majority=majority,
            majority_votes=majority_votes, fired=fired_ids,
        )

    def rank_many(self, X: np.ndarray) -> list[RoughSetPrediction]:
        table = np.asarray(X)
        if table.ndim != 2:
            raise ValueError(f"rank_many takes a 2-D array of test vectors, got shape {table.shape}")
        return [self.rank(row) for row in table]

    # --- explanations ----------------------------------------------------------------------------

    def rule_dicts(self, rule_ids: Sequence[int] | np.ndarray) -> list[dict]:
        """Rules by id as dicts {conditions: {name: code}, decision, support, strength, certainty, coverage}."""
        ids = np.asarray(rule_ids, dtype=np.int64)
        return self.rules_.subset(ids).as_dicts(self.attribute_names_)

    def explain(self, prediction: RoughSetPrediction, label: object) -> list[dict]:
        """The fired rules that voted for one class, each with the libraries (reducts) that hold it."""
        matches = np.flatnonzero(self.classes_ == label)
        if matches.size == 0:
            raise ValueError(f"unknown class {label!r}")
        code = int(matches[0])
        holders: dict[int, list[int]] = {}
        for lib, ids in enumerate(prediction.fired):
            for rule in ids[self.rules_.decision[ids] == code]:
                holders.setdefault(int(rule), []).append(lib)
        out = []
        for rule, libs in sorted(holders.items()):
            entry = self.rule_dicts([rule])[0]
            entry["libraries"] = libs
            entry["reducts"] = [[self.attribute_names_[a] for a in self.reducts_[lib]] for lib in libs]
            out.append(entry)
        return out
