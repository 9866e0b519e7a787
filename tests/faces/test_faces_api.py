"""Faces in the service: enrolment on upload, the re-pick of a face, search, fusion, bad input (real
ORL faces and real photos; SQLite and PostgreSQL)."""

from __future__ import annotations

import json
from pathlib import Path

import cv2
import numpy as np
import pytest
from sqlalchemy import func, select

from app.faces.degrade import degrade
from app.faces.models import FaceEncoding, PhotoFace
from app.persons.models import PersonPhoto
from tests.api.image_samples import refused
from tests.api_fixtures import person_payload

VIDEO = Path("/work/shared/datasets/video")


def png(image: np.ndarray) -> bytes:
    ok, buffer = cv2.imencode(".png", image)
    assert ok
    return buffer.tobytes()


def orl_image(orl, person: int, number: int) -> np.ndarray:
    index = np.flatnonzero((orl.persons == person) & (orl.numbers == number))[0]
    return orl.images[index]


def new_person(client, analyst, external_id: str, **fields) -> dict:
    response = client.post("/api/persons", headers=analyst, json=person_payload(external_id, **fields))
    assert response.status_code == 201, response.text
    return response.json()


def upload(client, analyst, person_id: int, data: bytes, name: str = "face.png"):
    return client.post(f"/api/persons/{person_id}/photos", headers=analyst,
                       files={"photo": (name, data, "application/octet-stream")})


def test_methods_list_the_thesis_methods_and_ours(client, officer):
    response = client.get("/api/faces/methods", headers=officer)
    assert response.status_code == 200
    names = [m["name"] for m in response.json()]
    assert {"pca", "half_pca", "component_sift", "dlib_resnet_matched"} <= set(names)
    assert all(m["description"] for m in response.json())


def test_an_uploaded_photo_is_enrolled_with_its_face_and_versioned_encodings(client, analyst, db, orl):
    person = new_person(client, analyst, "ORL-1")
    response = upload(client, analyst, person["id"], png(orl_image(orl, 1, 1)))
    assert response.status_code == 201, response.text
    body = response.json()
    x, y, w, h = body["face"]["box"]
    assert 0 <= x and 0 <= y and x + w <= 92 and y + h <= 112 and w > 40
    assert body["faces"] == [{"box": body["face"]["box"]}] and body["warning"] is None
    rows = db.scalars(select(FaceEncoding).where(FaceEncoding.photo_id == body["id"])).all()
    assert {r.feature for r in rows} == {"embedding", "roi", "sift"}
    embedding = next(r for r in rows if r.feature == "embedding")
    assert "dlib_face_recognition_resnet_model_v1" in embedding.model_name and embedding.model_version
    assert embedding.dim == 128 and len(embedding.data) == 4 * 128 * sum(n for _, n in embedding.parts)
    again = client.get(f"/api/persons/{person['id']}/photos/{body['id']}/face", headers=analyst).json()
    assert again["face"] == body["face"]


def test_a_photo_without_a_face_is_stored_with_a_warning(client, analyst, db):
    capture = cv2.VideoCapture(str(VIDEO / "no_face.mp4"))
    ok, frame = capture.read()
    assert ok
    person = new_person(client, analyst, "NOFACE-1")
    response = upload(client, analyst, person["id"], png(frame))
    assert response.status_code == 201, response.text
    assert response.json()["face"] is None and "No face" in response.json()["warning"]
    assert db.scalar(select(func.count()).select_from(PersonPhoto).where(PersonPhoto.person_id == person["id"])) == 1
    assert db.scalar(select(func.count()).select_from(FaceEncoding).where(
        FaceEncoding.person_id == person["id"])) == 0


def test_several_faces_enrol_the_largest_and_an_analyst_can_choose_another(client, analyst, officer, db):
    person = new_person(client, analyst, "MULTI-1")
    response = upload(client, analyst, person["id"], (VIDEO / "multi_face.jpg").read_bytes(), "group.jpg")
    assert response.status_code == 201, response.text
    body = response.json()
    faces = [f["box"] for f in body["faces"]]
    assert len(faces) >= 2 and body["face"]["box"] == faces[0] and body["warning"]
    assert faces[0][2] * faces[0][3] >= max(w * h for _, _, w, h in faces[1:])
    first = db.scalar(select(FaceEncoding.data).where(FaceEncoding.photo_id == body["id"],
                                                      FaceEncoding.feature == "embedding"))
    url = f"/api/persons/{person['id']}/photos/{body['id']}/face"
    assert client.put(url, headers=officer, json={"face": 1}).status_code == 403
    chosen = client.put(url, headers=analyst, json={"face": 1})
    assert chosen.status_code == 200, chosen.text
    assert chosen.json()["face"]["box"] == faces[1] and chosen.json()["faces"] == body["faces"]
    assert db.get(PhotoFace, body["id"]).chosen == 1
    second = db.scalar(select(FaceEncoding.data).where(FaceEncoding.photo_id == body["id"],
                                                       FaceEncoding.feature == "embedding"))
    assert second != first
    by_box = client.put(url, headers=analyst, json={"box": faces[0]})
    assert by_box.status_code == 200 and by_box.json()["face"]["box"] == faces[0]
    bad = client.put(url, headers=analyst, json={"face": len(faces)})
    assert bad.status_code == 422 and bad.json()["detail"]["field"] == "face"


@pytest.mark.parametrize("name", ["a text file", "a 30000 x 30000 PNG", "a truncated JPEG",
                                  "a truncated PNG with IEND appended"])
def test_bad_uploads_are_refused_and_nothing_is_stored(client, analyst, db, name):
    data, status = refused()[name]
    person = new_person(client, analyst, f"BAD-{abs(hash(name)) % 10_000}")
    response = upload(client, analyst, person["id"], data)
    assert response.status_code == status
    assert response.json()["detail"]["field"] == "photo"
    assert db.scalar(select(func.count()).select_from(PhotoFace).where(PhotoFace.person_id == person["id"])) == 0
    assert client.get(f"/api/persons/{person['id']}", headers=analyst).json()["photos"] == []


def test_a_20000_px_image_is_refused(client, analyst, officer):
    wide = np.zeros((4, 20_001), np.uint8)
    person = new_person(client, analyst, "WIDE-1")
    assert upload(client, analyst, person["id"], png(wide)).status_code == 413
    probe = client.post("/api/faces/search", headers=officer, files={"photo": ("p.png", png(wide), "image/png")})
    assert probe.status_code == 413 and probe.json()["detail"]["field"] == "photo"


@pytest.fixture
def enrolled(client, analyst, orl):
    """ORL persons 1-6 enrolled from image 1, each a record."""
    ids = {}
    for person in range(1, 7):
        record = new_person(client, analyst, f"ORL-{person}", gender="F" if person in (8, 10) else "M")
        assert upload(client, analyst, record["id"], png(orl_image(orl, person, 1))).status_code == 201
        ids[person] = record["id"]
    return ids


def search(client, headers, image: np.ndarray, **form):
    return client.post("/api/faces/search", headers=headers, files={"photo": ("probe.png", png(image), "image/png")},
                       data={k: str(v) for k, v in form.items()})


def test_search_finds_the_person_from_half_a_face_and_is_audited(client, officer, admin, enrolled, orl):
    probe = degrade(orl_image(orl, 4, 6), "left_hidden")
    response = search(client, officer, probe)
    assert response.status_code == 200, response.text
    body = response.json()
    assert body["method"] == "dlib_resnet_matched" and "not identifications" in body["disclaimer"]
    assert body["face"]["box"] and body["faces"][0] == body["face"]
    assert "left_hidden" in body["probe_conditions"]
    top = body["results"][0]
    assert top["person"]["id"] == enrolled[4] and top["person"]["external_id"] == "ORL-4"
    assert [r["rank"] for r in body["results"]] == list(range(1, len(body["results"]) + 1))
    assert len({r["person"]["id"] for r in body["results"]}) == len(body["results"]) == 6
    parts = top["explanation"]["components"]
    assert parts["left_half"] is None and parts["right_half"] is not None  # the hidden half says nothing
    assert {"eyes", "nose", "mouth", "embedding_distance"} <= set(parts)
    events = client.get("/api/audit", headers=admin, params={"action": "face.search"}).json()
    items = events["items"] if isinstance(events, dict) else events
    assert any(e["action"] == "face.search" for e in items)


@pytest.mark.parametrize("method", ["pca", "half_pca", "component_sift"])
def test_the_thesis_methods_train_on_the_gallery(client, officer, enrolled, orl, method):
    hits = 0
    for person in range(1, 7):
        body = search(client, officer, orl_image(orl, person, 2), method=method, limit=3).json()
        assert body["method"] == method and len(body["results"]) == 3
        hits += body["results"][0]["person"]["id"] == enrolled[person]
    assert hits >= 4  # one training photo per person: most, not all


def test_no_face_is_a_422_no_face(client, officer, enrolled):
    capture = cv2.VideoCapture(str(VIDEO / "no_face.mp4"))
    ok, frame = capture.read()
    assert ok
    response = search(client, officer, frame)
    assert response.status_code == 422
    assert response.json()["error"] == "no_face" and response.json()["message"]


def test_bad_search_fields_are_422_naming_them(client, officer, enrolled, orl):
    image = orl_image(orl, 1, 2)
    wrong = search(client, officer, image, method="eigenvoices")
    assert wrong.status_code == 422 and wrong.json()["detail"]["field"] == "method"
    assert "half_pca" in wrong.json()["detail"]["allowed"]
    bad_json = search(client, officer, image, description="{not json")
    assert bad_json.status_code == 422 and bad_json.json()["detail"]["field"] == "description"
    bad_value = search(client, officer, image, description=json.dumps({"nose": 42}))
    assert bad_value.status_code == 422 and "nose" in bad_value.json()["message"]


def test_a_description_is_fused_with_the_photo(client, officer, enrolled, orl):
    from app.faces.locate import locate_face

    clean = orl_image(orl, 2, 7)
    probe = degrade(clean, "eyes_hidden", locate_face(clean).eyes)
    described = search(client, officer, probe, description=json.dumps({"gender": "M", "nose": 1, "lip": 6}))
    assert described.status_code == 200, described.text
    fusion = described.json()["results"][0]["explanation"]["fusion"]
    assert fusion["description_method"] in ("witness_model", "query")
    assert 0 <= fusion["face_score"] <= 1 and fusion["description_score"] is not None
    scores = [r["score"] for r in described.json()["results"]]
    assert scores == sorted(scores, reverse=True)


def test_reencode_rewrites_encodings_of_another_model_version(client, analyst, db, orl, monkeypatch):
    from contextlib import contextmanager

    from sqlalchemy.orm import Session

    from app.audit.service import Actor
    from app.faces import encoders, service

    person = new_person(client, analyst, "ORL-9")
    photo_id = upload(client, analyst, person["id"], png(orl_image(orl, 9, 1))).json()["id"]
    db.expire_all()

    @contextmanager
    def in_test_transaction():
        session = Session(bind=db.connection(), join_transaction_mode="create_savepoint", expire_on_commit=False)
        try:
            yield session
        finally:
            session.close()

    assert service.reencode(in_test_transaction, Actor(None, "test"))["up_to_date"] >= 1
    current = encoders.model_versions()
    monkeypatch.setattr(encoders, "model_versions",
                        lambda: {**current, "roi": (current["roi"][0], "2")})
    counts = service.reencode(in_test_transaction, Actor(None, "test"))
    assert counts["encoded"] >= 1
    db.expire_all()
    assert db.scalar(select(FaceEncoding.model_version).where(FaceEncoding.photo_id == photo_id,
                                                              FaceEncoding.feature == "roi")) == "2"
