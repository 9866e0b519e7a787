"""The queue's PostgreSQL connection dies under it (a database restart, a killed backend).

Huey keeps one connection per storage and only finds out it is dead on the next send; before the fix,
the first sketch submitted after a PostgreSQL restart failed with "the connection is lost" (seen by
the schema fuzzer on CI, after the restart fault test had run earlier in the same session).
"""

from __future__ import annotations

import time

import pytest

from tests.conftest import TEST_DATABASE_URL, is_postgres

pytestmark = [pytest.mark.postgres,
              pytest.mark.skipif(not is_postgres(), reason="the queue is a SQLite file without PostgreSQL")]

NO_SUCH_JOB = 2**31 - 1  # a worker that ever took the message would find no job and leave it alone


def _terminate(pid: int) -> None:
    import psycopg

    with psycopg.connect(TEST_DATABASE_URL.replace("postgresql+psycopg://", "postgresql://"),
                         autocommit=True) as conn:
        assert conn.execute("SELECT pg_terminate_backend(%s)", (pid,)).fetchone()[0] is True
        for _ in range(50):  # the backend is gone once it no longer shows in pg_stat_activity
            if not conn.execute("SELECT 1 FROM pg_stat_activity WHERE pid = %s", (pid,)).fetchone():
                return
            time.sleep(0.05)
    raise AssertionError(f"backend {pid} did not go away")


def test_a_send_after_the_queue_connection_died_reaches_the_queue(migrated_engine):
    from app.jobs.queue import huey
    from app.sketches import service

    huey.storage.close()  # whatever connection earlier tests left (the restart fault test kills them all)
    huey.flush()
    assert service.enqueue(NO_SUCH_JOB) is True
    first = huey.storage.conn.info.backend_pid
    _terminate(first)

    assert service.enqueue(NO_SUCH_JOB) is True
    try:
        assert huey.pending_count() == 2
        assert huey.storage.conn.info.backend_pid != first
    finally:
        huey.flush()
