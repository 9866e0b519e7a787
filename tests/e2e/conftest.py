"""End-to-end fixtures: the real server on a fresh database, driven by Debian's Chromium.

One server per test session (migrate, seed, serve), one browser; each test gets a new browser context (its
own cookies) and leaves screenshots in test-artifacts/screenshots/. The database is a fresh SQLite file
with the embedded worker, or, when TEST_DATABASE_URL is PostgreSQL, a fresh PostgreSQL database with a
separate `python -m app worker` process: the deployed shape.
"""

from __future__ import annotations

import contextlib
import itertools
import os
import shutil
import socket
import subprocess
import sys
import tempfile
import time
import urllib.request
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

import pytest

from tests.conftest import TEST_DATABASE_URL
from tests.e2e.support import AXE, CHROMIUM, CHROMIUM_ARGS, DESKTOP, DIST, PASSWORD, ROOT, TABLET, Server


_SERVERS = itertools.count(1)


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="session")
def server() -> Iterator[Server]:
    with serving() as running:
        yield running


@contextlib.contextmanager
def serving(settings: dict[str, str] | None = None) -> Iterator[Server]:
    """A migrated, seeded server on a fresh database (``settings``: EYEWITNESS_* variables added), stopped
    and its database dropped afterwards."""
    if not (DIST / "index.html").is_file():
        pytest.fail("frontend/dist is not built: run `make frontend/dist/index.html` (make test does it)")
    tmp = Path(tempfile.mkdtemp(prefix="eyewitness-e2e-"))
    env = {k: v for k, v in os.environ.items() if not k.startswith("EYEWITNESS_")}
    postgres = TEST_DATABASE_URL.startswith("postgres")
    dbname = None
    if postgres:
        import psycopg

        dbname = f"eyewitness_e2e_{os.getpid()}_{next(_SERVERS)}"  # (two servers may run at once)
        admin = TEST_DATABASE_URL.replace("postgresql+psycopg://", "postgresql://")
        with psycopg.connect(admin, autocommit=True) as conn:
            conn.execute(f'DROP DATABASE IF EXISTS "{dbname}" WITH (FORCE)')
            conn.execute(f'CREATE DATABASE "{dbname}"')
        database_url = TEST_DATABASE_URL.rsplit("/", 1)[0] + "/" + dbname
    else:
        database_url = f"sqlite:///{tmp / 'e2e.db'}"
    env.update({
        "DATABASE_URL": database_url,
        "EYEWITNESS_DATA_DIR": str(tmp / "var"),
        "EYEWITNESS_INITIAL_PASSWORD": PASSWORD,
        "EYEWITNESS_FRONTEND_DIST": str(DIST),
        "EYEWITNESS_EMBEDDED_WORKER": "false" if postgres else "true",
        "EYEWITNESS_ENVIRONMENT": "development",
        "MUJOCO_GL": env.get("MUJOCO_GL", "disable"),
    })
    env.update(settings or {})
    python = sys.executable
    log = open(tmp / "server.log", "w")  # noqa: SIM115 - closed at teardown
    for command in (["migrate"], ["seed"]):
        subprocess.run([python, "-m", "app", *command], cwd=ROOT, env=env, check=True, stdout=log, stderr=log,
                       timeout=180)
    port = _free_port()
    process = subprocess.Popen([python, "-m", "app", "serve", "--host", "127.0.0.1", "--port", str(port)],
                               cwd=ROOT, env=env, stdout=log, stderr=subprocess.STDOUT)
    worker = None
    if postgres:
        worker = subprocess.Popen([python, "-m", "app", "worker"], cwd=ROOT, env=env, stdout=log,
                                  stderr=subprocess.STDOUT)
    url = f"http://127.0.0.1:{port}"
    deadline = time.monotonic() + 60
    while True:
        if process.poll() is not None:
            log.flush()
            pytest.fail(f"the server exited ({process.returncode}):\n{(tmp / 'server.log').read_text()[-3000:]}")
        try:
            with urllib.request.urlopen(url + "/api/health", timeout=2) as response:
                if response.status == 200:
                    break
        except OSError:
            pass
        if time.monotonic() > deadline:
            process.kill()
            pytest.fail(f"the server did not answer /api/health:\n{(tmp / 'server.log').read_text()[-3000:]}")
        time.sleep(0.3)
    try:
        yield Server(url, tmp / "var", process)
    finally:
        _stop(process, worker, log, dbname, tmp)


def _stop(process, worker, log, dbname, tmp) -> None:  # noqa: ANN001
    for child in (process, worker):
        if child is None:
            continue
        child.terminate()
        try:
            child.wait(timeout=15)
        except subprocess.TimeoutExpired:
            child.kill()
            child.wait(timeout=5)
    log.close()
    if dbname:
        import psycopg

        with psycopg.connect(TEST_DATABASE_URL.replace("postgresql+psycopg://", "postgresql://"),
                             autocommit=True) as conn:
            conn.execute(f'DROP DATABASE IF EXISTS "{dbname}" WITH (FORCE)')
    shutil.rmtree(tmp, ignore_errors=True)


@pytest.fixture(scope="session")
def browser():
    if not Path(CHROMIUM).exists():
        pytest.fail(f"{CHROMIUM} is missing: `apt-get install -y chromium` (make test does it)")
    from playwright.sync_api import sync_playwright

    with sync_playwright() as playwright:
        browser = playwright.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
        yield browser
        browser.close()


def _new_page(browser, server: Server, viewport: dict):
    context = browser.new_context(base_url=server.url, viewport=viewport, locale="en-GB")
    context.set_default_timeout(10_000)
    page = context.new_page()
    # Uncaught script errors and CSP refusals fail the test at teardown (the page "worked" only by luck).
    page.broken = []  # type: ignore[attr-defined]
    page.on("console", lambda m: m.type == "error" and "Content Security Policy" in m.text  # type: ignore[attr-defined]
            and page.broken.append(m.text))
    page.on("pageerror", lambda e: page.broken.append(f"uncaught: {e}"))  # type: ignore[attr-defined]
    # Failed API answers, for the failure message of a test that meets one it did not expect.
    page.http_errors = []  # type: ignore[attr-defined]
    page.on("response", lambda r: r.status >= 400 and page.http_errors.append(  # type: ignore[attr-defined]
        f"{r.request.method} {r.url} -> {r.status}"))
    return context, page


@pytest.fixture
def page(browser, server):
    context, page = _new_page(browser, server, DESKTOP)
    yield page
    context.close()
    assert not page.broken, f"script errors or CSP violations in the console: {page.broken}"


@pytest.fixture
def tablet_page(browser, server):
    context, page = _new_page(browser, server, TABLET)
    yield page
    context.close()
    assert not page.broken, f"script errors or CSP violations in the console: {page.broken}"


@pytest.fixture(scope="session")
def axe_source() -> str:
    if not AXE.is_file():
        pytest.fail("frontend/node_modules/axe-core is missing: run `npm ci` in frontend/ (make test does it)")
    return AXE.read_text()
