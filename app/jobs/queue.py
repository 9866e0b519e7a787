"""The Huey queue: SQLite file next to the embedded database, PostgreSQL when deployed.

The queue only carries "run job N" messages; the job row in the app database is the truth (status,
progress, attempts, heartbeat), so a lost message or a dead worker is repaired by the sweeper.
"""

from __future__ import annotations

from functools import lru_cache

from huey import Huey, PostgresHuey, SqliteHuey

from app.config import get_settings
from app.db import sqlite_path


@lru_cache
def get_huey() -> Huey:
    settings = get_settings()
    url = settings.huey_url or settings.database_url
    if url.startswith("sqlite"):
        path = sqlite_path(url)
        path = str(settings.data_dir / "huey.db") if path is None else path.rsplit(".", 1)[0] + ".huey.db"
        settings.data_dir.mkdir(parents=True, exist_ok=True)
        return SqliteHuey(name="eyewitness", filename=path, utc=True)
    dsn = url.replace("postgresql+psycopg://", "postgresql://", 1)
    return _postgres_huey(dsn)


_SCHEMA_LOCK = 7_204_116


def _postgres_huey(dsn: str) -> Huey:
    """PostgresHuey creates its tables on construction with CREATE TABLE IF NOT EXISTS, which is not safe
    when several workers start at once (duplicate pg_type rows): serialise it on an advisory lock."""
    import psycopg

    with psycopg.connect(dsn, autocommit=True) as conn:
        conn.execute("SELECT pg_advisory_lock(%s)", (_SCHEMA_LOCK,))
        try:
            return PostgresHuey(name="eyewitness", dsn=dsn, utc=True)
        finally:
            conn.execute("SELECT pg_advisory_unlock(%s)", (_SCHEMA_LOCK,))


huey = get_huey()
