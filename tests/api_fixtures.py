from __future__ import annotations

import itertools
from collections.abc import Iterator
from contextlib import contextmanager

import pytest
from fastapi import Depends
from fastapi.testclient import TestClient
from sqlalchemy.orm import Session

from app.audit.service import Actor
from app.auth.service import create_user

PASSWORD = "correct horse battery"
_counter = itertools.count(1)


@pytest.fixture
def app(connection):
    from app.db import database_state, get_read_scope, get_read_session, get_session, unit_of_work
    from app.main import create_app

    application = create_app()

    def session_in_test_transaction() -> Iterator[Session]:
        with unit_of_work(Session(bind=connection, join_transaction_mode="create_savepoint",
                                  expire_on_commit=False, autoflush=False)) as session:
            yield session

    def read_session_in_test_transaction(session: Session = Depends(get_session, scope="function")) -> Session:  # noqa: B008
        return session  # the same session: two on one connection would interleave their savepoints

    @contextmanager
    def read_scope_in_test_transaction() -> Iterator[Session]:
        session = Session(bind=connection, join_transaction_mode="create_savepoint", expire_on_commit=False)
        try:
            yield session
        finally:
            session.close()

    def database_state_in_test_transaction() -> str:  # the test's open transaction holds SQLite's write lock
        connection.exec_driver_sql("SELECT 1")
        return "ok"

    application.dependency_overrides[get_session] = session_in_test_transaction
    application.dependency_overrides[database_state] = database_state_in_test_transaction
    application.dependency_overrides[get_read_scope] = lambda: read_scope_in_test_transaction
    application.dependency_overrides[get_read_session] = read_session_in_test_transaction
    return application


@pytest.fixture
def client(app) -> Iterator[TestClient]:
    with TestClient(app) as test_client:
        yield test_client


@pytest.fixture
def make_user(db):
    def factory(role: str = "officer", username: str | None = None, password: str = PASSWORD):
        user = create_user(db, username or f"{role}{next(_counter)}", password, role, actor=Actor(None, "test"))
        db.commit()
        return user

    return factory


@pytest.fixture
def login(client, make_user):
    """Returns Authorization headers for a fresh account of the given role."""

    def factory(role: str = "officer") -> dict[str, str]:
        user = make_user(role)
        response = client.post("/api/auth/token", data={"username": user.username, "password": PASSWORD})
        assert response.status_code == 200, response.text
        return {"Authorization": f"Bearer {response.json()['access_token']}"}

    return factory


@pytest.fixture
def officer(login):
    return login("officer")


@pytest.fixture
def analyst(login):
    return login("analyst")


@pytest.fixture
def admin(login):
    return login("admin")


def person_payload(external_id: str = "P-1", **overrides) -> dict:
    payload = {"external_id": external_id, "gender": "F", "age": 28, "height_cm": 162.0, "face_type": 4,
               "face_tone": 2, "eye_shape": 3, "eyebrow": 1, "lip": 6, "nose": 1, "special_mark": 1}
    payload.update(overrides)
    return payload


CSV_HEADER = "external_id,gender,age,height_cm,face_type,face_tone,eye_shape,eyebrow,lip,nose,special_mark\n"
