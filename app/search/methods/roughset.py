"""``roughset``: the thesis's rough-set criminal identification, section 3.3.3.4, on the rough-set engine.

Every stored training view is one object of the information system (Table 3.3.14), its decision the
described person, its attributes the Table 3.3.10 codes (age and height as Table 3.3.2 bands). Persons
without training views are not classes, so this method cannot rank them: they are counted in
``stats["not_rankable"]``, and the evaluation counts a missing true person as a false negative.
Training grows linearly with the views: exact reducts up to 2,000 distinct views, above that
near-reducts from a seeded sample (docs/roughset.md, ``app.roughset.engine``); rules and their counts
always over every view. Ranking, scores and the fusion of several witnesses: docs/search.md (roughset).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from app import vocabulary as vocab
from app.search.gallery import (
    ATTRIBUTE_KEYS,
    FACIAL_KEYS,
    EncodedDescription,
    Gallery,
    TrainingViews,
    age_bands_of,
    height_bands_of,
)
from app.search.methods.base import Method, Ranking, check_arguments, top_k_order

MAX_RULES_SHOWN = 5


def encode_views(views: TrainingViews) -> np.ndarray:
    """(v, 10) int64 information-system rows of training views, -1 = unknown."""
    X = np.empty((len(views), len(ATTRIBUTE_KEYS)), dtype=np.int64)
    X[:, 0] = views.gender
    X[:, 1] = age_bands_of(views.age)
    X[:, 2] = height_bands_of(views.height)
    X[:, 3:] = np.where(views.codes > 0, views.codes, -1)
    return X


def encode_description(d: EncodedDescription, trusted: frozenset[str] | None = None) -> np.ndarray:
    """One description as an information-system row; attributes outside ``trusted`` become unknown.
    A range stands by the band of its middle here; ``encode_alternatives`` gives every band it covers."""
    return encode_alternatives(d, trusted, every_band=False)[0]


# A range covering many bands on both age and height: at most this many rows are ranked for it.
MAX_ALTERNATIVES = 64


def encode_alternatives(d: EncodedDescription, trusted: frozenset[str] | None = None, *,
                        every_band: bool = True) -> list[np.ndarray]:
    """The information-system rows a description stands for: one per combination of the Table 3.3.2
    bands its age and height ranges cover (an exact answer is one band), so a range that covers several
    bands matches the rules of any of them."""
    x = np.full(len(ATTRIBUTE_KEYS), -1, dtype=np.int64)
    if d.gender >= 0:
        x[0] = d.gender
    for j in range(len(FACIAL_KEYS)):
        if d.codes[j] > 0:
            x[3 + j] = int(d.codes[j])
    options: list[list[int]] = []
    for i, key in ((1, "age"), (2, "height_cm")):
        said = d.bounds(key)
        if said is None or (trusted is not None and key not in trusted):
            options.append([-1])
        elif every_band:
            options.append(vocab.bands_of_range(key, *said))
        else:
            middle = (said[0] + said[1]) / 2
            options.append([vocab.age_band(middle) if key == "age" else vocab.height_band(middle)])
    if trusted is not None:
        for i, key in enumerate(ATTRIBUTE_KEYS):
            if key not in trusted:
                x[i] = -1
    rows = []
    for age in options[0]:
        for height in options[1]:
            row = x.copy()
            row[1], row[2] = age, height
            rows.append(row)
    return rows[:MAX_ALTERNATIVES]


def vote_shares(table: np.ndarray) -> np.ndarray:
    """Each library's votes as shares of its fired rules: (libraries, classes) rows divided by their sum,
    a library no rule fired in staying zero. Their mean over the libraries ranks a witness's persons."""
    total = table.sum(axis=1, keepdims=True)
    return np.divide(table, total, out=np.zeros_like(table, dtype=np.float64), where=total > 0)


class RoughSetMethod(Method):
    name = "roughset"
    description = ("Thesis section 3.3.3.4: rough-set reducts and rule libraries trained on the stored witness "
                   "views, persons ranked by rule votes (only persons with training views).")
    learned = True
    label = "Rules learned from past witness descriptions"
    how_it_works = ("From stored descriptions that witnesses gave of known persons, the system learns short rules "
                    "such as \"a witness who says this eye shape and this age range described this person\". "
                    "The rules that hold for this witness's answers vote for persons. Only persons with stored "
                    "witness descriptions can be ranked; the others are listed as not ranked.")
    score_meaning = ("The share of the matching rules that vote for this person, averaged over the rule sets; "
                     "a person no rule votes for is ordered by partial matches.")

    def __init__(self, **classifier_options: Any):
        self.classifier_options = classifier_options
        self._classifier = None
        self._class_ids = np.zeros(0, np.int64)
        self.training_size = 0
        self._fit_called = False
        self._unrankable: tuple[Gallery, np.ndarray] | None = None

    @property
    def fitted(self) -> bool:
        return self._fit_called

    def fit(self, gallery: Gallery, views: TrainingViews) -> None:
        # The engine, imported here so the search loads without it.
        from app.roughset import RoughSetClassifier

        self._fit_called = True
        self._unrankable = None
        self.training_size = len(views)
        if len(views) == 0:
            self._classifier = None
            self._class_ids = np.zeros(0, np.int64)
            return
        classifier = RoughSetClassifier(**self.classifier_options)
        classifier.fit(encode_views(views), views.person, list(ATTRIBUTE_KEYS))
        self._classifier = classifier
        # Classes are gallery rows at training time; keep their ids so a later gallery maps them back.
        self._class_ids = gallery.ids[np.asarray(classifier.classes_, dtype=np.int64)]

    @property
    def classifier(self) -> Any:
        """The fitted rough-set engine (``RoughSetClassifier``); None before ``fit`` or without training views."""
        return self._classifier

    def unrankable(self, gallery: Gallery) -> tuple[np.ndarray, str]:
        """Persons with no training view are no class of the rough-set model: it cannot rank them. Kept
        per gallery (a gallery is never changed, only replaced): a million ids are not compared per search."""
        cached = self._unrankable
        if cached is None or cached[0] is not gallery:
            cached = self._unrankable = (gallery, np.setdiff1d(gallery.ids, self._class_ids))
        return cached[1], "no stored witness descriptions of this person, so the learned rules cannot rank them"

    @property
    def report(self) -> dict[str, Any]:
        return dict(self._classifier.report_) if self._classifier is not None else {}

    def rank(self, gallery: Gallery, descriptions: Sequence[EncodedDescription], *, limit: int = 30,
             trusted: Sequence[str] | None = None, threshold: float | None = None) -> Ranking:
        descriptions, trusted_set = check_arguments(descriptions, limit, trusted, threshold)
        if not self._fit_called:
            raise RuntimeError("roughset is not fitted: call fit(gallery, views) first")
        n = len(gallery)
        clf = self._classifier
        if clf is None:
            return Ranking(self.name, np.zeros(0, np.int64), np.zeros(0), [],
                           {"candidates": 0, "not_rankable": n, "note": "no training views"},
                           np.zeros(0, np.int64))
        classes = np.asarray(clf.classes_)
        n_classes = len(classes)
        rows = gallery.index_of(self._class_ids)  # gallery row of each class, -1 if gone
        rule_share = np.zeros(n_classes)
        position = np.zeros(n_classes)
        score = np.zeros(n_classes)
        predictions = []
        for d in descriptions:
            # One row per band combination a range covers; each class keeps its best (a range matches
            # any of its bands).
            alternatives = []
            share_d = np.full(n_classes, -np.inf)
            position_d = np.full(n_classes, np.inf)
            score_d = np.full(n_classes, -np.inf)
            for x in encode_alternatives(d, trusted_set):
                pred = clf.rank(x)
                alternatives.append((x, pred))
                order = np.searchsorted(classes, pred.classes)  # class index of each ranked position
                share = vote_shares(pred.votes).mean(axis=0) if pred.votes.size else np.zeros(n_classes)
                share_d = np.maximum(share_d, share)
                at = np.empty(n_classes)
                at[order] = np.arange(n_classes)
                position_d = np.minimum(position_d, at)
                scored = np.empty(n_classes)
                scored[order] = pred.scores
                score_d = np.maximum(score_d, scored)
            predictions.append((d, alternatives))
            rule_share += share_d
            position += position_d
            score += score_d
        w = len(descriptions)
        rule_share /= w
        position /= w
        score /= w
        present = np.flatnonzero(rows >= 0)
        if threshold is not None:
            present = present[score[present] >= float(threshold)]
        chosen = present[top_k_order([-rule_share[present], position[present]], limit)]
        explanations = [self._explain(int(c), classes[c], predictions, float(rule_share[c])) for c in chosen]
        stats = {
            "candidates": int(len(present)),
            "not_rankable": int(n - np.count_nonzero(rows >= 0)),
            "libraries": len(clf.reducts_),
            "reducts": [[clf.attribute_names_[a] for a in r] for r in clf.reducts_],
            "fired_rules": [int(sum(len(f) for _x, pred in alts for f in pred.fired)) for _d, alts in predictions],
            "score_basis": [alts[0][1].score_basis for _d, alts in predictions],
            "majority": [None if alts[0][1].majority is None
                         else int(rows[np.searchsorted(classes, alts[0][1].majority)]) for _d, alts in predictions],
            "band_alternatives": [len(alts) for _d, alts in predictions],
        }
        return Ranking(self.name, rows[chosen].astype(np.int64), score[chosen], explanations, stats, rows[present])

    def _explain(self, c: int, label: Any, predictions, fused_share: float) -> dict[str, Any]:
        clf = self._classifier
        witnesses = []
        for d, alternatives in predictions:
            # The band combination under which this person ranked best (a range: any band it covers).
            x, pred = min(alternatives, key=lambda a: int(np.flatnonzero(a[1].classes == label)[0]))
            ranked_at = int(np.flatnonzero(pred.classes == label)[0])
            rules = clf.explain(pred, label)  # type: ignore[union-attr]
            tested: dict[str, int] = {}
            for rule in rules:
                # The rule fired on the WITNESS's answers: quote them as said, never the record's values.
                rule["said"] = {a: vocab.said_text(a, d.answer(a)) for a in rule["conditions"]}
                rule["text"] = " and ".join(f"{vocab.BY_KEY[a].label}: {rule['said'][a]}" for a in rule["conditions"])
                for attribute in rule["conditions"]:
                    tested[attribute] = tested.get(attribute, 0) + 1
            witnesses.append({
                "basis": str(pred.basis[ranked_at]),
                "score": float(pred.scores[ranked_at]),
                "rank": ranked_at + 1,
                "rules_voting": len(rules),
                "rules": rules[:MAX_RULES_SHOWN],
                "agreed": sorted(tested),
                "said": {a: vocab.said_text(a, d.answer(a)) for a in sorted(tested)},
                "contributions": {a: round(k / len(rules), 4) for a, k in sorted(tested.items())},
                "not_compared": {key: "unknown or not trusted" for key, v in zip(ATTRIBUTE_KEYS, x) if v < 0},
            })
        out: dict[str, Any] = witnesses[0] if len(witnesses) == 1 else {"witnesses": witnesses}
        out["rule_vote_share"] = round(fused_share, 6)
        return out
