"""Test set-up shared by every suite.

The database is real: SQLite by default, PostgreSQL when TEST_DATABASE_URL says so (CI runs both).
It is migrated once per run; each API test then runs inside one outer transaction that is rolled back,
so tests never see each other's rows. Tests that need real commits across processes (worker, browser)
make their own database instead.

`make test` runs the suite in two pytest-xdist workers (files kept whole on one worker, so module
fixtures are built once); each worker has its own database. Tests marked `serial` change what both
workers share (they restart PostgreSQL) and run alone afterwards.
"""

from __future__ import annotations

import os
import tempfile
from collections.abc import Iterator
from pathlib import Path

import pytest

# The HTTP fixtures (app, client, login, officer/analyst/admin) for every suite that needs them.
pytest_plugins = ["tests.api_fixtures"]

_TMP = Path(tempfile.mkdtemp(prefix="eyewitness-tests-"))


def _worker_database(url: str, worker: str) -> str:
    """The PostgreSQL database of one pytest-xdist worker (`test` -> `test_gw0`), created when missing: each
    worker migrates and resets its own, as each worker's SQLite file is its own temporary file."""
    import psycopg

    admin = url.replace("postgresql+psycopg://", "postgresql://", 1)
    name = f"{admin.rsplit('/', 1)[1]}_{worker}"
    with psycopg.connect(admin, autocommit=True) as conn:
        if conn.execute("SELECT 1 FROM pg_database WHERE datname = %s", (name,)).fetchone() is None:
            conn.execute(f'CREATE DATABASE "{name}"')
    return url.rsplit("/", 1)[0] + "/" + name


TEST_DATABASE_URL = os.environ.get("TEST_DATABASE_URL") or f"sqlite:///{_TMP / 'test.db'}"
if TEST_DATABASE_URL.startswith("postgres") and os.environ.get("PYTEST_XDIST_WORKER"):
    TEST_DATABASE_URL = _worker_database(TEST_DATABASE_URL, os.environ["PYTEST_XDIST_WORKER"])
    os.environ["TEST_DATABASE_URL"] = TEST_DATABASE_URL  # (the deployment helpers read it)
os.environ["DATABASE_URL"] = TEST_DATABASE_URL
os.environ["EYEWITNESS_DATA_DIR"] = str(_TMP / "var")
os.environ["EYEWITNESS_ENVIRONMENT"] = "test"
os.environ["EYEWITNESS_EMBEDDED_WORKER"] = "false"
os.environ["EYEWITNESS_RETRAIN_IN_BACKGROUND"] = "false"
os.environ["EYEWITNESS_WARM_UP"] = "false"  # in-process apps: the test's own transaction is the database
os.environ["EYEWITNESS_FOLLOW_CHANGES_SECONDS"] = "0"  # (likewise)
# A search trains what it needs itself: a training thread's own session would not see the test's
# uncommitted transaction (tests/api/test_search_training.py runs "background" on a real database).
os.environ["EYEWITNESS_SEARCH_TRAINING"] = "in_request"
os.environ["EYEWITNESS_FACE_TEMPLATES"] = "in_request"  # (likewise: face templates in the upload)
os.environ["EYEWITNESS_AUDIT_ANCHOR_SECONDS"] = "0"  # (likewise; tests/security/test_audit_anchor.py anchors)
os.environ.setdefault("MUJOCO_GL", "disable")


def is_postgres() -> bool:
    return TEST_DATABASE_URL.startswith("postgres")


def reset_database(url: str) -> None:
    """An empty database at `url`: PostgreSQL's public schema dropped and recreated."""
    if url.startswith("postgres"):
        from sqlalchemy import create_engine, text

        engine = create_engine(url.replace("postgresql://", "postgresql+psycopg://", 1)
                               if url.startswith("postgresql://") else url)
        with engine.begin() as connection:
            connection.execute(text("DROP SCHEMA IF EXISTS public CASCADE"))
            connection.execute(text("CREATE SCHEMA public"))
        engine.dispose()
    else:
        path = Path(url.split("///", 1)[-1])
        for suffix in ("", "-wal", "-shm"):
            Path(str(path) + suffix).unlink(missing_ok=True)


@pytest.fixture(scope="session")
def migrated_engine():
    from app.cli import migrate
    from app.config import get_settings
    from app.db import get_engine

    get_settings.cache_clear()
    reset_database(TEST_DATABASE_URL)
    migrate()
    engine = get_engine()
    yield engine
    engine.dispose()


@pytest.fixture
def connection(migrated_engine) -> Iterator:
    from app.search.service import ENGINE

    connection = migrated_engine.connect()
    outer = connection.begin()
    yield connection
    outer.rollback()
    connection.close()
    # The search engine caches the gallery per process and merges later changes into it by change
    # counter; a rolled-back test's changes must not stay in that cache for the next test.
    ENGINE.clear()


@pytest.fixture
def db(connection):
    """A session inside the test's transaction (commits become savepoints)."""
    from sqlalchemy.orm import Session

    session = Session(bind=connection, join_transaction_mode="create_savepoint", expire_on_commit=False,
                      autoflush=False)
    yield session
    session.close()


def pytest_addoption(parser):
    parser.addoption("--min-tests", type=int, default=0,
                     help="fail the run when fewer tests than this were collected")


def pytest_collection_finish(session):
    floor = session.config.getoption("--min-tests")
    if floor and len(session.items) < floor:
        raise pytest.UsageError(f"only {len(session.items)} tests collected, expected at least {floor}: "
                                "a suite was skipped or lost")
