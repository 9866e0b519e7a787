"""Engine, session factory and the request-scoped session dependency.

The session commits once at the end of a request and rolls back on any error, so a request either
writes everything or nothing (imports are all-or-nothing by construction).
"""

from __future__ import annotations

import fcntl
import os
import sqlite3
import threading
import time
from collections.abc import Iterator
from contextlib import contextmanager
from functools import lru_cache
from typing import Annotated

from fastapi import Depends
from sqlalchemy import Engine, MetaData, create_engine, event
from sqlalchemy.exc import OperationalError
from sqlalchemy.orm import DeclarativeBase, Session, sessionmaker

from app.config import get_settings

NAMING_CONVENTION = {
    "ix": "ix_%(column_0_label)s",
    "uq": "uq_%(table_name)s_%(column_0_name)s",
    "ck": "ck_%(table_name)s_%(constraint_name)s",
    "fk": "fk_%(table_name)s_%(column_0_name)s_%(referred_table_name)s",
    "pk": "pk_%(table_name)s",
}


class Base(DeclarativeBase):
    metadata = MetaData(naming_convention=NAMING_CONVENTION)


class WriteGate:
    """SQLite writers queue here, in arrival order, instead of in SQLite's busy handler.

    SQLite lets one writer in at a time; the others poll with sleeps that grow to 100 ms, so under load
    a waiter often sleeps while the lock is free and newcomers overtake it (FINDINGS.md B5: p99 at 15-50x
    p50; with two server processes, p99 near 1 s). Writers of one process wait on a lock, and the one
    at the front waits for the other processes on an flock of ``<database>.write-lock``, so the next
    writer starts as soon as the last one has committed. Taken before BEGIN IMMEDIATE; released once
    the transaction has committed or rolled back, or its connection closed (``GatedConnection``).
    """

    POLL_SECONDS = 0.0005

    def __init__(self, path: str, timeout: float):
        self.path, self.timeout = path + ".write-lock", timeout
        self._lock = threading.Lock()
        self._fd: int | None = None

    def acquire(self) -> None:
        deadline = time.monotonic() + self.timeout
        if not self._lock.acquire(timeout=self.timeout):
            raise self._busy()
        try:
            if self._fd is None:
                self._fd = os.open(self.path, os.O_RDWR | os.O_CREAT, 0o600)
            while True:
                try:
                    fcntl.flock(self._fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
                    return
                except BlockingIOError:
                    if time.monotonic() > deadline:
                        raise self._busy() from None
                    time.sleep(self.POLL_SECONDS)
        except BaseException:
            self._lock.release()
            raise

    def release(self) -> None:
        fcntl.flock(self._fd, fcntl.LOCK_UN)  # type: ignore[arg-type]
        self._lock.release()

    def held_here(self) -> bool:
        return self._lock.locked()

    def _busy(self) -> OperationalError:
        return OperationalError("BEGIN IMMEDIATE", {}, sqlite3.OperationalError(
            f"database is locked: no write turn within {self.timeout:.0f} s"))


_GATES: dict[str, WriteGate] = {}
_GATES_LOCK = threading.Lock()


def write_gate(path: str, timeout: float = 30.0) -> WriteGate:
    with _GATES_LOCK:
        return _GATES.setdefault(os.path.abspath(path), WriteGate(os.path.abspath(path), timeout))


class GatedConnection(sqlite3.Connection):
    """A pysqlite connection that gives the write gate back when its transaction ends."""

    gate: WriteGate | None = None
    holds_gate = False

    def _give_back(self) -> None:
        if self.holds_gate:
            self.holds_gate = False
            self.gate.release()  # type: ignore[union-attr]

    def commit(self) -> None:
        try:
            super().commit()
        finally:
            self._give_back()

    def rollback(self) -> None:
        try:
            super().rollback()
        finally:
            self._give_back()

    def close(self) -> None:
        try:
            super().close()
        finally:
            self._give_back()


def make_engine(url: str) -> Engine:
    if url.startswith("sqlite"):
        path = url.split("///", 1)[-1]
        gate = None
        if path and path != ":memory:":
            from pathlib import Path

            Path(path).parent.mkdir(parents=True, exist_ok=True)
            gate = write_gate(path)
        threads = get_settings().request_threads
        engine = create_engine(url, connect_args={"check_same_thread": False, "timeout": 30,
                                                  "factory": GatedConnection},
                               pool_size=2 * threads, max_overflow=8, pool_timeout=30)

        @event.listens_for(engine, "connect")
        def _sqlite_pragmas(dbapi_connection, _record):  # noqa: ANN001
            # SQLAlchemy, not pysqlite, decides where transactions begin (savepoints work, see _begin).
            dbapi_connection.isolation_level = None
            dbapi_connection.gate = gate
            cursor = dbapi_connection.cursor()
            cursor.execute("PRAGMA journal_mode=WAL")
            cursor.execute("PRAGMA foreign_keys=ON")
            cursor.execute("PRAGMA busy_timeout=30000")
            cursor.execute("PRAGMA synchronous=NORMAL")
            if get_settings().sqlite_max_page_count:
                cursor.execute(f"PRAGMA max_page_count={int(get_settings().sqlite_max_page_count)}")
            cursor.close()

        @event.listens_for(engine, "begin")
        def _begin(connection):  # noqa: ANN001
            # IMMEDIATE takes the write lock up front: nearly every request writes (audit rows), and a
            # deferred transaction that reads first fails with SQLITE_BUSY when it later tries to write.
            # Read-only work (health checks) asks for a plain deferred BEGIN and never waits for writers.
            deferred = connection.get_execution_options().get("read_only", False)
            if deferred:
                connection.exec_driver_sql("BEGIN")
                return
            dbapi = connection.connection.dbapi_connection
            if dbapi.gate is not None:
                dbapi.gate.acquire()
                dbapi.holds_gate = True
            try:
                connection.exec_driver_sql("BEGIN IMMEDIATE")
            except BaseException:
                dbapi._give_back()
                raise

        return engine
    # pre_ping: a restarted PostgreSQL costs the next request one reconnect, not an error.
    settings = get_settings()
    return create_engine(url, pool_pre_ping=True, pool_size=2 * settings.request_threads, max_overflow=8,
                         pool_timeout=10,
                         connect_args={"options": f"-c lock_timeout={int(settings.db_lock_timeout_ms)}"})


@lru_cache
def get_engine() -> Engine:
    return make_engine(get_settings().database_url)


@lru_cache
def get_sessionmaker() -> sessionmaker[Session]:
    return sessionmaker(bind=get_engine(), expire_on_commit=False, autoflush=False)


@lru_cache
def get_read_sessionmaker() -> sessionmaker[Session]:
    """Sessions for reading only: on SQLite they begin DEFERRED and never wait for, or block, writers."""
    return sessionmaker(bind=get_engine().execution_options(read_only=True), expire_on_commit=False,
                        autoflush=False)


def get_read_session() -> Iterator[Session]:
    session = get_read_sessionmaker()()
    try:
        yield session
    finally:
        session.rollback()
        session.close()


def get_session() -> Iterator[Session]:
    session = get_sessionmaker()()
    try:
        yield session
        session.commit()
    except BaseException:
        session.rollback()
        raise
    finally:
        session.close()


@contextmanager
def session_scope() -> Iterator[Session]:
    """The same unit of work outside a request (CLI, worker)."""
    session = get_sessionmaker()()
    try:
        yield session
        session.commit()
    except BaseException:
        session.rollback()
        raise
    finally:
        session.close()


# scope="function": the commit runs before the response is sent (FastAPI's default would run it after,
# so a client could act on a write not yet committed, and a failed commit could not become an error).
SessionDep = Annotated[Session, Depends(get_session, scope="function")]
# Reads that must not hold SQLite's write lock (authentication, search): the request's writes still go
# through SessionDep, in one short IMMEDIATE transaction at the end.
ReadSessionDep = Annotated[Session, Depends(get_read_session, scope="function")]
