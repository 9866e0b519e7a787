"""Real processes against a real database of their own: the API server and sketch workers.

Each test gets a fresh database (a SQLite file, or a PostgreSQL database created for it when
TEST_DATABASE_URL is PostgreSQL), migrated and seeded by the CLI exactly as a deployment would be.
"""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
import time
import uuid
from pathlib import Path

import httpx
import pytest

from tests.conftest import TEST_DATABASE_URL, is_postgres

ROOT = Path(__file__).resolve().parents[2]
PASSWORD = "initial-password-for-tests"


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Deployment:
    def __init__(self, tmp: Path):
        self.tmp = tmp
        self.processes: list[subprocess.Popen] = []
        if is_postgres():
            import psycopg

            self.dbname = f"eyewitness_jobs_{uuid.uuid4().hex[:8]}"
            admin_url = TEST_DATABASE_URL.replace("postgresql+psycopg://", "postgresql://")
            with psycopg.connect(admin_url, autocommit=True) as conn:
                conn.execute(f'CREATE DATABASE "{self.dbname}"')
            self.url = admin_url.rsplit("/", 1)[0] + "/" + self.dbname
        else:
            self.dbname = None
            self.url = f"sqlite:///{tmp / 'jobs.db'}"
        self.env = {**os.environ, "DATABASE_URL": self.url, "EYEWITNESS_DATA_DIR": str(tmp / "var"),
                    "EYEWITNESS_INITIAL_PASSWORD": PASSWORD, "EYEWITNESS_EMBEDDED_WORKER": "false",
                    "EYEWITNESS_JOB_HEARTBEAT_SECONDS": "1", "EYEWITNESS_JOB_STALE_SECONDS": "4",
                    "EYEWITNESS_ENVIRONMENT": "test", "PYTHONUNBUFFERED": "1"}
        self.cli("migrate")
        self.cli("seed")
        self.port = free_port()
        self.base = f"http://127.0.0.1:{self.port}"

    def cli(self, *args: str, env: dict | None = None) -> str:
        result = subprocess.run([sys.executable, "-m", "app", *args], cwd=ROOT, env=env or self.env,
                                capture_output=True, text=True, timeout=180)
        assert result.returncode == 0, result.stderr[-2000:]
        return result.stdout

    def start(self, *args: str, log: str, **extra_env: str) -> subprocess.Popen:
        handle = open(self.tmp / log, "ab")
        process = subprocess.Popen([sys.executable, "-m", "app", *args], cwd=ROOT, env={**self.env, **extra_env},
                                   stdout=handle, stderr=subprocess.STDOUT, start_new_session=True)
        self.processes.append(process)
        return process

    def serve(self, **extra_env: str) -> subprocess.Popen:
        process = self.start("serve", "--port", str(self.port), log="serve.log", **extra_env)
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:
            try:
                if httpx.get(f"{self.base}/api/health", timeout=2).status_code == 200:
                    return process
            except httpx.HTTPError:
                pass
            assert process.poll() is None, (self.tmp / "serve.log").read_text()[-3000:]
            time.sleep(0.3)
        raise AssertionError("the server did not come up")

    def worker(self, name: str = "worker", **extra_env: str) -> subprocess.Popen:
        return self.start("worker", log=f"{name}.log", **extra_env)

    def token(self, username: str = "officer") -> dict[str, str]:
        response = httpx.post(f"{self.base}/api/auth/token", data={"username": username, "password": PASSWORD})
        assert response.status_code == 200, response.text
        return {"Authorization": f"Bearer {response.json()['access_token']}"}

    def close(self) -> None:
        for process in self.processes:
            if process.poll() is None:
                os.killpg(process.pid, signal.SIGTERM)
        for process in self.processes:
            try:
                process.wait(timeout=15)
            except subprocess.TimeoutExpired:
                os.killpg(process.pid, signal.SIGKILL)
        if self.dbname:
            import psycopg

            admin_url = TEST_DATABASE_URL.replace("postgresql+psycopg://", "postgresql://")
            with psycopg.connect(admin_url, autocommit=True) as conn:
                conn.execute(f'DROP DATABASE IF EXISTS "{self.dbname}" WITH (FORCE)')


@pytest.fixture
def deployment(tmp_path):
    d = Deployment(tmp_path)
    yield d
    d.close()


def wait_for(predicate, timeout: float, interval: float = 0.5, what: str = "condition"):
    deadline = time.monotonic() + timeout
    last = None
    while time.monotonic() < deadline:
        last = predicate()
        if last:
            return last
        time.sleep(interval)
    raise AssertionError(f"timed out waiting for {what}; last value: {last!r}")
