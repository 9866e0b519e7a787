"""Engine, session factory and the request-scoped session dependency.

The session commits once at the end of a request and rolls back on any error, so a request either
writes everything or nothing (imports are all-or-nothing by construction).
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from functools import lru_cache
from typing import Annotated

from fastapi import Depends
from sqlalchemy import Engine, MetaData, create_engine, event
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


def make_engine(url: str) -> Engine:
    if url.startswith("sqlite"):
        path = url.split("///", 1)[-1]
        if path and path != ":memory:":
            from pathlib import Path

            Path(path).parent.mkdir(parents=True, exist_ok=True)
        threads = get_settings().request_threads
        engine = create_engine(url, connect_args={"check_same_thread": False, "timeout": 30},
                               pool_size=2 * threads, max_overflow=8, pool_timeout=30)

        @event.listens_for(engine, "connect")
        def _sqlite_pragmas(dbapi_connection, _record):  # noqa: ANN001
            # SQLAlchemy, not pysqlite, decides where transactions begin (savepoints work, see _begin).
            dbapi_connection.isolation_level = None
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
            connection.exec_driver_sql("BEGIN" if deferred else "BEGIN IMMEDIATE")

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
