from __future__ import annotations

from typing import Annotated, Literal

from fastapi import APIRouter, BackgroundTasks, Depends, File, Query, Response, UploadFile
from fastapi.responses import StreamingResponse
from sqlalchemy.orm import Session

from app.audit.service import record
from app.auth.deps import Analyst, Officer
from app.common.bodies import CSV_BODY, csv_body
from app.common.text import Text
from app.common.types import MAX_ID, PathId
from app.config import get_settings
from app.db import ReadScopeDep, SessionDep
from app.errors import InvalidInput, NotFound, responses
from app.faces import service as faces
from app.faces.schemas import FaceChoice, PhotoEnrolledOut
from app.persons import repository, service
from app.persons.models import PersonPhoto
from app.persons.schemas import (
    ImportResult,
    PersonCreate,
    PersonOut,
    PersonPage,
    PersonUpdate,
    PersonVersionOut,
)

router = APIRouter(prefix="/api/persons", tags=["persons"])

Gender = Literal["M", "F"]


def _out(session, person) -> PersonOut:  # noqa: ANN001
    return service.to_out(person, repository.photos(session, [person.id])[person.id])


@router.post("", response_model=PersonOut, status_code=201, operation_id="create_person",
             responses=responses(409))
def create_person(session: SessionDep, principal: Analyst, body: PersonCreate) -> PersonOut:
    person = service.create(session, body, principal.actor)
    return _out(session, person)


@router.get("", response_model=PersonPage, operation_id="list_persons", responses=responses())
def list_persons(
    session: SessionDep,
    principal: Officer,
    search: Annotated[Text | None, Query(max_length=64, description="part of the external_id")] = None,
    gender: Gender | None = None,
    age_min: Annotated[int | None, Query(ge=0, le=150)] = None,
    age_max: Annotated[int | None, Query(ge=0, le=150)] = None,
    height_min: Annotated[float | None, Query(ge=0, le=300)] = None,
    height_max: Annotated[float | None, Query(ge=0, le=300)] = None,
    face_type: Annotated[int | None, Query(ge=1, le=8)] = None,
    face_tone: Annotated[int | None, Query(ge=1, le=6)] = None,
    eye_shape: Annotated[int | None, Query(ge=1, le=8)] = None,
    eyebrow: Annotated[int | None, Query(ge=1, le=5)] = None,
    lip: Annotated[int | None, Query(ge=1, le=6)] = None,
    nose: Annotated[int | None, Query(ge=1, le=9)] = None,
    special_mark: Annotated[int | None, Query(ge=1, le=13)] = None,
    include_deleted: bool = False,
    sort: Literal["external_id", "-external_id", "created_at", "-created_at", "updated_at", "-updated_at",
                  "age", "-age", "id", "-id"] = "external_id",
    offset: Annotated[int, Query(ge=0, le=MAX_ID)] = 0,
    limit: Annotated[int, Query(ge=1, le=500)] = 50,
) -> PersonPage:
    """Records of the symbolic criminal database, filtered and paginated (every listing is audited)."""
    filters = {"gender": gender, "face_type": face_type, "face_tone": face_tone, "eye_shape": eye_shape,
               "eyebrow": eyebrow, "lip": lip, "nose": nose, "special_mark": special_mark}
    rows, total = repository.page(session, offset=offset, limit=limit, sort=sort, search=search,
                                  include_deleted=include_deleted, filters=filters, age_min=age_min,
                                  age_max=age_max, height_min=height_min, height_max=height_max)
    photos = repository.photos(session, [p.id for p in rows])
    record(session, principal.actor, "person.list", object_type="person",
           detail={"filters": {k: v for k, v in filters.items() if v is not None}, "search": search,
                   "offset": offset, "limit": limit, "returned": len(rows)})
    return PersonPage(items=[service.to_out(p, photos[p.id]) for p in rows], total=total, offset=offset,
                      limit=limit)


@router.get("/export", operation_id="export_persons", response_class=StreamingResponse,
            responses={200: {"content": {"text/csv": {}}, "description": "Every active record as CSV"},
                       **responses()})
def export_persons(session: SessionDep, reads: ReadScopeDep, principal: Analyst) -> StreamingResponse:
    """CSV of every active record (contract columns); cells that look like formulas are neutralised."""
    return StreamingResponse(service.export_csv(session, principal.actor, reads), media_type="text/csv",
                             headers={"Content-Disposition": 'attachment; filename="persons.csv"'})


@router.post("/import", response_model=ImportResult, operation_id="import_persons",
             openapi_extra=CSV_BODY, responses=responses(413, 415))
def import_persons(principal: Analyst, body: Annotated[bytes, Depends(csv_body)], session: SessionDep) -> ImportResult:
    """All-or-nothing CSV import: a file with any bad row stores nothing and lists every bad row."""
    created = service.import_csv(session, body, principal.actor)
    return ImportResult(created=created, errors=[])


@router.get("/{person_id}", response_model=PersonOut, operation_id="get_person", responses=responses(404))
def get_person(person_id: PathId, session: SessionDep, principal: Officer) -> PersonOut:
    person = service.get_active(session, person_id, include_deleted=principal.role != "officer")
    record(session, principal.actor, "person.view", object_type="person", object_id=person.id)
    return _out(session, person)


@router.patch("/{person_id}", response_model=PersonOut, operation_id="update_person",
              responses=responses(404))
def update_person(person_id: PathId, session: SessionDep, principal: Analyst, body: PersonUpdate) -> PersonOut:
    person = service.update(session, person_id, body, principal.actor)
    return _out(session, person)


@router.delete("/{person_id}", status_code=204, operation_id="delete_person", responses=responses(404))
def delete_person(person_id: PathId, session: SessionDep, principal: Analyst,
                  reason: Annotated[Text, Query(max_length=2000)] = "") -> Response:
    """Soft delete: the record leaves searches but stays, with its history, as evidence."""
    service.delete(session, person_id, principal.actor, reason)
    return Response(status_code=204)


@router.post("/{person_id}/restore", response_model=PersonOut, operation_id="restore_person",
             responses=responses(404))
def restore_person(person_id: PathId, session: SessionDep, principal: Analyst,
                   reason: Annotated[Text, Query(max_length=2000)] = "") -> PersonOut:
    return _out(session, service.restore(session, person_id, principal.actor, reason))


@router.get("/{person_id}/history", response_model=list[PersonVersionOut], operation_id="person_history",
            responses=responses(404))
def person_history(person_id: PathId, session: SessionDep, principal: Analyst) -> list[PersonVersionOut]:
    service.get_active(session, person_id, include_deleted=True)
    record(session, principal.actor, "person.history", object_type="person", object_id=person_id)
    return [PersonVersionOut.model_validate(v, from_attributes=True)
            for v in repository.versions(session, person_id)]


def _enrolled(row, outcome: dict) -> PhotoEnrolledOut:  # noqa: ANN001
    return PhotoEnrolledOut(id=row.id, content_type=row.content_type, width=row.width, height=row.height,
                            size_bytes=row.size_bytes, url=f"/api/persons/{row.person_id}/photos/{row.id}",
                            **outcome)


@router.post("/{person_id}/photos", response_model=PhotoEnrolledOut, status_code=201,
             operation_id="add_person_photo", responses=responses(404, 413, 415))
def add_photo(person_id: PathId, session: SessionDep, principal: Analyst, background: BackgroundTasks,
              photo: Annotated[UploadFile, File(description="JPEG, PNG or WebP")]) -> PhotoEnrolledOut:
    """Stores the photo and enrols its face for face search (the largest, when there are several;
    ``face: null`` with a warning when there is none: the photo is stored all the same)."""
    limit = get_settings().max_photo_bytes
    data = photo.file.read(limit + 1)
    if not data:
        raise InvalidInput("photo: the uploaded file is empty.", {"field": "photo"})
    row = service.add_photo(session, person_id, data, principal.actor)
    in_request = faces.templates_in_request()
    outcome = faces.enrol_photo(session, row, principal.actor, templates=in_request)
    if outcome["face"] is not None and not in_request:
        background.add_task(faces.complete_templates, row.id)  # after the commit: its session sees the row
    return _enrolled(row, outcome)


def _photo(session: Session, person_id: int, photo_id: int) -> PersonPhoto:
    photo = repository.photo(session, person_id, photo_id)
    if photo is None:
        raise NotFound(f"no photo {photo_id} on person {person_id}")
    return photo


@router.get("/{person_id}/photos/{photo_id}/face", response_model=PhotoEnrolledOut,
            operation_id="get_person_photo_face", responses=responses(404))
def get_photo_face(person_id: PathId, photo_id: PathId, session: SessionDep, principal: Officer) -> PhotoEnrolledOut:
    """The faces found on a stored photo and the one enrolled for search."""
    row = _photo(session, person_id, photo_id)
    record(session, principal.actor, "person.photo_face_view", object_type="person", object_id=person_id,
           detail={"photo_id": photo_id})
    return _enrolled(row, faces.enrolment_of(session, photo_id))


@router.put("/{person_id}/photos/{photo_id}/face", response_model=PhotoEnrolledOut,
            operation_id="choose_person_photo_face", responses=responses(404))
def choose_photo_face(person_id: PathId, photo_id: PathId, session: SessionDep, principal: Analyst,
                      body: FaceChoice, background: BackgroundTasks) -> PhotoEnrolledOut:
    """Enrols another face found on the photo (by its index in ``faces`` or a box around it)."""
    if (body.face is None) == (body.box is None):
        raise InvalidInput("send face (an index into faces) or box, one of them", {"field": "face"})
    outcome = faces.choose_face(session, person_id, photo_id, principal.actor, face=body.face, box=body.box)
    if not faces.templates_in_request():
        background.add_task(faces.complete_templates, photo_id)
    return _enrolled(repository.photo(session, person_id, photo_id), outcome)


@router.get("/{person_id}/photos/{photo_id}", operation_id="get_person_photo", response_class=Response,
            responses={200: {"content": {"image/jpeg": {}, "image/png": {}, "image/webp": {}}},
                       **responses(404)})
def get_photo(person_id: PathId, photo_id: PathId, session: SessionDep, principal: Officer) -> Response:
    photo = _photo(session, person_id, photo_id)
    record(session, principal.actor, "person.photo_view", object_type="person", object_id=person_id,
           detail={"photo_id": photo_id})
    return Response(photo.data, media_type=photo.content_type,
                    headers={"Cache-Control": "private, no-store", "X-Content-Type-Options": "nosniff"})


