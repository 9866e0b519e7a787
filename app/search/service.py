"""Searches against the stored records: the in-memory gallery, the learned models, and the audit of each search.

The gallery (every active record, as numpy columns) and each learned method's model are built from the
database and kept per process, keyed by the change stamps of persons and views (app.common.versions).
A search compares the stamps (two primary-key reads); when they moved it rebuilds before answering, so a
search right after an import already uses it. Retraining after a views change is also started in the
background; a model is swapped in only once completely trained, and concurrent searches wait for the one
training in progress instead of starting their own.
"""

from __future__ import annotations

import logging
import threading
import time
from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import Any

import numpy as np
from sqlalchemy import func, select
from sqlalchemy.orm import Session

from app import vocabulary as vocab
from app.common import gcwatch, versions
from app.common.periodic import Periodic
from app.persons.models import Person
from app.search.gallery import FACIAL_KEYS, GENDER_CODES, Gallery, TrainingViews, encode_description
from app.search.methods import METHODS, Method, Ranking, create_method
from app.views.models import TrainingView

log = logging.getLogger("app.search")

# Above this share of the gallery changed since the cached one, it is read in full instead of merged.
MERGE_LIMIT = 0.2
DISCLAIMER = ("Possible matches ranked by how well each record fits the witness's description. They are leads "
              "for an investigator to check, not identifications.")
_GALLERY_COLUMNS = (Person.id, Person.gender, Person.age, Person.height_cm) + tuple(
    getattr(Person, key) for key in FACIAL_KEYS)
_VIEW_COLUMNS = (TrainingView.person_id, TrainingView.condition, TrainingView.confidences) + tuple(
    getattr(TrainingView, key) for key in vocab.ATTRIBUTE_KEYS)


def load_gallery(session: Session, batch: int = 50_000) -> Gallery:
    """Every active record as columns, read in id order in batches (1,000,000 rows stay ~22 MB)."""
    parts: list[list[tuple]] = []
    last = 0
    while True:
        rows = session.execute(select(*_GALLERY_COLUMNS).where(Person.deleted_at.is_(None), Person.id > last)
                               .order_by(Person.id).limit(batch)).all()
        if not rows:
            break
        parts.append(rows)
        last = rows[-1][0]
    return _gallery_of([r for part in parts for r in part])


def load_changes(session: Session, since: int, limit: int) -> tuple[np.ndarray, Gallery] | None:
    """Records changed after persons counter ``since``: (every changed id, the changed ones still active).

    None when more than ``limit`` changed (a full load is then cheaper than merging)."""
    # No ORDER BY: SQLite would then walk the primary key instead of the change_version index.
    rows = session.execute(select(*_GALLERY_COLUMNS, Person.deleted_at).where(Person.change_version > since)
                           .limit(limit + 1)).all()
    rows.sort(key=lambda r: r[0])
    if len(rows) > limit:
        return None
    changed = np.fromiter((r[0] for r in rows), dtype=np.int64, count=len(rows))
    return changed, _gallery_of([r[:-1] for r in rows if r[-1] is None])


def _gallery_of(rows: Sequence[Sequence[Any]]) -> Gallery:
    n = len(rows)
    ids = np.fromiter((r[0] for r in rows), dtype=np.int64, count=n)
    gender = np.fromiter((GENDER_CODES.get(r[1], -1) if r[1] else -1 for r in rows), dtype=np.int8, count=n)
    age = np.fromiter((-1 if r[2] is None else r[2] for r in rows), dtype=np.int16, count=n)
    height = np.fromiter((np.nan if r[3] is None else r[3] for r in rows), dtype=np.float32, count=n)
    codes = np.zeros((n, len(FACIAL_KEYS)), dtype=np.int8, order="F")
    for j in range(len(FACIAL_KEYS)):
        codes[:, j] = np.fromiter((r[4 + j] or 0 for r in rows), dtype=np.int8, count=n)
    return Gallery.from_arrays(ids=ids, gender=gender, age=age, height=height, codes=codes)


def load_views(session: Session, gallery: Gallery) -> TrainingViews:
    """The live training views of live persons, encoded against ``gallery``'s rows."""
    rows = session.execute(select(*_VIEW_COLUMNS).join(Person, Person.id == TrainingView.person_id)
                           .where(TrainingView.deleted_at.is_(None), Person.deleted_at.is_(None))
                           .order_by(TrainingView.id)).all()
    if not rows:
        return TrainingViews.empty()
    person_rows = gallery.index_of(np.array([r[0] for r in rows], dtype=np.int64))
    keep = person_rows >= 0
    descriptions = [dict(zip(vocab.ATTRIBUTE_KEYS, r[3:], strict=True)) for r, k in zip(rows, keep, strict=True) if k]
    conditions = [r[1] for r, k in zip(rows, keep, strict=True) if k]
    confidences = [{key: value for key, value in (r[2] or {}).items() if key in vocab.ATTRIBUTE_KEYS}
                   for r, k in zip(rows, keep, strict=True) if k]
    return TrainingViews.from_descriptions(person_rows[keep], descriptions, conditions, confidences)


@dataclass
class Model:
    method: Method
    persons_stamp: tuple[int, str]
    views_stamp: tuple[int, str]
    n_views: int
    train_seconds: float

    @property
    def version(self) -> str:
        return f"p{self.persons_stamp[0]}-v{self.views_stamp[0]}"


class SearchEngine:
    """Per-process cache of the gallery and of each method's trained model."""

    def __init__(self) -> None:
        self._gallery: Gallery | None = None
        self._gallery_stamp: tuple[int, str] | None = None
        self._gallery_lock = threading.Lock()
        self._models: dict[str, Model] = {}
        self._model_locks = {name: threading.Lock() for name in METHODS}
        self.trainings: list[Model] = []  # models trained in this process since the last drain (for the log)
        self.full_loads = 0  # galleries read in full (the rest were merged from changed records)

    def clear(self) -> None:
        """Forget the cached gallery and models (tests whose database state is rolled back between them)."""
        with self._gallery_lock:
            self._gallery, self._gallery_stamp = None, None
            self._models.clear()

    def gallery(self, session: Session, stamp: tuple[int, str] | None = None) -> tuple[Gallery, tuple[int, str]]:
        """The gallery as of the persons counter now (or ``stamp``, just read): merged from the changed
        records when the counter moved forward (``persons.change_version``), read in full the first time
        or when much changed."""
        stamp = stamp or versions.current(session, versions.PERSONS)
        if self._gallery is not None and self._gallery_stamp == stamp:
            return self._gallery, stamp
        with self._gallery_lock:
            if self._gallery is None or self._gallery_stamp != stamp:
                started = time.perf_counter()
                gallery = self._refreshed(session, stamp)
                how = "merged" if gallery is not None else "loaded"
                if gallery is None:
                    gallery = load_gallery(session)
                    self.full_loads += 1
                self._gallery, self._gallery_stamp = gallery, stamp
                log.info("gallery %s: %d records in %.3f s", how, len(gallery), time.perf_counter() - started)
                if how == "loaded":  # (a merge after edits builds a few arrays, not worth a full collection)
                    gcwatch.settle()
        return self._gallery, stamp  # type: ignore[return-value]

    def _refreshed(self, session: Session, stamp: tuple[int, str]) -> Gallery | None:
        """The cached gallery with the records changed since its counter merged in; None = load in full.

        Every writer in the app sets ``change_version`` (app.persons.service); the count check catches
        rows written around it (SQL by hand), and then the gallery is read in full."""
        if self._gallery is None or self._gallery_stamp is None or stamp[0] <= self._gallery_stamp[0]:
            return None
        old = self._gallery
        changes = load_changes(session, self._gallery_stamp[0], max(1_000, int(MERGE_LIMIT * len(old))))
        if changes is None:
            return None
        merged = old.replaced(*changes)
        active = session.scalar(select(func.count()).select_from(Person).where(Person.deleted_at.is_(None)))
        return merged if active == len(merged) else None

    def model(self, session: Session, name: str) -> Model:
        return self.prepared(session, name)[0]

    def prepared(self, session: Session, name: str) -> tuple[Model, Gallery]:
        """Method ``name``'s model and the gallery, both current (one read of the change counters)."""
        if name not in METHODS:
            raise ValueError(f"unknown method {name!r}; known methods: {', '.join(METHODS)}")
        stamps = versions.current_all(session)
        gallery, persons_stamp = self.gallery(session, stamps[versions.PERSONS])
        return self._model(session, name, gallery, persons_stamp, stamps[versions.VIEWS]), gallery

    def _model(self, session: Session, name: str, gallery: Gallery, persons_stamp: tuple[int, str],
               views_stamp: tuple[int, str]) -> Model:
        current = self._models.get(name)
        if current is not None and current.persons_stamp == persons_stamp and current.views_stamp == views_stamp:
            return current
        with self._model_locks[name]:  # one training at a time per method; the others wait for it
            current = self._models.get(name)
            if current is not None and current.persons_stamp == persons_stamp and current.views_stamp == views_stamp:
                return current
            if current is not None and self._still_valid(session, current, persons_stamp, views_stamp):
                # Only records without training views changed: the model learned nothing from them.
                current = replace(current, persons_stamp=persons_stamp)
                self._models[name] = current
                return current
            started = time.perf_counter()
            method = create_method(name)
            views = load_views(session, gallery) if method.learned else TrainingViews.empty()
            method.fit(gallery, views)
            model = Model(method, persons_stamp, views_stamp, len(views), time.perf_counter() - started)
            self._models[name] = model  # swapped in only now, complete
            gcwatch.settle()
            if method.learned:
                self.trainings.append(model)
                log.info("%s trained on %d views in %.2f s", name, len(views), model.train_seconds)
            return model

    @staticmethod
    def _still_valid(session: Session, model: Model, persons_stamp: tuple[int, str],
                     views_stamp: tuple[int, str]) -> bool:
        """True when the views are unchanged and no record changed since the model's persons counter
        has a training view: a model learns from the records of viewed persons only (ids, not rows)."""
        if model.views_stamp != views_stamp or persons_stamp[0] <= model.persons_stamp[0]:
            return False
        touched = session.scalar(select(Person.id).join(TrainingView, TrainingView.person_id == Person.id)
                                 .where(Person.change_version > model.persons_stamp[0]).limit(1))
        return touched is None

    def drain_trainings(self) -> list[Model]:
        done, self.trainings = self.trainings, []
        return done

    def prepare_in_background(self, session_factory, names: Sequence[str]) -> threading.Thread:  # noqa: ANN001
        """Gallery and models of methods ``names`` made current on a thread with its own read session:
        the learned ones after a views change, every one as a server process starts (so its first
        searches do not wait for a gallery read and a training)."""

        def work() -> None:
            session = session_factory()
            try:
                for name in names:
                    self.model(session, name)
                    session.rollback()  # a fresh snapshot for the next one; nothing is held meanwhile
            except Exception:  # noqa: BLE001 - a search will retry the training and report any error
                log.exception("background preparation of %s failed", ", ".join(names))
            finally:
                session.close()

        thread = threading.Thread(target=work, name="prepare-search", daemon=True)
        thread.start()
        return thread

    def stale(self, session: Session) -> tuple[bool, list[str]]:
        """(whether the gallery, which methods' models) a search would rebuild now; only what this
        process holds: the quickest model to train first. Reads nothing while it holds nothing."""
        if self._gallery is None and not self._models:
            return False, []
        stamps = versions.current_all(session)
        gallery = self._gallery is not None and self._gallery_stamp != stamps[versions.PERSONS]
        held = sorted(self._models.values(), key=lambda model: model.train_seconds)
        return gallery, [model.method.name for model in held if model.persons_stamp != stamps[versions.PERSONS]
                         or model.views_stamp != stamps[versions.VIEWS]]

    def follow_changes(self, session_factory, interval: float) -> ChangeFollower:  # noqa: ANN001
        """Rebuilds on a thread what this process holds when another process changed the data
        (FINDINGS.md B16)."""
        return ChangeFollower(self, session_factory, interval).start()

    def retrain_in_background(self, session_factory) -> threading.Thread:  # noqa: ANN001
        """After a views change: every learned method retrained off the request."""
        return self.prepare_in_background(session_factory, [name for name, factory in METHODS.items()
                                                            if getattr(factory, "learned", False)])


class ChangeFollower(Periodic):
    """Keeps this process's gallery and models current, off the request path.

    A change made through one server process (an import, an edit) is seen by the others only when a
    search there compares the change counters, and that search then waits for the gallery read and the
    training, with every other search of that process queued behind it: 1-4 s after a 100,000-record
    import (FINDINGS.md B16). This thread reads the counters every ``interval`` seconds and rebuilds at
    once what the process holds and is stale: the gallery, and each model it has built (at its warm-up
    or for a search), the quickest to train first. A model it never built is left to the first search
    that asks for it. Searches still never answer from stale data: one that arrives during a rebuild
    waits for it, as before.
    """

    thread_name = "follow-changes"
    join_seconds = 2.0  # stop() does not wait out a training: the thread only reads, and is a daemon

    def __init__(self, engine: SearchEngine, session_factory, interval: float):  # noqa: ANN001
        super().__init__(interval)
        self.engine, self.session_factory = engine, session_factory
        self.rebuilds = 0  # rounds that found something stale and rebuilt it (tests and the log)
        self._failing = False

    def round(self) -> None:
        try:
            self.follow()
            self._failing = False
        except Exception:  # noqa: BLE001 - the database down now is tried again next round
            if not self._failing:  # logged once per outage, not every round
                log.warning("following data changes failed; retrying every %.1f s", self.interval,
                            exc_info=True)
            self._failing = True

    def follow(self) -> list[str]:
        """One round: what it rebuilt ("gallery" and method names)."""
        session = self.session_factory()
        try:
            gallery, stale = self.engine.stale(session)
            session.rollback()
            if gallery:
                self.engine.gallery(session)
                session.rollback()
            for name in stale:
                self.engine.model(session, name)
                session.rollback()  # a fresh snapshot for the next one; nothing is held meanwhile
        finally:
            session.close()
        rebuilt = (["gallery"] if gallery else []) + stale
        if rebuilt:
            self.rebuilds += 1
            log.info("rebuilt after a data change, before a search needed it: %s", ", ".join(rebuilt))
        return rebuilt


ENGINE = SearchEngine()


@dataclass
class SearchOutcome:
    method: str
    ranking: Ranking
    gallery: Gallery
    model: Model


def run(session: Session, method: str, descriptions: Sequence[dict[str, Any]],
        confidences: Sequence[dict[str, str]] | None, conditions: Sequence[str | None] | None, *, limit: int,
        trusted: Sequence[str] | None, threshold: float | None) -> SearchOutcome:
    model, gallery = ENGINE.prepared(session, method)
    encoded = [encode_description(d, (confidences or [None] * len(descriptions))[i],
                                  (conditions or [None] * len(descriptions))[i])
               for i, d in enumerate(descriptions)]
    ranking = model.method.rank(gallery, encoded, limit=limit, trusted=trusted, threshold=threshold)
    return SearchOutcome(method, ranking, gallery, model)


def methods() -> list[dict[str, Any]]:
    return [{"name": name, "description": factory.description, "learned": bool(getattr(factory, "learned", False))}
            for name, factory in METHODS.items()]
