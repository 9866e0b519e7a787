"""No search waits on a training (issue 20): a learned method trains on a thread of its own ("background").

Before, a search of the rough-set method trained it inside the request when the views had changed, and
every other search of that method waited on the lock behind it: at 50,000 training views the first
search did not answer within 120 s. Now a search whose model is behind the data answers at once from the
previous model and says which views that model learned from; before the first model it answers 503 with
Retry-After; GET /api/search/methods shows each method's training.

Run on a database of their own with real commits, through the real app: the training thread reads with
sessions of its own, which cannot see the uncommitted transaction of the other API tests (those search
with EYEWITNESS_SEARCH_TRAINING=in_request, tests/conftest.py). The rough-set fit is held on a gate, so a
training lasts exactly as long as a test needs.
"""

from __future__ import annotations

import itertools
import threading
import time
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any

import pytest
from fastapi.testclient import TestClient
from sqlalchemy import text
from sqlalchemy.orm import Session, sessionmaker

from app.audit.service import Actor
from app.auth.service import create_user
from app.db import (get_read_scope, get_read_session, get_session, make_engine, sqlite_path, unit_of_work,
                    write_gate)
from app.search import service
from app.search.methods.roughset import RoughSetMethod
from app.search.service import SearchEngine
from tests.conftest import is_postgres
from tests.faults.deployment import Deployment

PASSWORD = "training-tests-password"
ATTRIBUTES = "gender,age,height_cm,face_type,face_tone,eye_shape,eyebrow,lip,nose,special_mark\n"
PERSON_COLUMNS, VIEW_COLUMNS = "external_id," + ATTRIBUTES, "person_external_id," + ATTRIBUTES
_names = itertools.count(1)


@pytest.fixture(scope="module")
def database(tmp_path_factory):
    """(url, write sessions, read sessions) of a migrated database of this module's own."""
    with Deployment(tmp_path_factory.mktemp("training"), "postgres" if is_postgres() else "sqlite",
                    seed=False) as d:
        engine = make_engine(d.url.replace("postgresql://", "postgresql+psycopg://", 1))
        options: dict[str, Any] = {"read_only": True}  # as app.db.get_read_sessionmaker
        if engine.dialect.name == "postgresql":
            options["isolation_level"] = "AUTOCOMMIT"
        writes = sessionmaker(bind=engine, expire_on_commit=False, autoflush=False)
        reads = sessionmaker(bind=engine.execution_options(**options), expire_on_commit=False,
                             autoflush=False)
        yield d.url, writes, reads
        engine.dispose()


class Served:
    def __init__(self, client: TestClient, engine: SearchEngine, url: str):
        self.client, self.engine, self.url = client, engine, url
        self.analyst = self._login("analyst")
        self.officer = self._login("officer")

    def _login(self, role: str) -> dict[str, str]:
        writes = self.client.app.state.test_writes
        username = f"{role}-training-{next(_names)}"
        with writes() as session:
            create_user(session, username, PASSWORD, role, actor=Actor(None, "test"))
            session.commit()
        response = self.client.post("/api/auth/token", data={"username": username, "password": PASSWORD})
        assert response.status_code == 200, response.text
        return {"Authorization": f"Bearer {response.json()['access_token']}"}

    def csv(self, path: str, body: str) -> None:
        response = self.client.post(path, headers={**self.analyst, "Content-Type": "text/csv"},
                                    content=body.encode())
        assert response.status_code == 200 and not response.json().get("errors"), response.text

    def search(self, description: dict[str, Any], method: str = "roughset"):  # noqa: ANN201
        return self.client.post("/api/search", headers=self.officer,
                                json={"description": description, "method": method, "limit": 30})

    def state(self, method: str = "roughset") -> dict[str, Any]:
        response = self.client.get("/api/search/methods", headers=self.officer)
        assert response.status_code == 200, response.text
        return next(m for m in response.json() if m["name"] == method)

    def wait_for_state(self, wanted: str, method: str = "roughset", timeout: float = 30) -> dict[str, Any]:
        deadline = time.monotonic() + timeout
        while True:
            state = self.state(method)
            if state["status"] == wanted or time.monotonic() > deadline:
                assert state["status"] == wanted, state
                return state
            time.sleep(0.05)


@pytest.fixture
def served(database, migrated_engine, monkeypatch) -> Iterator[Served]:
    """The real app on ``database``, its searches on an engine of its own that trains in the background."""
    from app.main import create_app

    url, writes, reads = database
    engine = SearchEngine(training="background", sessions=reads)
    monkeypatch.setattr(service, "ENGINE", engine)
    app = create_app()

    def write_session() -> Iterator[Session]:
        with unit_of_work(writes()) as session:
            yield session

    def read_session() -> Iterator[Session]:
        session = reads()
        try:
            yield session
        finally:
            session.close()

    app.dependency_overrides[get_session] = write_session
    app.dependency_overrides[get_read_session] = read_session
    app.dependency_overrides[get_read_scope] = lambda: contextmanager(read_session)
    app.state.test_writes = writes
    with TestClient(app) as client:
        yield Served(client, engine, url)


class Gate:
    """Holds every rough-set fit until ``open()`` (then fits, or raises ``error`` when set)."""

    def __init__(self, monkeypatch: pytest.MonkeyPatch):
        self.opened, self.entered = threading.Event(), threading.Event()
        self.error: Exception | None = None
        original = RoughSetMethod.fit

        def fit(method: RoughSetMethod, gallery, views) -> None:  # noqa: ANN001
            self.entered.set()
            if not self.opened.wait(10):  # (a search that trains in the request gives up, as a test fails)
                raise TimeoutError("the test never opened the gate")
            if self.error is not None:
                raise self.error
            original(method, gallery, views)

        monkeypatch.setattr(RoughSetMethod, "fit", fit)

    def open(self) -> None:
        self.opened.set()

    def close(self) -> None:
        self.opened.clear()
        self.entered.clear()


def record(k: int) -> dict[str, Any]:
    """Record k (k < 360 are all different: the face codes cycle with coprime periods); each test uses
    its own ks, so a view of one points at that record only."""
    return {"gender": "F" if k % 2 else "M", "age": 18 + 7 * k % 60, "height_cm": 150 + 3 * k % 50,
            "face_type": 1 + k % 8, "face_tone": 1 + k % 6, "eye_shape": 1 + (k + 3) % 8,
            "eyebrow": 1 + k % 5, "lip": 1 + k % 6, "nose": 1 + k % 9, "special_mark": 1}


def add_persons(served: Served, prefix: str, ks: range, views_each: int = 3) -> dict[int, str]:
    """Records ``prefix-k`` for k in ``ks`` with ``views_each`` training views each (their own values)."""
    names = {k: f"{prefix}-{k}" for k in ks}
    served.csv("/api/persons/import", PERSON_COLUMNS + "".join(
        f"{names[k]}," + ",".join(str(v) for v in record(k).values()) + "\n" for k in ks))
    add_views(served, {k: names[k] for k in ks}, views_each)
    return names


def add_views(served: Served, names: dict[int, str], views_each: int) -> None:
    served.csv("/api/views/import", VIEW_COLUMNS + "".join(
        f"{names[k]}," + ",".join(str(v) for v in record(k).values()) + "\n"
        for k in names for _ in range(views_each)))


def stored_views(served: Served) -> int:
    """The live views of live records, counted here (what a model of the current views learns from)."""
    with served.client.app.state.test_writes() as session:
        return session.scalar(text("SELECT count(*) FROM training_views v JOIN persons p ON p.id = v.person_id "
                                   "WHERE v.deleted_at IS NULL AND p.deleted_at IS NULL"))


def first_model(served: Served, description: dict[str, Any]) -> dict[str, Any]:
    """Trains the first rough-set model (the first search starts it) and returns its state."""
    assert served.search(description).status_code == 503
    return served.wait_for_state("ready")


def test_a_search_before_the_first_model_is_told_when_to_try_again(served, monkeypatch):
    gate = Gate(monkeypatch)
    add_persons(served, "FIRST", range(0, 6))
    n = stored_views(served)
    first = served.state()  # asked before any search: the listing starts the first training
    assert first["status"] == "training" and first["state"] == "training" and first["stale"] is True

    started = time.monotonic()
    response = served.search(record(2))
    assert time.monotonic() - started < 5, "the search waited for the training"
    assert response.status_code == 503, response.text
    body = response.json()
    assert body["error"] == "model_training"
    retry = int(response.headers["Retry-After"])
    assert 1 <= retry <= 600 and body["detail"]["retry_after"] == retry
    assert f"rough-set model is being trained on {n} views; try again in about {retry} s" in body["message"]
    query = served.search(record(2), method="query")  # the other methods answer meanwhile
    assert query.status_code == 200 and query.json()["model"]["current"] is True

    assert gate.entered.wait(10)
    state = served.state()
    assert state["status"] == "training" and state["training_since"] and state["training_views"] == n
    assert state["stale"] is True and state["views"] is None
    if sqlite_path(served.url):  # no read transaction stays open during the fit (it blocks the checkpoint)
        held = write_gate(sqlite_path(served.url)).open_transactions.values()
        assert not [kind for thread, kind, _since in held if thread.startswith("train-")], list(held)

    gate.open()
    state = served.wait_for_state("ready")
    assert state["state"] == "ready"  # the contract's field
    assert state["views"] == n and state["trained_on"] == n and state["trained_at"]
    assert state["stale"] is False and state["training_since"] is None and state["error"] is None
    answer = served.search(record(2))
    assert answer.status_code == 200, answer.text
    model = answer.json()["model"]
    assert model["views"] == n and model["current"] is True
    assert model["version"] == answer.json()["model_version"]
    assert answer.json()["results"][0]["person"]["external_id"] == "FIRST-2"


def test_a_retraining_answers_from_the_previous_model_and_says_so(served, monkeypatch):
    gate = Gate(monkeypatch)
    gate.open()
    names = add_persons(served, "PREV", range(10, 18))
    trained = first_model(served, record(10))
    old = trained["views"]
    old_answer = served.search(record(15)).json()
    assert old_answer["model"]["current"] is True

    # Newer data: views of two more records, and the lowest record (with views) deleted, so every later
    # record sits one row earlier in the gallery than when the model was trained.
    gate.close()
    add_persons(served, "PREV", range(18, 20))
    first = served.client.get(f"/api/persons?search={names[10]}", headers=served.analyst).json()["items"][0]
    assert served.client.delete(f"/api/persons/{first['id']}", headers=served.analyst).status_code == 204
    new = stored_views(served)
    assert new != old

    started = time.monotonic()
    response = served.search(record(15))
    assert time.monotonic() - started < 5, "the search waited for the training"
    assert response.status_code == 200, response.text
    body = response.json()
    assert body["model"] == {**old_answer["model"], "current": False} and body["model"]["views"] == old
    assert body["model_version"] == old_answer["model_version"]
    shown = [r["person"]["external_id"] for r in body["results"]]
    assert shown[0] == names[15], shown  # the previous model's persons found by id in the newer gallery
    assert names[10] not in shown and names[10] not in [  # a record deleted since is never shown
        r["person"]["external_id"] for r in served.search(record(10)).json()["results"]]

    assert gate.entered.wait(10)
    state = served.state()
    assert state["status"] == "training" and state["stale"] is True
    assert state["views"] == old and state["training_views"] == new

    gate.open()
    state = served.wait_for_state("ready")
    assert state["views"] == new and state["stale"] is False
    body = served.search(record(19)).json()
    assert body["model"]["current"] is True and body["model"]["views"] == new
    assert body["model_version"] != old_answer["model_version"]
    assert body["results"][0]["person"]["external_id"] == "PREV-19"  # learned only by the new model


def test_a_failed_training_is_shown_and_retried_by_the_next_search(served, monkeypatch, caplog):
    gate = Gate(monkeypatch)
    gate.error = RuntimeError("out of memory while finding reducts")
    gate.open()
    add_persons(served, "FAIL", range(30, 34))

    assert served.search(record(31)).status_code == 503
    state = served.wait_for_state("failed")
    assert "out of memory while finding reducts" in state["error"] and state["stale"] is True
    assert "training roughset in the background failed" in caplog.text

    gate.close()
    gate.error = None
    response = served.search(record(31))  # the next search trains again
    assert response.status_code == 503
    assert "last training failed (RuntimeError: out of memory" in response.json()["message"]
    assert gate.entered.wait(10) and served.state()["status"] == "training"
    gate.open()
    state = served.wait_for_state("ready")
    assert state["error"] is None and state["views"] == stored_views(served)

    # A failed retraining: the previous model still answers, saying it is not of the current views.
    gate.error = RuntimeError("killed")
    add_views(served, {31: "FAIL-31"}, 2)
    body = served.search(record(31)).json()
    assert body["model"]["current"] is False and body["model"]["views"] == state["views"]
    failed = served.wait_for_state("failed")
    assert "killed" in failed["error"] and failed["views"] == state["views"] and failed["stale"] is True
    assert served.search(record(31)).json()["model"]["current"] is False  # (and retried: it fails again)
