"""Huey tasks: run a sketch job, and sweep for jobs of dead workers (every minute; workers also sweep at start)."""

from __future__ import annotations

import logging

from huey import crontab

from app.jobs.queue import huey
from app.sketches import service

log = logging.getLogger("app.sketches")


@huey.task(retries=0)
def run_sketch_job(job_id: int) -> str:
    """Idempotent: a job that is not queued any more (done, running elsewhere, cancelled) is left alone."""
    outcome = service.execute(job_id)
    log.info("sketch job %s: %s", job_id, outcome)
    return outcome


@huey.periodic_task(crontab(minute="*"))
def sweep_sketch_jobs() -> dict:
    return service.sweep()
