"""The liveness routes with real video (head_turns.gif's real head turns, sent as the browser sends them):
a real answer is live; a second answer 409, a late one 410, unknown or another officer's 404; a reversed
recording and another person's record are refused; nothing lets a caller choose or learn the actions."""

from __future__ import annotations

from datetime import timedelta

import pytest
from sqlalchemy import select, update

from app.audit.models import AuditEvent
from app.common.types import utcnow
from app.config import Settings, get_settings
from app.liveness.challenge import acceptable
from app.liveness.models import LivenessChallenge
from tests.api_fixtures import person_payload
from tests.liveness import material

pytestmark = pytest.mark.skipif(not material.AVAILABLE, reason="shared/datasets/video not found")


@pytest.fixture(scope="module")
def answer_webm() -> bytes:
    return material.encode(*material.frames(material.ORDER), kind="webm")


@pytest.fixture
def fixed_order(monkeypatch):
    monkeypatch.setattr(get_settings(), "liveness_test_actions", ",".join(material.ORDER))


def _challenge(client, headers, **body) -> dict:
    response = client.post("/api/liveness/challenges", headers=headers, json=body)
    assert response.status_code == 201, response.text
    return response.json()


def _answer(client, headers, challenge_id: str, data: bytes, name: str = "answer.webm", kind: str = "video/webm"):
    return client.post(f"/api/liveness/challenges/{challenge_id}/response", headers=headers,
                       files={"video": (name, data, kind)})


def test_a_challenge_is_random_server_chosen_and_expiring(client, officer):
    made = [_challenge(client, officer) for _ in range(8)]
    assert len({c["id"] for c in made}) == 8
    assert all(acceptable(c["actions"]) for c in made)
    assert len({tuple(c["actions"]) for c in made}) > 1
    # a caller cannot ask for its own actions: unknown fields are not obeyed
    asked = client.post("/api/liveness/challenges", headers=officer,
                        json={"actions": ["blink", "blink", "blink"]})
    assert asked.status_code in (201, 422)
    if asked.status_code == 201:
        assert acceptable(asked.json()["actions"])


def test_no_route_reads_a_challenge_back(client, officer):
    made = _challenge(client, officer)
    assert client.get(f"/api/liveness/challenges/{made['id']}", headers=officer).status_code in (404, 405)
    paths = client.get("/api/openapi.json", headers=officer).json()["paths"]
    liveness = {p: set(ops) for p, ops in paths.items() if p.startswith("/api/liveness")}
    assert all(ops == {"post"} for ops in liveness.values()), liveness


def test_the_test_setting_is_refused_outside_tests():
    with pytest.raises(ValueError, match="refused outside"):
        Settings(environment="development", liveness_test_actions="turn_left,turn_right,blink")
    with pytest.raises(ValueError, match="unknown actions"):
        Settings(environment="test", liveness_test_actions="turn_left,nod,blink")


def test_a_real_answer_is_live_then_a_second_answer_is_409(client, officer, db, fixed_order, answer_webm):
    made = _challenge(client, officer)
    assert made["actions"] == list(material.ORDER)
    response = _answer(client, officer, made["id"], answer_webm)
    assert response.status_code == 200, response.text
    body = response.json()
    assert body["live"] is True, body["reasons"]
    assert body["same_face"] is True and body["reasons"] == []
    assert [a["action"] for a in body["actions"]] == list(material.ORDER)
    times = [a["at_s"] for a in body["actions"]]
    assert all(a["ok"] for a in body["actions"]) and times == sorted(times)
    assert "match" not in body or body["match"] is None
    again = _answer(client, officer, made["id"], answer_webm)
    assert again.status_code == 409, again.text
    events = db.scalars(select(AuditEvent).where(AuditEvent.object_id == made["id"],
                                                 AuditEvent.action == "liveness.answer")).all()
    assert [e.outcome for e in events] == ["live", "refused"]
    assert events[0].detail["live"] is True and events[1].detail["why"] == "answered"
    issued = db.scalars(select(AuditEvent).where(AuditEvent.object_id == made["id"],
                                                 AuditEvent.action == "liveness.challenge")).one()
    assert "actions" not in issued.detail  # the trail does not leak the order before the answer


def test_an_mp4_answer_is_read_too(client, officer, fixed_order):
    made = _challenge(client, officer)
    data = material.encode(*material.frames(material.ORDER), kind="mp4")
    response = _answer(client, officer, made["id"], data, "answer.mp4", "video/mp4")
    assert response.status_code == 200 and response.json()["live"] is True, response.text


def test_the_reversed_recording_is_refused(client, officer, fixed_order):
    frames, fps = material.frames(material.ORDER)
    made = _challenge(client, officer)
    body = _answer(client, officer, made["id"], material.encode(frames[::-1], fps)).json()
    assert body["live"] is False
    assert any("order" in r or "not asked" in r for r in body["reasons"]), body["reasons"]


def test_a_recording_made_for_another_order_is_refused(client, officer, monkeypatch, answer_webm):
    monkeypatch.setattr(get_settings(), "liveness_test_actions", "turn_right,turn_left,turn_right,turn_left")
    made = _challenge(client, officer)
    body = _answer(client, officer, made["id"], answer_webm).json()
    assert body["live"] is False and not all(a["ok"] for a in body["actions"])


def test_a_late_answer_is_410(client, officer, db, fixed_order, answer_webm):
    made = _challenge(client, officer)
    db.execute(update(LivenessChallenge).where(LivenessChallenge.public_id == made["id"])
               .values(expires_at=utcnow() - timedelta(seconds=1)))
    db.commit()
    response = _answer(client, officer, made["id"], answer_webm)
    assert response.status_code == 410, response.text
    assert db.scalar(select(LivenessChallenge.answered_at).where(LivenessChallenge.public_id == made["id"])) is None


def test_unknown_and_other_officers_challenges_are_404(client, officer, login, answer_webm):
    assert _answer(client, officer, "0" * 32, answer_webm).status_code == 404
    made = _challenge(client, officer)
    other = login("officer")
    assert _answer(client, other, made["id"], answer_webm).status_code == 404


def test_bad_uploads_are_refused_before_anything_is_stored(client, officer, db, monkeypatch, answer_webm):
    made = _challenge(client, officer)
    not_video = _answer(client, officer, made["id"], b"GIF89a" + b"\0" * 100, "x.gif", "image/gif")
    assert not_video.status_code == 415 and not_video.json()["detail"]["field"] == "video"
    empty = _answer(client, officer, made["id"], b"")
    assert empty.status_code == 422 and empty.json()["detail"]["field"] == "video"
    damaged = _answer(client, officer, made["id"], answer_webm[: len(answer_webm) // 50])
    assert damaged.status_code in (200, 422), damaged.text  # a cut-off WebM may still hold a few frames
    monkeypatch.setattr(get_settings(), "liveness_max_video_seconds", 3.0)
    made = _challenge(client, officer)
    too_long = _answer(client, officer, made["id"], answer_webm)
    assert too_long.status_code == 413 and too_long.json()["detail"]["max_seconds"] == 3.0
    monkeypatch.setattr(get_settings(), "max_video_bytes", 1000)
    too_big = _answer(client, officer, made["id"], answer_webm)
    assert too_big.status_code == 413
    assert db.scalar(select(LivenessChallenge.answered_at).where(LivenessChallenge.public_id == made["id"])) is None
    assert client.post("/api/liveness/challenges", headers=officer, json={"person_id": 0}).status_code == 422
    missing = client.post("/api/liveness/challenges", headers=officer, json={"person_id": 999999})
    assert missing.status_code == 422 and missing.json()["detail"]["field"] == "person_id"


def test_the_records_person_is_a_possible_match_and_another_is_not(client, officer, analyst, fixed_order, answer_webm):
    import cv2

    same = client.post("/api/persons", headers=analyst, json=person_payload("LV-1")).json()
    added = client.post(f"/api/persons/{same['id']}/photos", headers=analyst,
                        files={"photo": ("same.jpg", material.still_jpeg(), "image/jpeg")})
    assert added.status_code == 201, added.text
    other = client.post("/api/persons", headers=analyst, json=person_payload("LV-2")).json()
    man = cv2.imread(str(material.evaluation.DATASETS / "video" / "single_face.jpg"))
    ok, jpg = cv2.imencode(".jpg", man)
    client.post(f"/api/persons/{other['id']}/photos", headers=analyst, files={"photo": ("o.jpg", jpg.tobytes(), "image/jpeg")})

    made = _challenge(client, officer, person_id=same["id"])
    body = _answer(client, officer, made["id"], answer_webm).json()
    assert body["match"]["possible_match"] is True and body["match"]["person"]["id"] == same["id"], body
    assert body["live"] is True, body["reasons"]

    made = _challenge(client, officer, person_id=other["id"])
    body = _answer(client, officer, made["id"], answer_webm).json()
    assert body["match"]["possible_match"] is False and body["live"] is False
    assert any("not a possible match" in r for r in body["reasons"])
    assert body["match"]["score"] < body["match"]["threshold"]
