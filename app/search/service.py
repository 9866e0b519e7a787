"""Searches against the stored records: the in-memory gallery, the learned models, and the audit of each search.

The gallery (every active record, as numpy columns) and each learned method's model are built from the
database and kept per process, keyed by the change stamps of persons and views (app.persons.versions).
A search compares the stamps (two primary-key reads); when the persons moved it merges the gallery before
answering, so a search right after an import already ranks it. A learned method's model behind the data
is retrained on a thread of its own (``search_training`` "background"): searches meanwhile answer from
the previous model and say so (``SearchOut.model.current``), or 503 with Retry-After before the first
one; a model is swapped in only once completely trained. "in_request": the search trains and waits.
"""

from __future__ import annotations

import logging
import math
import threading
import time
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from datetime import datetime
from typing import Any

import numpy as np
import pydantic_core
from sqlalchemy.orm import Session

from app import vocabulary as vocab
from app.audit.service import record
from app.auth.principal import Principal
from app.cases import service as cases
from app.persons import versions
from app.runtime import gcwatch
from app.runtime.periodic import Periodic
from app.common.types import utcnow
from app.config import get_settings
from app.db import get_read_sessionmaker
from app.errors import InvalidInput, ModelTraining, NotFound
from app.persons import repository as persons
from app.persons.service import out_fields, to_out
from app.search import readable, repository
from app.search.gallery import FACIAL_KEYS, GENDER_CODES, Gallery, TrainingViews, encode_description
from app.search.methods import METHODS, Method, Ranking, create_method, lineup_fillers
from app.search.schemas import CaseSearchIn, LineupIn, LineupOut, SearchIn, SearchRunOut
from app.views.models import as_said

log = logging.getLogger("app.search")

# Above this share of the gallery changed since the cached one, it is read in full instead of merged.
MERGE_LIMIT = 0.2
# A search before a learned method's first model answers 503 with Retry-After: the last training's pace,
# or this many seconds when nothing says it (or the estimate ran out), never more than the maximum.
RETRY_AFTER_UNKNOWN = 5
RETRY_AFTER_MAX = 600
DISCLAIMER = ("Possible matches ranked by how well each record fits the witness's description. They are leads "
              "for an investigator to check, not identifications.")


def load_gallery(session: Session, batch: int = 50_000) -> Gallery:
    """Every active record as columns, read in id order in batches (1,000,000 rows stay ~22 MB)."""
    parts: list[list[tuple]] = []
    last = 0
    while True:
        rows = repository.gallery_rows(session, last, batch)
        if not rows:
            break
        parts.append(rows)
        last = rows[-1][0]
    return _gallery_of([r for part in parts for r in part])


def load_changes(session: Session, since: int, limit: int) -> tuple[np.ndarray, Gallery] | None:
    """Records changed after persons counter ``since``: (every changed id, the changed ones still active).

    None when more than ``limit`` changed (a full load is then cheaper than merging)."""
    rows = repository.changed_rows(session, since, limit + 1)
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
    rows = repository.view_rows(session)
    if not rows:
        return TrainingViews.empty()
    person_rows = gallery.index_of(np.array([r[0] for r in rows], dtype=np.int64))
    keep = person_rows >= 0
    n_keys = len(vocab.ATTRIBUTE_KEYS)
    descriptions = []
    for r, k in zip(rows, keep, strict=True):
        if k:
            answers = dict(zip(vocab.ATTRIBUTE_KEYS, r[3:3 + n_keys], strict=True))
            answers["age"], answers["height_cm"] = as_said(answers["age"], r[3 + n_keys], answers["height_cm"],
                                                           r[4 + n_keys])
            descriptions.append(answers)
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
    trained_at: datetime = field(default_factory=utcnow)

    @property
    def version(self) -> str:
        return f"p{self.persons_stamp[0]}-v{self.views_stamp[0]}"

    def covers(self, persons_stamp: tuple[int, str], views_stamp: tuple[int, str]) -> bool:
        return self.persons_stamp == persons_stamp and self.views_stamp == views_stamp

    def not_older_than(self, persons_stamp: tuple[int, str], views_stamp: tuple[int, str]) -> bool:
        """Trained on data at least as new as these stamps (a thread's newer snapshot than a search's)."""
        return all(mine[0] > theirs[0] or mine == theirs
                   for mine, theirs in ((self.persons_stamp, persons_stamp), (self.views_stamp, views_stamp)))

    def described(self, current: bool) -> dict[str, Any]:
        """The model a search answered from (SearchOut.model)."""
        return {"version": self.version, "views": self.n_views, "trained_at": self.trained_at, "current": current}


@dataclass
class Training:
    """A learned method's training in this process: what GET /api/search/methods shows, and what a search
    that finds no model yet says (503, Retry-After). Guarded by ``SearchEngine._state_lock``."""

    queued_since: datetime | None = None  # a background training thread runs (or waits for the lock)
    running_since: datetime | None = None  # a training (of any thread) is loading views or fitting
    started: float = 0.0  # time.monotonic() of running_since
    views: int | None = None  # the views the running training learns from, once read
    expected_seconds: float | None = None  # its duration estimated from the last training
    again: bool = False  # data changed during the background training: it looks again after this one
    error: str | None = None  # why the last training failed; None once one succeeded
    failed_at: datetime | None = None
    last: tuple[int, float] | None = None  # (views, seconds) of the last training done in this process

    @property
    def since(self) -> datetime | None:
        times = [t for t in (self.queued_since, self.running_since) if t is not None]
        return min(times) if times else None


def _noun(name: str) -> str:
    return {"roughset": "rough-set model", "witness_model": "witness model"}.get(name, f"{name} model")


class SearchEngine:
    """Per-process cache of the gallery and of each method's trained model.

    ``training``: "background" or "in_request" (default: the setting ``search_training``, read at each
    search); ``sessions``: where background trainings get their read sessions (default the app's
    ``get_read_sessionmaker()``)."""

    def __init__(self, *, training: str | None = None, sessions=None) -> None:  # noqa: ANN001
        self._gallery: Gallery | None = None
        self._gallery_stamp: tuple[int, str] | None = None
        self._gallery_lock = threading.Lock()
        self._models: dict[str, Model] = {}
        self._model_locks = {name: threading.Lock() for name in METHODS}  # held for a whole training
        self._state_lock = threading.Lock()  # held for a few assignments, never across I/O
        self._trainings = {name: Training() for name in METHODS}
        self._training_mode = training
        self._sessions = sessions
        self.trainings: list[Model] = []  # models trained in this process since the last drain (for the log)
        self.full_loads = 0  # galleries read in full (the rest were merged from changed records)

    @property
    def training_mode(self) -> str:
        return self._training_mode or get_settings().search_training

    def clear(self) -> None:
        """Forget the cached gallery and models (tests whose database state is rolled back between them)."""
        with self._gallery_lock, self._state_lock:
            self._gallery, self._gallery_stamp = None, None
            self._models.clear()
            self._trainings = {name: Training() for name in METHODS}

    def gallery(self, session: Session, stamp: tuple[int, str] | None = None) -> tuple[Gallery, tuple[int, str]]:
        """The gallery as of the persons counter now (or ``stamp``, just read): merged from the changed
        records when the counter moved forward (``persons.change_version``), read in full the first time
        or when much changed."""
        stamp = stamp or versions.current(session, versions.PERSONS)
        gallery = self._gallery
        if gallery is not None and self._gallery_stamp == stamp:
            return gallery, stamp
        with self._gallery_lock:
            gallery = self._gallery
            if gallery is None or self._gallery_stamp != stamp:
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
        # The gallery of ``stamp``, not self._gallery: another thread (a training's own, older or newer
        # snapshot) may have swapped that since.
        return gallery, stamp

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
        return merged if repository.active_count(session) == len(merged) else None

    def model(self, session: Session, name: str, *, release: bool = False) -> Model:
        return self.prepared(session, name, release=release)[0]

    def prepared(self, session: Session, name: str, *, release: bool = False) -> tuple[Model, Gallery]:
        """Method ``name``'s model and the gallery, both current (one read of the change counters),
        training here and now if needed (waiting for a training in progress). ``release``: ``session``
        is the caller's own read session, whose snapshot is ended before a fit (a SQLite checkpoint
        waits for open readers, docs/findings.md B11)."""
        if name not in METHODS:
            raise ValueError(f"unknown method {name!r}; known methods: {', '.join(METHODS)}")
        stamps = versions.current_all(session)
        gallery, persons_stamp = self.gallery(session, stamps[versions.PERSONS])
        model = self._model(session, name, gallery, persons_stamp, stamps[versions.VIEWS], release=release)
        return model, gallery

    def for_search(self, session: Session, name: str) -> tuple[Model, Gallery, bool]:
        """(model, gallery, whether the model is of the current data) for a search.

        In the "background" training mode a learned method's search never waits for a training: when its
        model is behind the data, a training starts on a thread (or is marked due behind the one running)
        and the search answers from the previous model; with no model yet it raises ModelTraining (503).
        A previous model is ranked against the search's current gallery: the learned methods keep their
        persons by id, not by gallery row (RoughSetMethod._class_ids, WitnessModel._personal_ids, mapped
        with ``Gallery.index_of`` in ``rank``), so a record deleted since is not ranked and rows moved
        since are found where they are now."""
        factory = METHODS.get(name)
        if factory is None:
            raise ValueError(f"unknown method {name!r}; known methods: {', '.join(METHODS)}")
        if self.training_mode == "in_request" or not getattr(factory, "learned", False):
            model, gallery = self.prepared(session, name)
            return model, gallery, True
        stamps = versions.current_all(session)
        gallery, persons_stamp = self.gallery(session, stamps[versions.PERSONS])
        views_stamp = stamps[versions.VIEWS]
        current = self._models.get(name)
        if current is not None and current.not_older_than(persons_stamp, views_stamp):
            return current, gallery, True
        kept = self._kept(session, name, current, persons_stamp, views_stamp)
        if kept is not None:
            return kept, gallery, True
        self.train_in_background(name)
        if current is not None:
            return current, gallery, False
        raise self._not_ready(session, name)

    def _model(self, session: Session, name: str, gallery: Gallery, persons_stamp: tuple[int, str],
               views_stamp: tuple[int, str], *, release: bool = False) -> Model:
        current = self._models.get(name)
        if current is not None and current.covers(persons_stamp, views_stamp):
            return current
        with self._model_locks[name]:  # one training at a time per method; the others wait for it
            current = self._models.get(name)
            if current is not None and current.covers(persons_stamp, views_stamp):
                return current
            kept = self._kept(session, name, current, persons_stamp, views_stamp)
            if kept is not None:
                return kept
            return self._train(session, name, gallery, persons_stamp, views_stamp, release=release)

    def _kept(self, session: Session, name: str, current: Model | None, persons_stamp: tuple[int, str],
              views_stamp: tuple[int, str]) -> Model | None:
        """``current`` relabelled with ``persons_stamp`` when only records without training views changed
        since it was trained (it learned nothing from them); None when it must be retrained."""
        if current is None or not self._still_valid(session, current, persons_stamp, views_stamp):
            return None
        kept = replace(current, persons_stamp=persons_stamp)
        with self._state_lock:
            if self._models.get(name) is not current:  # a training swapped in a newer one meanwhile
                return self._models.get(name)
            self._models[name] = kept
        return kept

    def _train(self, session: Session, name: str, gallery: Gallery, persons_stamp: tuple[int, str],
               views_stamp: tuple[int, str], *, release: bool) -> Model:
        """A new model of method ``name`` from the views in ``session``, swapped in once complete (the
        caller holds the method's lock)."""
        started = time.perf_counter()
        method = create_method(name)
        if not method.learned:
            method.fit(gallery, TrainingViews.empty())
            model = Model(method, persons_stamp, views_stamp, 0, time.perf_counter() - started)
            with self._state_lock:
                self._models[name] = model
            return model
        state = self._trainings[name]
        with self._state_lock:
            state.running_since, state.started = utcnow(), time.monotonic()
            state.views, state.expected_seconds = None, None
        try:
            views = load_views(session, gallery)
            last = state.last or repository.last_training(session, name)
            with self._state_lock:
                state.views = len(views)
                if last is not None:  # the last training's seconds per view, for this many views
                    state.expected_seconds = last[1] * max(len(views), 1) / max(last[0], 1)
            if release:
                # The views are in memory: no read transaction stays open during the fit.
                repository.end_snapshot(session)
            method.fit(gallery, views)
        except BaseException as error:
            with self._state_lock:
                state.running_since = None
                state.error, state.failed_at = f"{type(error).__name__}: {error}", utcnow()
            raise
        model = Model(method, persons_stamp, views_stamp, len(views), time.perf_counter() - started)
        with self._state_lock:
            self._models[name] = model  # swapped in only now, complete
            state.running_since, state.error, state.failed_at = None, None, None
            state.last = (model.n_views, model.train_seconds)
            self.trainings.append(model)
        gcwatch.settle()
        log.info("%s trained on %d views in %.2f s", name, len(views), model.train_seconds)
        return model

    @staticmethod
    def _still_valid(session: Session, model: Model, persons_stamp: tuple[int, str],
                     views_stamp: tuple[int, str]) -> bool:
        """True when the views are unchanged and no record changed since the model's persons counter
        has a training view: a model learns from the records of viewed persons only (ids, not rows)."""
        if model.views_stamp != views_stamp or persons_stamp[0] <= model.persons_stamp[0]:
            return False
        return not repository.viewed_person_changed(session, model.persons_stamp[0])

    # -- background trainings ----------------------------------------------------------------------

    def train_in_background(self, name: str, sessions=None) -> threading.Thread | None:  # noqa: ANN001
        """Trains method ``name`` on the current data on a thread with read sessions of its own
        (``sessions``, default the engine's). When such a thread runs already it is told to look again
        once done (None then): the data may have changed after it read them."""
        with self._state_lock:
            state = self._trainings[name]
            if state.queued_since is not None:
                state.again = True
                return None
            state.queued_since = utcnow()
            thread = threading.Thread(target=self._train_until_current,
                                      args=(name, sessions or self._sessions or get_read_sessionmaker()),
                                      name=f"train-{name}", daemon=True)
        thread.start()
        return thread

    def _train_until_current(self, name: str, sessions) -> None:  # noqa: ANN001
        state = self._trainings[name]
        try:
            while True:  # a round whose data did not change reads the counters and ends
                with self._state_lock:
                    state.again = False
                session = sessions()
                try:
                    self.model(session, name, release=True)
                finally:
                    session.close()  # (ends its read transaction)
                with self._state_lock:
                    if not state.again:
                        state.queued_since = None
                        return
        except Exception as error:  # noqa: BLE001 - shown as failed; the next search starts it again
            log.exception("training %s in the background failed; the next search retries it", name)
            with self._state_lock:
                if state.error is None:  # (failed before its fit: reading the gallery or the counters)
                    state.error, state.failed_at = f"{type(error).__name__}: {error}", utcnow()
                state.queued_since = None

    def _not_ready(self, session: Session, name: str) -> ModelTraining:
        """The 503 of a search for method ``name`` before its first model: what runs, when to try again
        (the last training's pace, by any process, for this many views; else a few seconds)."""
        with self._state_lock:
            state = self._trainings[name]
            views, expected, error, last = state.views, state.expected_seconds, state.error, state.last
            started = state.started if state.running_since is not None else time.monotonic()
        if views is None:  # (the training thread has not read them yet)
            views = repository.view_count(session)
        if expected is None:
            last = last or repository.last_training(session, name)
            expected = None if last is None else last[1] * max(views, 1) / max(last[0], 1)
        retry = RETRY_AFTER_UNKNOWN
        if expected is not None:
            remaining = expected - (time.monotonic() - started)
            retry = min(math.ceil(remaining), RETRY_AFTER_MAX) if remaining > 0 else RETRY_AFTER_UNKNOWN
        message = (f"The {_noun(name)} is being trained on {views} views; try again in about {retry} s "
                   f"(the query method answers meanwhile).")
        if error is not None:
            message += f" Its last training failed ({error}) and is being retried."
        return ModelTraining(message, retry, {"method": name, "views": views, "last_error": error})

    def states(self, session: Session) -> list[dict[str, Any]]:
        """Each method's training state in this process (GET /api/search/methods), against the change
        counters now (one read)."""
        stamps = versions.current_all(session)
        out = []
        for name, factory in METHODS.items():
            learned = bool(getattr(factory, "learned", False))
            entry: dict[str, Any] = {"name": name, "description": factory.description, "learned": learned,
                                     "label": factory.label, "how_it_works": factory.how_it_works,
                                     "score_meaning": factory.score_meaning}
            with self._state_lock:
                model, state = self._models.get(name), replace(self._trainings[name])
            if not learned:  # (nothing to train: built in the search that needs it)
                entry.update(state="ready", status="ready", stale=False)
            else:
                persons_stamp, views_stamp = stamps[versions.PERSONS], stamps[versions.VIEWS]
                behind = (model is not None and not model.not_older_than(persons_stamp, views_stamp)
                          and not self._still_valid(session, model, persons_stamp, views_stamp))
                running = state.since is not None
                if model is None and not running and state.error is None and self.training_mode == "background":
                    self.train_in_background(name)  # asked before any search: a newly started process warms up
                    running = True
                status = ("training" if running else "failed" if state.error
                          else "ready" if model else "not_trained")
                stale = running or behind or model is None
                # The contract's state: "ready" only when a model of the current data answers.
                entry.update(state="training" if stale or status != "ready" else "ready", status=status,
                             stale=stale, training_since=state.since,
                             training_views=state.views if state.running_since is not None else None,
                             error=state.error)
            if model is not None and learned:
                entry.update(views=model.n_views, trained_on=model.n_views, trained_at=model.trained_at,
                             model_version=model.version)
            out.append(entry)
        return out

    def drain_trainings(self) -> list[Model]:
        with self._state_lock:
            done, self.trainings = self.trainings, []
        return done

    def prepare_in_background(self, session_factory, names: Sequence[str]) -> threading.Thread:  # noqa: ANN001
        """Gallery and models of methods ``names`` made current on a thread with its own read session,
        trained there one after another (the methods' state shows it), as a server process starts (so
        its first searches do not wait for a gallery read, nor answer 503 for long)."""

        def work() -> None:
            session = session_factory()
            try:
                for name in names:
                    self.model(session, name, release=True)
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
        (docs/findings.md B16)."""
        return ChangeFollower(self, session_factory, interval).start()

    def retrain_in_background(self, session_factory) -> list[threading.Thread]:  # noqa: ANN001
        """After a views change: every learned method retrained off the request, each on its thread
        (none started for a method whose background training runs: it is marked due instead)."""
        threads = []
        for name, factory in METHODS.items():
            if getattr(factory, "learned", False):
                thread = self.train_in_background(name, session_factory)
                threads.extend([thread] if thread is not None else [])
        return threads


class ChangeFollower(Periodic):
    """Keeps this process's gallery and models current, off the request path.

    A change made through one server process (an import, an edit) is seen by the others only when a
    search there compares the change counters, and then that search rebuilds the gallery and starts the
    training (docs/findings.md B16: 1-4 s after a 100,000-record import, with every other search of that
    process queued behind it, when searches trained themselves). This thread reads the counters every
    ``interval`` seconds and rebuilds at once what the process holds and is stale: the gallery, and each
    model it has built (at its warm-up or for a search), the quickest to train first, on this thread.
    A model it never built is left to the first search that asks for it. A search that arrives during
    a training answers from the previous model, saying so ("background" training), or waits for it
    ("in_request").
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
                self.engine.model(session, name, release=True)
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
    current: bool = True  # False: a previous model answered while a newer one trains


def run(session: Session, method: str, descriptions: Sequence[dict[str, Any]],
        confidences: Sequence[dict[str, str]] | None, conditions: Sequence[str | None] | None, *, limit: int,
        trusted: Sequence[str] | None, threshold: float | None) -> SearchOutcome:
    model, gallery, current = ENGINE.for_search(session, method)
    encoded = [encode_description(d, (confidences or [None] * len(descriptions))[i],
                                  (conditions or [None] * len(descriptions))[i])
               for i, d in enumerate(descriptions)]
    ranking = model.method.rank(gallery, encoded, limit=limit, trusted=trusted, threshold=threshold)
    return SearchOutcome(method, ranking, gallery, model, current)


def methods(reader: Session) -> list[dict[str, Any]]:
    """Every method with its training state in this process (``SearchEngine.states``)."""
    return ENGINE.states(reader)


def retrain_learned_in_background() -> None:
    """After a change of the training views has committed: every learned method retrained on a thread,
    with a read session of its own (app.main hands this to the views routes: views are below search)."""
    ENGINE.retrain_in_background(get_read_sessionmaker())


# The routes' work. Each search reads (on ``reader``), then ends its read snapshot, then writes and
# commits (on ``session``): the run, its audit event and the models trained for it.

def run_search(session: Session, reader: Session, principal: Principal, body: SearchIn) -> bytes:
    """Possible matches for one description, or several witnesses' fused: the answer's JSON."""
    if body.case_id is not None:
        cases.get_case(reader, body.case_id, principal)
    descriptions = [d.answers() for d in body.all_descriptions()]
    return _run_and_store(session, reader, principal, method=body.method, descriptions=descriptions,
                          confidences=body.all_confidences(), conditions=[body.condition] * len(descriptions),
                          limit=body.limit, trusted=body.trusted, threshold=body.threshold, case_id=body.case_id,
                          statement_ids=[])


def run_case_search(session: Session, reader: Session, principal: Principal, case_id: int,
                    body: CaseSearchIn) -> bytes:
    """A search with a case's statements (every current one, or those named), with ``overrides``
    changing answers for this search only: the answer's JSON."""
    statements = cases.case_statements(reader, case_id, principal, current_only=body.statement_ids is None)
    if body.statement_ids is not None:
        wanted = set(body.statement_ids)
        statements = [s for s in statements if s.id in wanted]
        missing = wanted - {s.id for s in statements}
        if missing:
            raise NotFound(f"statement(s) {sorted(missing)} are not in case {case_id}")
    if not statements:
        raise InvalidInput("this case has no statements yet: take a statement first", {"field": "statement_ids"})
    descriptions = [{**s.answers, **(body.overrides or {})} for s in statements]
    confidences = [s.confidences or {} for s in statements] if body.use_confidences else None
    return _run_and_store(session, reader, principal, method=body.method, descriptions=descriptions,
                          confidences=confidences, conditions=[s.viewing_condition for s in statements],
                          limit=body.limit, trusted=body.trusted, threshold=body.threshold, case_id=case_id,
                          statement_ids=[s.id for s in statements])


def _json(value: Any) -> Any:
    """numpy scalars/arrays inside explanations -> plain JSON."""
    if isinstance(value, dict):
        return {str(k): _json(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_json(v) for v in value]
    if isinstance(value, np.ndarray):
        return _json(value.tolist())
    if isinstance(value, np.generic):
        value = value.item()
    if isinstance(value, float) and not np.isfinite(value):
        return None
    return value


def _run_and_store(session: Session, reader: Session, principal: Principal, *, method: str,
                   descriptions: list[dict[str, Any]], confidences: list[dict[str, str]] | None,
                   conditions: list[str | None] | None, limit: int, trusted: list[str] | None,
                   threshold: float | None, case_id: int | None, statement_ids: list[int]) -> bytes:
    try:
        outcome = run(reader, method, descriptions, confidences, conditions, limit=limit, trusted=trusted,
                      threshold=threshold)
    except (ValueError, vocab.VocabularyError) as error:
        raise InvalidInput(str(error)) from None
    ranking = outcome.ranking
    person_ids = [int(outcome.gallery.ids[i]) for i in ranking.indices]
    # A record deleted after the gallery's counter was read (PostgreSQL's read sessions take a snapshot
    # per statement) is not shown either.
    shown = {pid: entry for pid, entry in persons.shown(reader, person_ids).items() if entry[0].deleted_at is None}
    # The answer is built as plain values in SearchOut's shape and serialised by pydantic's serialiser
    # (answer_json): 30 validated PersonOut models cost ~1 ms of a search's ~9 ms of CPU (docs/findings.md
    # B13). The methods build explanations from plain Python types (their tests check it).
    results = [{"rank": rank, "score": float(score), "person": out_fields(*shown[pid]),
                "explanation": explanation}
               for rank, (pid, score, explanation) in enumerate(zip(person_ids, ranking.scores,
                                                                    ranking.explanations, strict=True), start=1)
               if pid in shown]
    summary = readable.annotate(results)
    grid = readable.grid_of(descriptions, trusted)
    results = [{"rank": r["rank"], "score": r["score"], "relative_score": r["relative_score"],
                "tie_group": r["tie_group"], "tied": r["tied"], "person": r["person"],
                "grid": grid(r["person"]), "explanation": r["explanation"]}
               for r in results]
    unranked_ids, reason = outcome.model.method.unrankable(outcome.gallery)
    unranked = [{"person_id": pid, "external_id": external_id, "reason": reason}
                for pid, external_id in persons.external_ids(reader, unranked_ids[:limit].tolist())]
    # Every read is done: end the read snapshot before queueing for the write turn, so no search holds
    # an old snapshot while it waits (a SQLite checkpoint waits for those, docs/findings.md B11).
    repository.end_snapshot(reader)
    repository.add_model_versions(session, ENGINE.drain_trainings())
    request = {"method": method, "descriptions": descriptions, "confidences": confidences, "conditions": conditions,
               "limit": limit, "trusted": trusted, "threshold": threshold}
    search_id = repository.insert_run_committed(session, {
        "case_id": case_id, "statement_ids": statement_ids, "method": method, "request": request,
        "results": [{"rank": r["rank"], "person_id": r["person"]["id"], "external_id": r["person"]["external_id"],
                     "score": r["score"], "version": r["person"]["version"]} for r in results],
        "model_version": outcome.model.version, "created_by_id": principal.user.id,
        "created_by": principal.user.username, "created_at": utcnow()},
        principal.actor,
        detail={"method": method, "descriptions": descriptions, "case_id": case_id, "statement_ids": statement_ids,
                "trusted": trusted, "threshold": threshold, "returned": [r["person"]["id"] for r in results]})
    for result in results:  # thumbnails fetched for this answer are covered by its "search.run" event
        for photo in result["person"]["photos"]:
            photo["url"] = f"/api/searches/{search_id}/photos/{result['person']['id']}/{photo['id']}"
    answer = {"method": method, "disclaimer": DISCLAIMER, "search_id": search_id, "results": results,
              "stats": _json(ranking.stats), "model_version": outcome.model.version,
              "model": outcome.model.described(outcome.current), "witnesses": len(descriptions), **summary,
              "unranked": unranked, "unranked_total": int(len(unranked_ids))}
    return answer_json(answer)


def answer_json(answer: dict[str, Any]) -> bytes:
    """A search answer built in ``SearchOut``'s field order as the JSON ``SearchOut`` gives: the same
    serialiser (pydantic-core), its default of null for non-finite floats."""
    return pydantic_core.to_json(answer, inf_nan_mode="null")


def case_searches(session: Session, reader: Session, case_id: int, principal: Principal) -> list[SearchRunOut]:
    """The searches run for a case the caller may see, newest first; one "search.list" event."""
    cases.get_case(reader, case_id, principal)
    out = []
    for run_row in repository.case_runs(reader, case_id):
        item = SearchRunOut.model_validate(run_row, from_attributes=True)
        item.request = _request_in_order(item.request)
        out.append(item)
    repository.end_snapshot(reader)
    record(session, principal.actor, "search.list", object_type="case", object_id=case_id,
           detail={"searches": [item.id for item in out]})
    return out


def _request_in_order(request: dict[str, Any] | None) -> dict[str, Any]:
    """A stored request with its descriptions in the vocabulary's order (JSONB keeps none)."""
    request = dict(request or {})
    if isinstance(request.get("descriptions"), list):
        request["descriptions"] = [vocab.in_order(d) if isinstance(d, dict) else d for d in request["descriptions"]]
    return request


def lineup(session: Session, reader: Session, principal: Principal, body: LineupIn) -> LineupOut:
    """Fillers for a fair line-up: persons who fit the witness's description but are not the suspect."""
    from app.search.methods import lineup as lineup_module

    model, gallery, _current = ENGINE.for_search(reader, body.method)
    row = gallery.index_of(np.array([body.suspect_person_id]))[0]
    if row < 0:
        raise NotFound(f"no active person record with id {body.suspect_person_id}")
    descriptions = [encode_description(d.answers()) for d in
                    ([body.description] if body.description is not None else body.descriptions or [])]
    rows = lineup_fillers(gallery, int(row), descriptions, body.n, model.method)
    ids = [int(gallery.ids[r]) for r in rows]
    people = persons.shown(reader, ids + [body.suspect_person_id])
    record(session, principal.actor, "search.lineup", object_type="person", object_id=body.suspect_person_id,
           detail={"fillers": ids, "method": body.method})
    return LineupOut(suspect=to_out(*people[body.suspect_person_id]), fillers=[to_out(*people[i]) for i in ids],
                     rule=(lineup_module.__doc__ or "").strip())


def visible_run(reader: Session, search_id: int, principal: Principal) -> Any:
    """A stored search the caller may see: of a case they may see, or, without a case, their own (any
    search for an analyst or admin); 404 otherwise (without saying whose it is)."""
    run_row = repository.run(reader, search_id)
    if run_row is None:
        raise NotFound(f"no search {search_id}")
    if run_row.case_id is not None:
        try:
            cases.get_case(reader, run_row.case_id, principal)
        except NotFound:
            raise NotFound(f"no search {search_id}") from None
    elif principal.role == "officer" and run_row.created_by_id != principal.user.id:
        raise NotFound(f"no search {search_id}")
    return run_row


def stored_search(session: Session, reader: Session, search_id: int, principal: Principal) -> dict[str, Any]:
    """A past search reopened with its results, the records as they are now; one "search.view" event."""
    run_row = visible_run(reader, search_id, principal)
    stored = list(run_row.results or [])
    shown = persons.shown(reader, [int(r["person_id"]) for r in stored])
    descriptions = list((run_row.request or {}).get("descriptions") or [])
    trusted = (run_row.request or {}).get("trusted")
    results = [dict(r) for r in stored]
    summary = readable.annotate(results)
    grid = readable.grid_of(descriptions, trusted)
    out = []
    for r in results:
        entry = shown.get(int(r["person_id"]))
        person = out_fields(*entry) if entry is not None and entry[0].deleted_at is None else None
        if person is not None:
            for photo in person["photos"]:
                photo["url"] = f"/api/searches/{search_id}/photos/{person['id']}/{photo['id']}"
        out.append({"rank": r["rank"], "score": r["score"], "relative_score": r["relative_score"],
                    "tie_group": r["tie_group"], "tied": r["tied"], "person_id": r["person_id"],
                    "external_id": r["external_id"], "person": person,
                    "changed_since": person is None or ("version" in r and person["version"] != r["version"]),
                    "grid": grid(person) if person is not None else []})
    repository.end_snapshot(reader)
    record(session, principal.actor, "search.view", object_type="search", object_id=search_id,
           detail={"case_id": run_row.case_id, "shown": [r["person_id"] for r in out if r["person"]]})
    factory = METHODS.get(run_row.method)
    return {"id": run_row.id, "method": run_row.method, "label": getattr(factory, "label", run_row.method),
            "case_id": run_row.case_id, "statement_ids": list(run_row.statement_ids or []),
            "request": _request_in_order(run_row.request), "created_by": run_row.created_by, "created_at": run_row.created_at,
            "model_version": run_row.model_version, "disclaimer": DISCLAIMER, "results": out, **summary}


def search_photo(reader: Session, search_id: int, person_id: int, photo_id: int, principal: Principal) -> Any:
    """A photo of a possible match of a search the caller may see. Not audited one by one: the search's
    own event ("search.run", or "search.view" when reopened) names every person it showed (issue 19
    item 8: one results page, one audit event)."""
    run_row = visible_run(reader, search_id, principal)
    if not any(int(r["person_id"]) == person_id for r in run_row.results or []):
        raise NotFound(f"person {person_id} is not among the results of search {search_id}")
    photo = persons.photo(reader, person_id, photo_id)
    if photo is None:
        raise NotFound(f"no photo {photo_id} on person {person_id}")
    return photo


def appearances(session: Session, reader: Session, person_id: int, principal: Principal) -> dict[str, Any]:
    """The searches a record was a possible match in, and their cases: all of them for an analyst or
    admin, an officer's own searches and cases only. Audited ("person.appearances")."""
    if persons.get(reader, person_id) is None:
        raise NotFound(f"no person record with id {person_id}")
    limited = principal.role == "officer"
    runs = repository.person_runs(reader, person_id, created_by_id=principal.user.id if limited else None)
    case_rows = repository.cases_of(reader, [r.case_id for r in runs if r.case_id is not None])
    searches = []
    for run_row in runs:
        hit = next(r for r in run_row.results if int(r["person_id"]) == person_id)
        case = case_rows.get(run_row.case_id) if run_row.case_id is not None else None
        searches.append({"search_id": run_row.id, "case_id": run_row.case_id,
                         "case_reference": case.reference if case else None, "method": run_row.method,
                         "rank": hit["rank"], "score": hit["score"], "created_by": run_row.created_by,
                         "created_at": run_row.created_at})
    repository.end_snapshot(reader)
    record(session, principal.actor, "person.appearances", object_type="person", object_id=person_id,
           detail={"searches": len(searches), "cases": sorted(case_rows)})
    return {"searches": searches,
            "cases": [{"case_id": c.id, "reference": c.reference, "title": c.title} for c in case_rows.values()],
            "limited": limited}
