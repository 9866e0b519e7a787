"""One Settings object for the whole service, read from the environment with safe embedded defaults."""

from __future__ import annotations

import logging
from functools import lru_cache
from pathlib import Path
from typing import Literal

from pydantic import Field, SecretStr, model_validator
from pydantic_settings import BaseSettings, SettingsConfigDict

ROOT = Path(__file__).resolve().parent.parent
LIVENESS_ACTIONS = ("blink", "open_mouth", "turn_left", "turn_right")  # the contract's (app/liveness/analysis.py)


class Settings(BaseSettings):
    model_config = SettingsConfigDict(env_prefix="EYEWITNESS_", extra="ignore")

    # The contract's names are unprefixed: DATABASE_URL and PORT.
    database_url: str = Field(default="", validation_alias="DATABASE_URL")
    port: int = Field(default=8000, validation_alias="PORT")
    host: str = "127.0.0.1"
    environment: str = "development"  # development | production | test
    data_dir: Path = ROOT / "var"
    frontend_dist: Path = ROOT / "frontend" / "dist"
    seed_dir: Path = ROOT / "seed_data"

    # Sessions (issue: 30-minute idle, 12-hour absolute expiry).
    token_idle_minutes: int = 30
    token_absolute_hours: int = 12
    # Logins (issue 17 item 6, app/auth/throttle.py): login_max_failures wrong passwords for one
    # username from one source lock that pair for login_lockout_minutes; failures from all sources
    # together past login_account_failures back that username off (1, 2, 4 ... s, at most
    # login_backoff_max_seconds) everywhere but a source it logged in from within
    # login_trusted_source_days. Unknown usernames are counted the same way.
    login_max_failures: int = 5
    login_lockout_minutes: int = 10
    login_account_failures: int = 20
    login_backoff_max_seconds: int = 300
    login_trusted_source_days: int = 30
    # Reverse proxies trusted to name the client in X-Forwarded-For (uvicorn's forwarded_allow_ips,
    # e.g. "10.0.0.2"); empty: the connection's address is the client's. Behind a proxy, set it, or
    # every login comes from one source and the lockout is per account again.
    forwarded_allow_ips: str = ""
    cookie_secure: bool = False  # set true behind TLS in production
    cookie_name: str = "eyewitness_session"

    # Requests run in a thread pool of this size; the database pool holds two connections per thread
    # (a request may hold its read session while its write session asks for one), so it cannot starve.
    request_threads: int = 16
    serve_workers: int = 1  # uvicorn processes for `serve`; under load, cores + 1 (docs/findings.md B11)
    # uvicorn's per-request access log line (the audit trail records searches and views either way);
    # off where a reverse proxy keeps the access log.
    access_log: bool = True
    db_lock_timeout_ms: int = 10_000  # PostgreSQL: a lock waited on longer becomes a clean 503

    # Jobs: the embedded default runs a worker inside `serve`; PostgreSQL deployments run `worker`s.
    embedded_worker: bool | None = None  # None: on for SQLite, off for PostgreSQL
    worker_threads: int = 1
    job_heartbeat_seconds: float = 5.0
    job_stale_seconds: float = 60.0
    job_max_attempts: int = 3
    huey_url: str = ""  # empty: SQLite queue next to the database, or the same PostgreSQL database
    retrain_in_background: bool = True  # learned methods retrain on a thread after views change
    # Where a learned method (roughset, witness_model) trains when its model is behind the data:
    # "background": on a thread of its own; a search answers at once from the previous model (saying
    # which views it learned from), or 503 with Retry-After before the first model. "in_request": the
    # search trains what it needs itself and waits (small embedded databases, and tests whose data
    # lives in one uncommitted transaction that a thread's own session cannot see).
    search_training: Literal["background", "in_request"] = "background"
    # Where a record photo's 7 condition-matched face templates are computed (app/faces/service.py):
    # "background": after the upload's commit, on a thread (the upload answers after the face, its clean
    # embedding, ROI and SIFT; searches use the clean template until the rest is stored); "in_request":
    # in the upload itself (tests, whose data lives in one uncommitted transaction).
    face_templates: Literal["background", "in_request"] = "background"
    warm_up: bool = True  # each server process loads the gallery and trains the models as it starts
    # Each server process checks for data changes made through the others this often and rebuilds the
    # gallery and models it holds before a search needs them (0 = off: the next search rebuilds).
    follow_changes_seconds: float = 1.0

    # Caps the SQLite file (pages of 4 KiB; 0 = no cap): a full disk made reproducible, and a quota.
    sqlite_max_page_count: int = 0

    # The audit trail's anchors (app/audit/anchor.py, SECURITY.md): every few seconds, when the chain's
    # head moved, a server process appends its id, row count and hash, HMAC-signed with a key the
    # database does not hold, to a file outside the database; `audit-verify` checks the table against it.
    audit_key: SecretStr = SecretStr("")  # empty: made into <data_dir>/audit-anchor.key (not in production)
    audit_anchor_path: Path | None = None  # default <data_dir>/audit-anchors.log
    audit_anchor_seconds: float = 30.0  # 0 = no anchoring; rows newer than the last anchor are not covered

    # Limits on input.
    max_csv_bytes: int = 20 * 1024 * 1024
    max_csv_rows: int = 200_000
    max_photo_bytes: int = 10 * 1024 * 1024
    max_free_text: int = 10_000
    # Request bodies, refused with 413 before they are read past these (app/guard.py): JSON of a few
    # fields (a statement with its free recall is under 100 kB), and the analyses that take tables.
    max_json_bytes: int = 256 * 1024
    max_analysis_bytes: int = 4 * 1024 * 1024
    # Liveness (app/liveness): a challenge is answered within this many seconds of being issued; the
    # upload is capped in bytes (a browser's VP8 at 2.5 Mbit/s is ~0.3 MB/s) and in recorded seconds.
    liveness_challenge_seconds: int = 120
    max_video_bytes: int = 25 * 1024 * 1024
    liveness_max_video_seconds: float = 20.0  # the console records 1 s + 3 s per action (4 at most) + 0.5 s
    # Tests only (refused in any other environment): every challenge gets these actions, comma-separated,
    # so a recorded real video can answer it. No route can set or read it.
    liveness_test_actions: str = ""

    @model_validator(mode="after")
    def _defaults(self) -> "Settings":
        if not self.database_url:
            self.database_url = f"sqlite:///{self.data_dir / 'eyewitness.db'}"
        if self.database_url.startswith("postgres://"):
            self.database_url = "postgresql+psycopg://" + self.database_url[len("postgres://"):]
        elif self.database_url.startswith("postgresql://"):
            self.database_url = "postgresql+psycopg://" + self.database_url[len("postgresql://"):]
        if self.embedded_worker is None:
            self.embedded_worker = self.is_sqlite
        if self.environment == "production" and not self.cookie_secure:
            raise ValueError("EYEWITNESS_COOKIE_SECURE must be true when EYEWITNESS_ENVIRONMENT=production")
        if self.liveness_test_actions:
            if self.environment != "test":
                raise ValueError("EYEWITNESS_LIVENESS_TEST_ACTIONS is refused outside EYEWITNESS_ENVIRONMENT=test")
            unknown = [a for a in self.liveness_test_actions.split(",") if a.strip() not in LIVENESS_ACTIONS]
            if unknown:
                raise ValueError(f"EYEWITNESS_LIVENESS_TEST_ACTIONS: unknown actions {unknown}; allowed {list(LIVENESS_ACTIONS)}")
        if self.audit_anchor_path is None:
            self.audit_anchor_path = self.data_dir / "audit-anchors.log"
        if self.environment == "production" and len(self.audit_key.get_secret_value()) < 32:
            raise ValueError("EYEWITNESS_AUDIT_KEY (32 characters or more, kept out of the database) must be set "
                             "when EYEWITNESS_ENVIRONMENT=production")
        return self

    @property
    def is_sqlite(self) -> bool:
        return self.database_url.startswith("sqlite")


@lru_cache
def get_settings() -> Settings:
    return Settings()


LOG_FORMAT = "%(asctime)s [%(process)d] %(levelname)s %(name)s: %(message)s"


def configure_logging() -> None:
    """The app's log lines (INFO and up) on stderr, once per process: the CLI's, and each process that
    `serve --workers N` spawns (uvicorn configures only its own loggers there)."""
    logging.basicConfig(level=logging.INFO, format=LOG_FORMAT)
