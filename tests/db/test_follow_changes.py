"""A server process rebuilds what its searches use when another process changed the data, before a search
needs it (app.search.service.ChangeFollower).

Run on a database of their own with real commits (as tests/db/test_touch.py): the follower reads with
sessions of its own. Before, a process saw a change made through another one only in its next search,
which then waited for the gallery read and the training with every other search of the process queued
behind it: 1-4 s after a 100,000-record import (FINDINGS.md B16).
"""

from __future__ import annotations

import time

import pytest
from sqlalchemy.orm import sessionmaker

from app.audit.service import Actor
from app.db import make_engine
from app.persons import service as persons
from app.persons.schemas import PersonCreate
from app.search.service import ChangeFollower, SearchEngine
from tests.conftest import is_postgres
from tests.faults.deployment import Deployment
from tests.search.conftest import record

ACTOR = Actor(None, "test")


@pytest.fixture(scope="module")
def made(tmp_path_factory):
    with Deployment(tmp_path_factory.mktemp("follow"), "postgres" if is_postgres() else "sqlite") as d:
        engine = make_engine(d.url.replace("postgresql://", "postgresql+psycopg://", 1))
        yield sessionmaker(bind=engine, expire_on_commit=False)
        engine.dispose()


def _add(made, external_id: str) -> int:  # as another server process would: its own session, committed
    with made() as session:
        person = persons.create(session, PersonCreate(external_id=external_id, **record(age=33)), ACTOR)
        session.commit()
        return person.id


def test_a_round_rebuilds_only_the_stale_methods_in_use(made):
    engine = SearchEngine()
    with made() as session:
        engine.prepared(session, "query")  # a search of this process: query is in use
    follower = ChangeFollower(engine, made, interval=60, in_use_seconds=600)
    assert follower.follow() == []  # nothing changed
    added = _add(made, "FC-1")
    assert added not in engine._gallery.ids
    assert follower.follow() == ["query"]  # witness_model and roughset were never searched here
    assert added in engine._gallery.ids and set(engine._models) == {"query"}
    assert follower.follow() == [] and follower.rebuilds == 1
    with made() as session:  # the next search finds everything current: nothing rebuilt in it
        loads = engine.full_loads
        model, gallery = engine.prepared(session, "query")
        assert gallery is engine._gallery and engine.full_loads == loads


def test_a_method_not_searched_lately_is_left_to_its_next_search(made):
    engine = SearchEngine()
    with made() as session:
        engine.prepared(session, "query")
    _add(made, "FC-2")
    follower = ChangeFollower(engine, made, interval=60, in_use_seconds=0)
    time.sleep(0.01)
    assert follower.follow() == [] and follower.rebuilds == 0


def test_the_thread_follows_a_change_by_itself(made):
    engine = SearchEngine()
    with made() as session:
        engine.prepared(session, "query")
    follower = engine.follow_changes(made, interval=0.05)
    try:
        added = _add(made, "FC-3")
        deadline = time.monotonic() + 10
        while added not in engine._gallery.ids and time.monotonic() < deadline:
            time.sleep(0.02)
        assert added in engine._gallery.ids
    finally:
        follower.stop()
    assert not follower._thread.is_alive()
