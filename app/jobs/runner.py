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
    import importlib.util

    if importlib.util.find_spec("app.sketches.tasks") is not None:
        import app.sketches.tasks  # noqa: F401 - registers the tasks with huey


def start_embedded_worker() -> Consumer:
    from app.jobs.queue import huey

    _load_tasks()
    settings = get_settings()
    consumer = EmbeddedConsumer(huey, workers=settings.worker_threads, worker_type="thread",
                                periodic=True, check_worker_health=True, scheduler_interval=1)
    consumer.start()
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
    consumer.run()
