"""The worker side of sketch jobs: the Huey tasks and what they run (claim, heartbeat, results, sweep).

A worker claims a job with one conditional UPDATE (queued -> running), so two workers can never run it
together; it heartbeats while it runs and writes its results in one transaction only while it still
owns the job. The sweeper (every minute; workers also sweep at start) re-queues jobs whose worker died
(stale heartbeat) and re-sends queued jobs whose queue message was lost, so a job finishes once,
whatever crashed. Importing this module builds the queue and registers the tasks with it.
"""

from __future__ import annotations

import logging
import os
import socket
import threading
import time
import uuid
from collections.abc import Callable
from datetime import timedelta
from typing import Any

from huey import crontab
from sqlalchemy.exc import OperationalError

from app.audit.service import Actor, record
from app.common.types import utcnow
from app.config import get_settings
from app.db import session_scope
from app.jobs.queue import huey
from app.sketches import repository

log = logging.getLogger("app.sketches")

WORKER_ID = f"{socket.gethostname()}:{os.getpid()}"
# The share of the job after which its progress is written before the next heartbeat is due.
PROGRESS_STEP = 0.03


@huey.task(retries=0)
def run_sketch_job(job_id: int) -> str:
    """Idempotent: a job that is not queued any more (done, running elsewhere, cancelled) is left alone."""
    outcome = run_job(job_id)
    log.info("sketch job %s: %s", job_id, outcome)
    return outcome


@huey.periodic_task(crontab(minute="*"))
def sweep_sketch_jobs() -> dict:
    return sweep()


def enqueue(job_id: int, delay: float | None = None) -> bool:
    """Send "run job N" to the queue; False if the queue could not take it (the sweeper re-sends it).

    The queue's one connection dies with a database restart and Huey only notices on first use, so one
    failed send is tried again on a fresh connection. A send that fails twice is not an error for the
    caller: the job row stays queued and the sweeper (every minute, and at worker start) re-sends it.
    """
    for attempt in (1, 2):
        try:
            if delay:
                run_sketch_job.schedule(args=(job_id,), delay=delay)
            else:
                run_sketch_job(job_id)
            return True
        except Exception as error:  # noqa: BLE001 - psycopg/sqlite3 errors from inside Huey's storage
            log.warning("sketch job %s: queue send %d failed: %s", job_id, attempt, error)
    log.error("sketch job %s: not sent to the queue; the sweeper will re-send it", job_id)
    return False


class UserFacingError(Exception):
    """The input cannot be drawn (bad photo, no face...): the job fails at once, without retries."""


def claim(job_id: int, worker: str) -> bool:
    """queued -> running, atomically; False if another worker has it or it is no longer queued."""
    with session_scope() as session:
        return repository.claim(session, job_id, worker, utcnow())


class Heartbeat:
    """Writes progress and liveness every few seconds; notices cancellation or a lost claim."""

    def __init__(self, job_id: int, worker: str, interval: float):
        self.job_id, self.worker, self.interval = job_id, worker, interval
        self.progress, self.stage = 0.0, "starting"
        self.stop_requested = False
        self._done = threading.Event()
        # A step of progress is written at once (at most twice a second), not only at the next beat:
        # a bar that only moves every few seconds jumps from 0 to most of the way.
        self._wake = threading.Event()
        self._written, self._written_at = 0.0, 0.0
        self._thread = threading.Thread(target=self._run, name=f"heartbeat-{job_id}", daemon=True)

    def __enter__(self) -> "Heartbeat":
        self._thread.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self._done.set()
        self._wake.set()
        self._thread.join(timeout=self.interval + 5)

    def update(self, progress: float, stage: str) -> None:
        moved = stage != self.stage
        self.progress, self.stage = max(self.progress, min(progress, 0.99)), stage
        stepped = moved or self.progress - self._written >= PROGRESS_STEP
        if stepped and time.monotonic() - self._written_at >= 0.5:
            self._wake.set()

    def beat(self) -> None:
        self._written, self._written_at = self.progress, time.monotonic()
        with session_scope() as session:
            wanted = repository.beat(session, self.job_id, self.worker, progress=self.progress,
                                     stage=self.stage, now=utcnow())
        if not wanted:
            self.stop_requested = True

    def _run(self) -> None:
        while True:
            self._wake.wait(self.interval)
            self._wake.clear()
            if self._done.is_set():
                break
            try:
                self.beat()
            except OperationalError:
                log.warning("heartbeat of job %s failed (database busy or down); retrying", self.job_id)


def _finish(job_id: int, worker: str, **values: Any) -> bool:
    values.setdefault("finished_at", utcnow())
    with session_scope() as session:
        return repository.update_owned(session, job_id, worker, **values)


def _store_results(job_id: int, worker: str, files: dict[str, tuple[str, bytes]], metrics: dict[str, Any],
                   notes: dict[str, Any]) -> bool:
    """Files and the done status in ONE transaction, only while this worker still owns the job."""
    with session_scope() as session:
        if not repository.update_owned(session, job_id, worker, status="done", stage="done", progress=1.0,
                                       finished_at=utcnow(), metrics={**metrics, "notes": notes}):
            session.rollback()
            return False
        repository.replace_results(session, job_id, files)
        record(session, Actor(None, f"worker {worker}"), "sketch.done", object_type="sketch",
               object_id=job_id, detail={"files": sorted(files)})
    return True


def run_job(job_id: int, *, worker: str | None = None, pipeline: Callable[..., Any] | None = None) -> str:
    """Runs one job if it can be claimed. Returns what happened (for logs and tests)."""
    from app.drawing.photo import PhotoError
    from app.sketches import pipeline as default_pipeline
    from app.vocabulary import VocabularyGroupError

    settings = get_settings()
    worker = worker or f"{WORKER_ID}:{uuid.uuid4().hex[:6]}"
    run = pipeline or default_pipeline.run
    if not claim(job_id, worker):
        return "not claimed"
    with session_scope() as session:
        job = repository.get(session, job_id)
        kind, description, attempts = job.kind, dict(job.description or {}), job.attempts
        photo = repository.photo(session, job_id)
    try:
        with Heartbeat(job_id, worker, settings.job_heartbeat_seconds) as heartbeat:
            output = run(description=description if kind == "description" else None,
                         photo=photo if kind == "photo" else None, progress=heartbeat.update,
                         should_stop=lambda: heartbeat.stop_requested)
    except default_pipeline.Cancelled:
        _finish(job_id, worker, status="cancelled", stage="cancelled")
        return "cancelled"
    except (PhotoError, VocabularyGroupError, UserFacingError, ValueError) as error:
        _finish(job_id, worker, status="failed", stage="failed", error=str(error))
        return "failed"
    except Exception as error:  # noqa: BLE001 - retried, then reported on the job
        log.exception("sketch job %s attempt %s crashed", job_id, attempts)
        if attempts < settings.job_max_attempts:
            _finish(job_id, worker, status="queued", stage="retrying", worker_id="", finished_at=None,
                    error=f"attempt {attempts} failed: {error}")
            enqueue(job_id, delay=2.0 * attempts)
            return "retrying"
        _finish(job_id, worker, status="failed", stage="failed",
                error=f"the drawing failed after {attempts} attempts: {error}")
        return "failed"
    try:
        stored = _store_results(job_id, worker, output.files, output.metrics, output.notes)
    except OperationalError as error:
        message = str(error.orig) if error.orig else str(error)
        log.error("sketch job %s: storing results failed: %s", job_id, message)
        reason = "the disk is full" if "full" in message.lower() else "the database refused the write"
        try:
            _finish(job_id, worker, status="failed", stage="failed",
                    error=f"the drawing was made but could not be stored ({reason}); run it again later")
        except OperationalError:
            pass  # still no room: the sweeper re-queues it once the heartbeat is stale
        return "failed"
    return "done" if stored else "lost claim"


def sweep() -> dict[str, list[int]]:
    """Re-queue jobs of dead workers; re-send queued jobs whose message may have been lost."""
    settings = get_settings()
    now = utcnow()
    stale = now - timedelta(seconds=settings.job_stale_seconds)
    requeued: list[int] = []
    failed: list[int] = []
    with session_scope() as session:
        for job in repository.running_since(session, stale):
            if job.attempts >= settings.job_max_attempts:
                job.status, job.stage, job.finished_at = "failed", "failed", now
                job.error = f"the worker stopped during each of {job.attempts} attempts"
                failed.append(job.id)
            else:
                job.status, job.stage, job.worker_id = "queued", "requeued", ""
                requeued.append(job.id)
        lost = repository.queued_since(session, stale)
    for job_id in sorted(set(requeued) | set(lost)):
        enqueue(job_id)
    if requeued or failed:
        log.warning("sweeper: re-queued %s, failed %s", requeued, failed)
    return {"requeued": requeued, "resent": list(lost), "failed": failed}


def sweep_at_start() -> None:
    """What a killed worker left running is picked up (once its heartbeat is stale) without waiting a minute."""
    try:
        sweep()
    except Exception:  # noqa: BLE001 - the periodic sweep tries again within a minute
        log.exception("start-up sweep failed")
