"""Running Huey consumers: inside `serve` (embedded default) or as `python -m app worker` processes."""

from __future__ import annotations

import logging

from huey.consumer import Consumer

from app.config import get_settings

log = logging.getLogger("app.jobs")


class EmbeddedConsumer(Consumer):
    """A consumer that lives inside the API process: uvicorn owns the signal handlers."""

    def _set_signal_handlers(self) -> None:
        pass


def _load_tasks() -> None:
    import app.sketches.tasks  # noqa: F401 - registers the tasks with huey


def _sweep_at_start() -> None:
    """What a killed worker left running is picked up (once its heartbeat is stale) without waiting a minute."""
    from app.sketches.service import sweep

    try:
        sweep()
    except Exception:  # noqa: BLE001 - the periodic sweep tries again within a minute
        log.exception("start-up sweep failed")


def start_embedded_worker() -> Consumer:
    from app.jobs.queue import huey

    _load_tasks()
    settings = get_settings()
    consumer = EmbeddedConsumer(huey, workers=settings.worker_threads, worker_type="thread",
                                periodic=True, check_worker_health=True, scheduler_interval=1)
    consumer.start()
    _sweep_at_start()
    log.info("embedded sketch worker started (%d thread(s))", settings.worker_threads)
    return consumer


def stop_embedded_worker(consumer: Consumer) -> None:
    consumer.stop(graceful=True)


def run_worker(threads: int) -> None:
    """Blocks: a separate worker process (any number of them against PostgreSQL)."""
    from app.jobs.queue import huey

    _load_tasks()
    consumer = Consumer(huey, workers=threads, worker_type="thread", periodic=True, check_worker_health=True,
                        scheduler_interval=1)
    _sweep_at_start()
    consumer.run()
