"""Migration 0005: stored statements keep their meaning (a band's middle the console stored becomes the
band's range), views gain a range's end, and both go back down."""

from __future__ import annotations

import json

from sqlalchemy import create_engine, text

from tests.migrations.test_migrations import fresh_url, run_cli  # noqa: F401 - the fixture

BEFORE = [  # (age, height_cm) as stored before 0005 -> as said after it
    ((33, 178.0), ({"from": 31, "to": 35}, {"from": 174, "to": 183})),   # console picks: 31-35, 5.7-6.0 ft
    ((18, 129.0), ({"from": 15, "to": 20}, {"from": 120, "to": 137})),   # 15-20 (17.5 rounded up), under 4.5 ft
    ((34, 177.5), (34, 177.5)),                                          # typed exact values: unchanged
    ((None, 216.0), (None, {"from": 201, "to": 230})),                   # over 6.6 ft
]


def _insert_statements(url: str) -> None:
    engine = create_engine(url)
    try:
        with engine.begin() as c:
            c.execute(text("INSERT INTO users (id, username, full_name, password_hash, role, is_active, failed_logins, "
                           "created_at, updated_at) VALUES (1, 'u', 'U', 'x', 'officer', true, 0, CURRENT_TIMESTAMP, "
                           "CURRENT_TIMESTAMP)"))
            c.execute(text("INSERT INTO cases (id, reference, title, notes, status, created_by_id, created_by, "
                           "created_at) VALUES (1, 'K', 't', '', 'open', 1, 'u', CURRENT_TIMESTAMP)"))
            for i, ((age, height), _after) in enumerate(BEFORE, start=1):
                answers = json.dumps({"gender": "M", "age": age, "height_cm": height, "nose": 2})
                c.execute(text("INSERT INTO statements (id, case_id, witness, version, answers, confidences, "
                               "free_recall, viewing_condition, condition_notes, correction_reason, entered_by_id, "
                               "entered_by, entered_at) VALUES (:id, 1, 'A', 1, :a, '{}', '', 'viewed', '', '', 1, "
                               "'u', CURRENT_TIMESTAMP)"), {"id": i, "a": answers})
    finally:
        engine.dispose()


def _answers(url: str) -> list[dict]:
    engine = create_engine(url)
    try:
        with engine.connect() as c:
            rows = c.execute(text("SELECT answers FROM statements ORDER BY id")).scalars().all()
    finally:
        engine.dispose()
    return [json.loads(r) if isinstance(r, str) else r for r in rows]


def test_0005_reads_console_band_middles_as_ranges_and_back(fresh_url):  # noqa: F811
    run_cli(fresh_url, "migrate", "0004")
    _insert_statements(fresh_url)
    run_cli(fresh_url, "migrate", "0005")
    after = _answers(fresh_url)
    assert [(a["age"], a["height_cm"]) for a in after] == [said for _before, said in BEFORE]
    assert all(a["nose"] == 2 and a["gender"] == "M" for a in after)
    engine = create_engine(fresh_url)
    try:
        # Still append-only after the one rewrite.
        import pytest

        with pytest.raises(Exception, match="append-only"):
            with engine.begin() as c:
                c.execute(text("UPDATE statements SET witness = 'B'"))
        with engine.begin() as c:  # a view with a range
            c.execute(text("INSERT INTO persons (id, external_id, notes, version, created_at, created_by, updated_at, "
                           "updated_by, change_version) VALUES (1, 'P', '', 1, CURRENT_TIMESTAMP, '', "
                           "CURRENT_TIMESTAMP, '', 0)"))
            c.execute(text("INSERT INTO training_views (id, person_id, condition, witness, confidences, created_at, "
                           "created_by, age, age_to, height_cm, height_cm_to) VALUES (1, 1, 'viewed', '', '{}', "
                           "CURRENT_TIMESTAMP, '', 31, 35, 174, 183)"))
    finally:
        engine.dispose()
    run_cli(fresh_url, "downgrade", "0004")
    assert [(a["age"], a["height_cm"]) for a in _answers(fresh_url)] == [before for before, _said in BEFORE]
    engine = create_engine(fresh_url)
    try:
        with engine.connect() as c:
            assert c.execute(text("SELECT age, height_cm FROM training_views")).one() == (33, 178.5)
    finally:
        engine.dispose()
