from __future__ import annotations

from sqlalchemy import select

from app.sketches.models import SketchFile, SketchJob

DESCRIPTION = {"face_type": 6, "face_tone": 3, "eye_shape": 5, "eyebrow": 2, "lip": 4, "nose": 6, "special_mark": 9}


def test_description_job_is_queued(client, officer, db):
    response = client.post("/api/sketches", headers=officer, json={"description": DESCRIPTION})
    assert response.status_code == 202 and response.json()["status"] == "queued"
    job_id = response.json()["id"]
    body = client.get(f"/api/sketches/{job_id}", headers=officer).json()
    assert body["status"] == "queued" and body["progress"] == 0 and body["description"]["nose"] == 6
    assert db.get(SketchJob, job_id).kind == "description"


def test_photo_job_keeps_the_upload(client, officer, db):
    response = client.post("/api/sketches", headers=officer,
                           files={"photo": ("face.jpg", open("tests/drawing/data/astronaut.jpg", "rb"), "image/jpeg")})
    assert response.status_code == 202
    stored = db.scalar(select(SketchFile).where(SketchFile.job_id == response.json()["id"]))
    assert stored.name == "input-photo" and stored.size_bytes > 10_000


def test_bad_requests_are_4xx(client, officer):
    assert client.post("/api/sketches", headers=officer, json={"description": {"nose": 12}}).status_code == 422
    assert client.post("/api/sketches", headers=officer, json={}).status_code == 422
    assert client.post("/api/sketches", headers={**officer, "Content-Type": "text/plain"}, content=b"x").status_code == 415
    empty = client.post("/api/sketches", headers=officer, files={"photo": ("a.jpg", b"", "image/jpeg")})
    assert empty.status_code == 422 and "empty" in empty.json()["message"]


def test_statement_can_be_drawn(client, officer):
    case = client.post("/api/cases", headers=officer, json={"reference": "SK-1", "title": "t"}).json()
    statement = client.post(f"/api/cases/{case['id']}/statements", headers=officer,
                            json={"witness": "A", "description": DESCRIPTION, "viewing_condition": "forensic"}).json()
    job = client.post("/api/sketches", headers=officer, json={"statement_id": statement["id"]}).json()
    body = client.get(f"/api/sketches/{job['id']}", headers=officer).json()
    assert body["case_id"] == case["id"] and body["description"]["lip"] == 4
    listed = client.get(f"/api/sketches?case_id={case['id']}", headers=officer).json()
    assert [j["id"] for j in listed] == [job["id"]]


def test_other_officers_jobs_are_invisible_and_cancel_works(client, officer, login):
    job = client.post("/api/sketches", headers=officer, json={"description": DESCRIPTION}).json()
    other = login("officer")
    assert client.get(f"/api/sketches/{job['id']}", headers=other).status_code == 404
    assert client.post(f"/api/sketches/{job['id']}/cancel", headers=other).status_code == 404
    cancelled = client.post(f"/api/sketches/{job['id']}/cancel", headers=officer).json()
    assert cancelled["status"] == "cancelled"
    assert client.post(f"/api/sketches/{job['id']}/cancel", headers=officer).status_code == 409


def test_files_are_404_until_done(client, officer):
    job = client.post("/api/sketches", headers=officer, json={"description": DESCRIPTION}).json()
    response = client.get(f"/api/sketches/{job['id']}/drawing.svg", headers=officer)
    assert response.status_code == 404 and "yet" in response.json()["message"]
    assert client.get(f"/api/sketches/{job['id']}/input-photo", headers=officer).status_code == 422
