"""Engine, session factory and the request-scoped session dependency.

The session commits once at the end of a request and rolls back on any error, so a request either
writes everything or nothing (imports are all-or-nothing by construction).
"""

from __future__ import annotations

import fcntl
import logging
import os
import sqlite3
import threading
import time
from collections.abc import AsyncIterator, Callable, Iterator
from contextlib import AbstractContextManager, contextmanager
from functools import lru_cache
from typing import Annotated

import anyio
from fastapi import Depends
from sqlalchemy import Engine, MetaData, create_engine, event
from sqlalchemy.exc import DisconnectionError, OperationalError
from sqlalchemy.orm import DeclarativeBase, Session, sessionmaker
from starlette.concurrency import run_in_threadpool

from app.runtime.periodic import Periodic
from app.config import get_settings

log = logging.getLogger("app.db")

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
    a waiter often sleeps while the lock is free and newcomers overtake it (docs/findings.md B5: p99 at 15-50x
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
        # This process's open transactions on the file (connection id -> (thread name, kind, since)),
        # so a blocked checkpoint can say who holds it.
        self.open_transactions: dict[int, tuple[str, str, float]] = {}

    def opened(self, connection: object, kind: str) -> None:
        self.open_transactions[id(connection)] = (threading.current_thread().name, kind, time.monotonic())

    def closed(self, connection: object) -> None:
        self.open_transactions.pop(id(connection), None)

    def holders(self, older_than: float) -> list[str]:
        """This process's transactions open for ``older_than`` seconds or more, the oldest first."""
        now = time.monotonic()
        held = sorted(self.open_transactions.copy().values(), key=lambda item: item[2])
        return [f"{kind} on thread {thread!r} for {now - since:.1f} s" for thread, kind, since in held
                if now - since >= older_than]

    def acquire(self, timeout: float | None = None) -> None:
        timeout = self.timeout if timeout is None else timeout
        deadline = time.monotonic() + timeout
        if not self._lock.acquire(timeout=timeout):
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


SLOW_CHECKPOINT_SECONDS = 0.1


class WalCheckpointer(Periodic):
    """Keeps a busy SQLite database's write-ahead log short, off the request path.

    SQLite's own checkpoint runs inside the commit that crosses 1,000 pages, i.e. while the write gate
    is held, and it is PASSIVE: it never resets the log while readers are on it. Under steady load some
    reader always is, so the log only grew (docs/findings.md B11: 48 -> 250 MB in 45 s of searches). A
    server process runs one of these instead, and its connections turn SQLite's off. Every
    ``interval`` seconds, when the log is over ``limit_bytes``, it copies what it can without blocking
    anyone (PASSIVE), then takes the write gate (writers queue behind it as behind any writer) and
    runs a TRUNCATE checkpoint: that waits at most ``reader_wait`` seconds for readers on older
    snapshots, copies the rest of the log into the database and empties it. When those readers do not
    finish in time it gives up until the next round; nothing waits on it.
    """

    thread_name = "wal-checkpoint"

    def __init__(self, path: str, gate: WriteGate, *, limit_bytes: int = 8 << 20, interval: float = 0.5,
                 reader_wait: float = 0.1):
        super().__init__(interval)
        self.path, self.gate = path, gate
        self.limit_bytes, self.reader_wait = limit_bytes, reader_wait
        self.checkpoints = 0  # completed TRUNCATE checkpoints (tests and the log)
        self.blocked_since: float | None = None  # a blocked episode: logged when it starts and ends
        self.blocked_rounds = 0

    def wal_bytes(self) -> int:
        try:
            return os.stat(self.path + "-wal").st_size
        except FileNotFoundError:
            return 0

    def round(self) -> None:
        if self.wal_bytes() > self.limit_bytes:
            try:
                self.checkpoint()
            except Exception:  # noqa: BLE001 - a database gone or locked now is tried again next round
                log.warning("WAL checkpoint of %s failed", self.path, exc_info=True)

    def checkpoint(self) -> bool:
        """One TRUNCATE checkpoint; True when the log was emptied."""
        connection = sqlite3.connect(self.path, timeout=self.reader_wait, isolation_level=None)
        try:
            # Most of the log is copied first without the gate (PASSIVE: blocks nobody), so the
            # TRUNCATE under the gate has only the last commits left to copy.
            connection.execute("PRAGMA wal_checkpoint(PASSIVE)").fetchone()
            log_bytes = self.wal_bytes()
            self.gate.acquire()
            held = time.perf_counter()
            try:
                busy, _, _ = connection.execute("PRAGMA wal_checkpoint(TRUNCATE)").fetchone()
            finally:
                self.gate.release()
                held = time.perf_counter() - held
        finally:
            connection.close()
        if busy:
            self._blocked(log_bytes)
            return False
        if self.blocked_since is not None:
            log.info("WAL checkpoint done again after %.1f s blocked (%d rounds)",
                     time.monotonic() - self.blocked_since, self.blocked_rounds)
            self.blocked_since, self.blocked_rounds = None, 0
        elif held >= SLOW_CHECKPOINT_SECONDS:  # each writer waited as long (docs/findings.md B15's open stalls)
            log.warning("WAL checkpoint held the write gate for %.2f s (log %.1f MB before it)", held, log_bytes / 1e6)
        self.checkpoints += 1
        return True

    def _blocked(self, log_bytes: int) -> None:
        """A reader on an older snapshot kept the log from being emptied: said once per episode, with
        the transactions of this process that are old enough to be the ones (others: another process)."""
        self.blocked_rounds += 1
        if self.blocked_since is not None:
            return
        self.blocked_since = time.monotonic()
        holders = self.gate.holders(older_than=self.reader_wait)
        log.warning("WAL checkpoint blocked (log %.1f MB): a reader holds an older snapshot: %s; retrying "
                    "every %.1f s, logged again when done", log_bytes / 1e6,
                    "; ".join(holders) or "not in this process (another process's transaction)", self.interval)


_CHECKPOINTERS: dict[str, WalCheckpointer] = {}


def start_wal_checkpointer(url: str) -> WalCheckpointer | None:
    """For a server process on a SQLite file: its connections leave checkpoints to a WalCheckpointer."""
    path = sqlite_path(url)
    if path is None:
        return None
    gate = write_gate(path)
    with _GATES_LOCK:
        if path not in _CHECKPOINTERS:
            _CHECKPOINTERS[path] = WalCheckpointer(path, gate).start()
        return _CHECKPOINTERS[path]


def stop_wal_checkpointer(checkpointer: WalCheckpointer) -> None:
    checkpointer.stop()
    with _GATES_LOCK:
        _CHECKPOINTERS.pop(checkpointer.path, None)


def sqlite_path(url: str) -> str | None:
    """The absolute file path of a SQLite URL; None for PostgreSQL and in-memory databases."""
    if not url.startswith("sqlite") or "///" not in url:
        return None
    path = url.split("///", 1)[1]
    return os.path.abspath(path) if path and path != ":memory:" else None


class GatedConnection(sqlite3.Connection):
    """A pysqlite connection that gives the write gate back when its transaction ends."""

    gate: WriteGate | None = None
    holds_gate = False

    def _give_back(self) -> None:
        if self.gate is not None:
            self.gate.closed(self)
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
        path = sqlite_path(url)
        gate = None
        if path is not None:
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
            if path in _CHECKPOINTERS:
                cursor.execute("PRAGMA wal_autocheckpoint=0")  # the process's WalCheckpointer does it
            if get_settings().sqlite_max_page_count:
                cursor.execute(f"PRAGMA max_page_count={int(get_settings().sqlite_max_page_count)}")
            cursor.close()

        @event.listens_for(engine, "begin")
        def _begin(connection):  # noqa: ANN001
            # IMMEDIATE takes the write lock up front: nearly every request writes (audit rows), and a
            # deferred transaction that reads first fails with SQLITE_BUSY when it later tries to write.
            # Read-only work (health checks) asks for a plain deferred BEGIN and never waits for writers.
            deferred = connection.get_execution_options().get("read_only", False)
            dbapi = connection.connection.dbapi_connection
            if deferred:
                connection.exec_driver_sql("BEGIN")
                if dbapi.gate is not None:
                    dbapi.gate.opened(dbapi, "a read transaction")
                return
            if dbapi.gate is not None:
                dbapi.gate.acquire()
                dbapi.holds_gate = True
                dbapi.gate.opened(dbapi, "a write transaction")
            try:
                connection.exec_driver_sql("BEGIN IMMEDIATE")
            except BaseException:
                dbapi._give_back()
                raise

        return engine
    settings = get_settings()
    engine = create_engine(url, pool_size=2 * settings.request_threads, max_overflow=8, pool_timeout=10,
                           connect_args={"options": f"-c lock_timeout={int(settings.db_lock_timeout_ms)}"})
    _ping_after_idle(engine)
    return engine


PING_AFTER_IDLE_SECONDS = 5.0


def _ping_after_idle(engine: Engine) -> None:
    """A pooled PostgreSQL connection idle for a while is tested before use, and replaced if dead.

    So a database restarted while the service was quiet costs the next request a reconnect, not a 503.
    SQLAlchemy's pool_pre_ping did this on every checkout: a round trip per session, two per request
    (docs/findings.md B11). A connection in steady use needs none: when the database goes away under load,
    the failed statement invalidates the pool and the request answers 503 (tests/faults)."""

    @event.listens_for(engine, "checkin")
    def _idle_from(_dbapi_connection, record):  # noqa: ANN001
        record.info["idle_since"] = time.monotonic()

    @event.listens_for(engine, "checkout")
    def _ping(dbapi_connection, record, _proxy):  # noqa: ANN001
        idle_since = record.info.get("idle_since")
        if idle_since is None or time.monotonic() - idle_since < PING_AFTER_IDLE_SECONDS:
            return
        try:
            dbapi_connection.execute("SELECT 1")
            if not dbapi_connection.autocommit:
                dbapi_connection.rollback()
        except Exception as error:
            raise DisconnectionError(f"idle connection is dead: {error}") from error


class WriteProbe:
    """Whether the database takes writes now, probed at most once a ``cache_seconds`` (health checks).

    SQLite: a write turn (the write gate, then BEGIN IMMEDIATE and ROLLBACK) within ``wait`` seconds, so
    a transaction left holding the write lock shows as not writable while reads still answer.
    PostgreSQL: neither a standby nor read-only by default."""

    def __init__(self, cache_seconds: float = 1.0, wait: float = 2.0):
        self.cache_seconds, self.wait = cache_seconds, wait
        self._lock = threading.Lock()
        self._checked_at = -1e9
        self._state = "ok"

    def state(self, engine: Engine) -> str:
        """"ok", "not_writable" or "down"."""
        with self._lock:
            if time.monotonic() - self._checked_at >= self.cache_seconds:
                self._state = self._probe(engine)
                self._checked_at = time.monotonic()
            return self._state

    def _probe(self, engine: Engine) -> str:
        try:
            path = sqlite_path(str(engine.url))
            if engine.dialect.name == "sqlite":
                with engine.connect().execution_options(read_only=True) as connection:
                    connection.exec_driver_sql("SELECT 1")
                return "ok" if path is None or self._sqlite_writable(path) else "not_writable"
            with engine.connect().execution_options(isolation_level="AUTOCOMMIT") as connection:
                standby, read_only = connection.exec_driver_sql(
                    "SELECT pg_is_in_recovery(), current_setting('default_transaction_read_only')").one()
            return "not_writable" if standby or read_only == "on" else "ok"
        except Exception:  # noqa: BLE001 - any failure means "down"
            log.warning("health: the database did not answer", exc_info=True)
            return "down"

    def _sqlite_writable(self, path: str) -> bool:
        gate = write_gate(path)
        try:
            gate.acquire(timeout=self.wait)
        except OperationalError:
            log.warning("health: no SQLite write turn within %.0f s (a transaction holds the write lock)", self.wait)
            return False
        try:
            connection = sqlite3.connect(path, timeout=self.wait, isolation_level=None)
            try:
                connection.execute("BEGIN IMMEDIATE")
                connection.execute("ROLLBACK")
                return True
            except sqlite3.OperationalError:
                log.warning("health: SQLite refused a write transaction", exc_info=True)
                return False
            finally:
                connection.close()
        finally:
            gate.release()


WRITE_PROBE = WriteProbe()


def database_state() -> str:
    """Dependency of the health check: "ok", "not_writable" or "down" (tests give their transaction's)."""
    return WRITE_PROBE.state(get_engine())


@lru_cache
def get_engine() -> Engine:
    return make_engine(get_settings().database_url)


@lru_cache
def get_sessionmaker() -> sessionmaker[Session]:
    return sessionmaker(bind=get_engine(), expire_on_commit=False, autoflush=False)


@lru_cache
def get_read_sessionmaker() -> sessionmaker[Session]:
    """Sessions for reading only: on SQLite they begin DEFERRED and never wait for, or block, writers.

    On PostgreSQL they run in autocommit: under READ COMMITTED every statement takes its own snapshot
    even inside a transaction, so BEGIN and ROLLBACK would only add two round trips (docs/findings.md B11)."""
    engine = get_engine()
    options = {"read_only": True}
    if engine.dialect.name == "postgresql":
        options["isolation_level"] = "AUTOCOMMIT"
    return sessionmaker(bind=engine.execution_options(**options), expire_on_commit=False, autoflush=False)


# The request-scoped sessions are async dependencies: creating a Session does no I/O, so it is done on
# the event loop, and so is closing one that holds no connection. Only ending a transaction goes to a
# worker thread, shielded so that a client hanging up cannot leave a transaction open. Sync generator
# dependencies cost two thread hops each, four per request for the two sessions (docs/findings.md B11).

def _end(session: Session, commit: bool) -> None:
    try:
        if commit:
            session.commit()
        else:
            session.rollback()
    finally:
        session.close()


def _holds_work(session: Session) -> bool:
    return session.in_transaction() or bool(session.new or session.dirty or session.deleted)


async def _finish(session: Session, commit: bool) -> None:
    try:
        if not _holds_work(session):
            session.close()
            return
        with anyio.CancelScope(shield=True):
            await run_in_threadpool(_end, session, commit)
    finally:
        # Unbound: anything that still holds the request's session (a streaming body, a background task)
        # fails at once instead of opening a transaction that nothing will end (issue 17: an export's
        # rows read after the request held SQLite's write lock until the server restarted).
        session.bind = None


async def get_read_session() -> AsyncIterator[Session]:
    session = get_read_sessionmaker()()
    try:
        yield session
    finally:
        await _finish(session, commit=False)


async def get_session() -> AsyncIterator[Session]:
    session = get_sessionmaker()()
    try:
        yield session
    except BaseException:
        await _finish(session, commit=False)
        raise
    await _finish(session, commit=True)


@contextmanager
def read_scope() -> Iterator[Session]:
    """A short read outside a request's sessions (a streamed response reads each batch in one)."""
    session = get_read_sessionmaker()()
    try:
        yield session
    finally:
        session.close()


@contextmanager
def unit_of_work(session: Session) -> Iterator[Session]:
    """``session`` committed when the block ends, rolled back if it raises, closed either way."""
    try:
        yield session
        session.commit()
    except BaseException:
        session.rollback()
        raise
    finally:
        session.close()


def session_scope() -> AbstractContextManager[Session]:
    """The same unit of work outside a request (CLI, worker)."""
    return unit_of_work(get_sessionmaker()())


# scope="function": the commit runs before the response is sent (FastAPI's default would run it after,
# so a client could act on a write not yet committed, and a failed commit could not become an error).
SessionDep = Annotated[Session, Depends(get_session, scope="function")]
# Reads that must not hold SQLite's write lock (authentication, search): the request's writes still go
# through SessionDep, in one short IMMEDIATE transaction at the end.
ReadSessionDep = Annotated[Session, Depends(get_read_session, scope="function")]


def get_read_scope() -> Callable[[], AbstractContextManager[Session]]:
    """Dependency: how a streamed response opens its short reads (tests give one on their transaction)."""
    return read_scope


ReadScopeDep = Annotated[Callable[[], AbstractContextManager[Session]], Depends(get_read_scope)]
