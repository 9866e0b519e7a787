"""POST /api/liveness/stereo on rendered pairs (SYNTHETIC: an ORL face on a 3-D relief, and the same photo on a
flat or bent sheet; no real stereo faces ship), and POST .../preview's face box on a real frame."""

from __future__ import annotations

import cv2
import numpy as np
import pytest
from sqlalchemy import select

from app.audit.models import AuditEvent
from app.liveness import stereo
from tests.liveness import material


def _png(image: np.ndarray) -> bytes:
    ok, buf = cv2.imencode(".png", image)
    assert ok
    return buf.tobytes()


@pytest.fixture(scope="module")
def pairs() -> dict[str, tuple[np.ndarray, np.ndarray]]:
    textures = stereo._textures(60)
    rng = np.random.default_rng(11)
    # textures the shipped fit did not use (synthetic_dataset draws from the same list with another seed)
    out = {}
    for kind, texture in (("real", textures[-1]), ("flat", textures[-2]), ("bent", textures[-3])):
        left, right, _ = stereo.render_pair(texture, kind, distance_m=0.65, yaw_deg=4.0, bend=0.02, rng=rng)
        out[kind] = (left, right)
    return out


def _check(client, headers, left: np.ndarray, right: np.ndarray):
    return client.post("/api/liveness/stereo", headers=headers,
                       files={"left": ("l.png", _png(left), "image/png"), "right": ("r.png", _png(right), "image/png")})


def test_a_face_with_relief_is_live_and_a_photo_is_not(client, officer, db, pairs):
    real = _check(client, officer, *pairs["real"])
    assert real.status_code == 200, real.text
    body = real.json()
    assert len(body["features"]["gradients"]) == 8 and set(body["features"]["vertices"]) == set(stereo.VERTICES)
    assert "SYNTHETIC" in body["trained_on"]
    assert body["live"] is True and body["score"] > 0, body
    for kind in ("flat", "bent"):
        fake = _check(client, officer, *pairs[kind]).json()
        assert fake["live"] is False and fake["score"] < 0 and fake["reasons"], (kind, fake)
    outcomes = db.scalars(select(AuditEvent.outcome).where(AuditEvent.action == "liveness.stereo")).all()
    assert outcomes[-3:] == ["live", "not_live", "not_live"]


def test_bad_stereo_input_names_the_field(client, officer, pairs):
    left, right = pairs["real"]
    wrong = _check(client, officer, left, right[:, :-16])
    assert wrong.status_code == 422 and wrong.json()["detail"]["field"] == "right"
    blank = np.full_like(left, 128)
    assert _check(client, officer, blank, blank).json()["detail"]["field"] == "left"
    junk = client.post("/api/liveness/stereo", headers=officer,
                       files={"left": ("l.png", b"not an image", "image/png"), "right": ("r.png", b"x", "image/png")})
    assert junk.status_code in (415, 422) and junk.json()["detail"]["field"] == "left"


@pytest.mark.skipif(not material.AVAILABLE, reason="shared/datasets/video not found")
def test_the_preview_box_finds_the_real_face_while_the_challenge_is_open(client, officer, login, db):
    made = client.post("/api/liveness/challenges", headers=officer, json={}).json()
    frame = material.evaluation._source(material.TURNS).frames[30]
    ok, jpg = cv2.imencode(".jpg", frame)
    url = f"/api/liveness/challenges/{made['id']}/preview"
    found = client.post(url, headers=officer, files={"frame": ("f.jpg", jpg.tobytes(), "image/jpeg")})
    assert found.status_code == 200, found.text
    x, y, w, h = found.json()["box"]
    assert 40 < w < 200 and 0 <= x < frame.shape[1] and found.json()["width"] == frame.shape[1]
    ok, empty = cv2.imencode(".jpg", np.full_like(frame, 90))
    assert client.post(url, headers=officer, files={"frame": ("e.jpg", empty.tobytes(), "image/jpeg")}).json()["box"] is None
    other = login("officer")
    assert client.post(url, headers=other, files={"frame": ("f.jpg", jpg.tobytes(), "image/jpeg")}).status_code == 404
    # The console sends a frame a second: the camera's start is audited once, not every frame.
    previews = db.scalars(select(AuditEvent).where(AuditEvent.object_id == made["id"],
                                                   AuditEvent.action == "liveness.preview")).all()
    assert len(previews) == 1 and previews[0].detail == {"face": True}
