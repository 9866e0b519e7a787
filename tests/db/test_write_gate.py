"""SQLite writers take turns at the write gate (app.db.WriteGate), across threads and processes.

Before it, waiting writers sat in SQLite's busy handler, sleeping up to 100 ms at a time while the lock
was often free: with two server processes the load test's p99 was near 1 s against a p50 of 36 ms.
"""

from __future__ import annotations

import fcntl
import os
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest
from sqlalchemy import text
from sqlalchemy.exc import OperationalError

from app.db import WriteGate, make_engine
from tests.conftest import is_postgres

pytestmark = pytest.mark.skipif(is_postgres(), reason="the gate is SQLite's")
ROOT = Path(__file__).resolve().parents[2]


def taken_elsewhere(path: Path) -> bool:
    """Whether another process holds the gate (a second open file takes flock like another process)."""
    fd = os.open(str(path) + ".write-lock", os.O_RDWR | os.O_CREAT)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        fcntl.flock(fd, fcntl.LOCK_UN)
        return False
    except BlockingIOError:
        return True
    finally:
        os.close(fd)


@pytest.fixture
def database(tmp_path):
    path = tmp_path / "gate.db"
    engine = make_engine(f"sqlite:///{path}")
    with engine.begin() as connection:
        connection.execute(text("CREATE TABLE t (n INTEGER PRIMARY KEY, who TEXT)"))
    yield path, engine
    engine.dispose()


def test_a_write_transaction_holds_the_gate_until_it_ends(database):
    path, engine = database
    assert not taken_elsewhere(path)
    with engine.connect() as connection:
        with connection.begin():
            connection.execute(text("INSERT INTO t (who) VALUES ('a')"))
            assert taken_elsewhere(path)
        assert not taken_elsewhere(path), "not given back after commit"
        transaction = connection.begin()
        connection.execute(text("INSERT INTO t (who) VALUES ('b')"))
        transaction.rollback()
        assert not taken_elsewhere(path), "not given back after rollback"
        with pytest.raises(OperationalError), connection.begin():
            connection.execute(text("INSERT INTO nowhere VALUES (1)"))
        assert not taken_elsewhere(path), "not given back after a failed statement"
    with engine.connect().execution_options(read_only=True) as reader, reader.begin():
        reader.execute(text("SELECT count(*) FROM t"))
        assert not taken_elsewhere(path), "a read-only transaction took the write gate"


def test_a_writer_that_never_gets_a_turn_fails_cleanly(tmp_path):
    gate = WriteGate(str(tmp_path / "x.db"), timeout=0.2)
    fd = os.open(gate.path, os.O_RDWR | os.O_CREAT)
    fcntl.flock(fd, fcntl.LOCK_EX)
    try:
        with pytest.raises(OperationalError, match="database is locked"):
            gate.acquire()
        assert not gate.held_here(), "the thread lock stayed taken after the timeout"
    finally:
        os.close(fd)
    gate.acquire()
    gate.release()


WRITER = textwrap.dedent("""
    import sys, threading
    from sqlalchemy import text
    from app.db import make_engine
    engine = make_engine(sys.argv[1])
    def work(k):
        for i in range(40):
            with engine.begin() as c:
                n = c.execute(text("SELECT count(*) FROM t")).scalar()
                c.execute(text("INSERT INTO t (who) VALUES (:w)"), {"w": f"{sys.argv[2]}-{k}-{n}"})
    threads = [threading.Thread(target=work, args=(k,)) for k in range(4)]
    [t.start() for t in threads]; [t.join() for t in threads]
""")


def test_writers_in_two_processes_all_get_their_turn(database):
    path, engine = database
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    processes = [subprocess.Popen([sys.executable, "-c", WRITER, f"sqlite:///{path}", name], cwd=ROOT, env=env,
                                  stderr=subprocess.PIPE, text=True) for name in ("p", "q")]
    errors = [p.communicate(timeout=120)[1] for p in processes]
    assert [p.returncode for p in processes] == [0, 0], errors
    with engine.connect() as connection:
        rows = connection.execute(text("SELECT who FROM t")).scalars().all()
    assert len(rows) == 2 * 4 * 40
    # Each writer counted the rows inside its own turn: the counts seen are 0..319, each exactly once.
    assert sorted(int(w.rsplit("-", 1)[1]) for w in rows) == list(range(320))
