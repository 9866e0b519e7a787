"""Every migration runs up and down, on SQLite and on PostgreSQL, and the result matches the models."""

from __future__ import annotations

import subprocess
import sys
import uuid
from pathlib import Path

import pytest
from sqlalchemy import create_engine, inspect, text

from tests.conftest import TEST_DATABASE_URL, is_postgres

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture
def fresh_url(tmp_path):
    if not is_postgres():
        yield f"sqlite:///{tmp_path / 'migrations.db'}"
        return
    import psycopg

    admin = TEST_DATABASE_URL.replace("postgresql+psycopg://", "postgresql://")
    name = f"eyewitness_migrations_{uuid.uuid4().hex[:8]}"
    with psycopg.connect(admin, autocommit=True) as conn:
        conn.execute(f'CREATE DATABASE "{name}"')
    yield TEST_DATABASE_URL.rsplit("/", 1)[0] + "/" + name
    with psycopg.connect(admin, autocommit=True) as conn:
        conn.execute(f'DROP DATABASE IF EXISTS "{name}" WITH (FORCE)')


def run_cli(url: str, *args: str) -> None:
    env = {"DATABASE_URL": url, "PATH": "/usr/bin:/bin", "HOME": "/tmp"}
    result = subprocess.run([sys.executable, "-m", "app", *args], cwd=ROOT, env=env, capture_output=True,
                            text=True, timeout=120)
    assert result.returncode == 0, result.stderr[-3000:]


def tables(url: str) -> set[str]:
    engine = create_engine(url)
    try:
        return set(inspect(engine).get_table_names()) - {"alembic_version"}
    finally:
        engine.dispose()


def test_up_down_up(fresh_url):
    import app.models  # noqa: F401
    from app.db import Base

    run_cli(fresh_url, "migrate")
    assert tables(fresh_url) == set(Base.metadata.tables)
    run_cli(fresh_url, "downgrade", "base")
    assert tables(fresh_url) == set()
    run_cli(fresh_url, "migrate")
    assert tables(fresh_url) == set(Base.metadata.tables)


def test_schema_matches_the_models(fresh_url):
    """Alembic's autogenerate finds nothing to do: no model change was left without a migration."""
    from alembic.autogenerate import compare_metadata
    from alembic.migration import MigrationContext

    import app.models  # noqa: F401
    from app.db import Base

    run_cli(fresh_url, "migrate")
    engine = create_engine(fresh_url)
    try:
        with engine.connect() as connection:
            context = MigrationContext.configure(connection, opts={"compare_type": True})
            diff = compare_metadata(context, Base.metadata)
    finally:
        engine.dispose()
    assert diff == []


def test_append_only_triggers_exist_after_upgrade(fresh_url):
    run_cli(fresh_url, "migrate")
    engine = create_engine(fresh_url)
    try:
        with engine.begin() as connection:
            connection.execute(text(
                "INSERT INTO audit_events (at, username, action, object_type, object_id, outcome, client_ip, detail,"
                " prev_hash, hash) VALUES (CURRENT_TIMESTAMP, 't', 'x', '', '', 'ok', '', '{}', :p, :h)"),
                {"p": "0" * 64, "h": "1" * 64})
        with pytest.raises(Exception, match="append-only"):
            with engine.begin() as connection:
                connection.execute(text("DELETE FROM audit_events"))
    finally:
        engine.dispose()
