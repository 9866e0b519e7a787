"""Every query of the faces domain: enrolments, encodings, the search gallery."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from sqlalchemy import delete, select
from sqlalchemy.orm import Session

from app.faces.models import FaceEncoding, PhotoFace
from app.persons.models import Person, PersonPhoto


def photo_face(session: Session, photo_id: int) -> PhotoFace | None:
    return session.get(PhotoFace, photo_id)


def photo_faces(session: Session, photo_ids: Sequence[int]) -> dict[int, PhotoFace]:
    if not photo_ids:
        return {}
    rows = session.scalars(select(PhotoFace).where(PhotoFace.photo_id.in_(list(photo_ids))))
    return {row.photo_id: row for row in rows}


def replace_enrolment(session: Session, face: PhotoFace, encodings: Sequence[FaceEncoding]) -> None:
    """The photo's enrolment and encodings replaced by these, in the session's transaction."""
    session.execute(delete(FaceEncoding).where(FaceEncoding.photo_id == face.photo_id))
    session.merge(face)
    session.add_all(encodings)
    session.flush()


def replace_embedding(session: Session, photo_id: int, encoding: FaceEncoding) -> None:
    session.execute(delete(FaceEncoding).where(FaceEncoding.photo_id == photo_id,
                                               FaceEncoding.feature == encoding.feature))
    session.add(encoding)
    session.flush()


def active_photo_ids(session: Session) -> list[int]:
    """Every photo of an active record, in id order (re-encoding walks them)."""
    return list(session.scalars(
        select(PersonPhoto.id).join(Person, Person.id == PersonPhoto.person_id)
        .where(PersonPhoto.deleted_at.is_(None), Person.deleted_at.is_(None)).order_by(PersonPhoto.id)))


def photo(session: Session, photo_id: int) -> PersonPhoto | None:
    return session.get(PersonPhoto, photo_id)


def encoding_versions(session: Session) -> dict[int, dict[str, str]]:
    """{photo id: {feature: model version}} of every stored encoding."""
    out: dict[int, dict[str, str]] = {}
    for photo_id, feature, model_version in session.execute(
            select(FaceEncoding.photo_id, FaceEncoding.feature, FaceEncoding.model_version)):
        out.setdefault(photo_id, {})[feature] = model_version
    return out


def gallery_rows(session: Session) -> list[Any]:
    """Encodings of the enrolled photos of active records, in photo order."""
    return list(session.execute(
        select(FaceEncoding.photo_id, FaceEncoding.person_id, FaceEncoding.feature, FaceEncoding.model_version,
               FaceEncoding.parts, FaceEncoding.dim, FaceEncoding.dtype, FaceEncoding.data)
        .join(PersonPhoto, PersonPhoto.id == FaceEncoding.photo_id)
        .join(Person, Person.id == FaceEncoding.person_id)
        .join(PhotoFace, PhotoFace.photo_id == FaceEncoding.photo_id)
        .where(PersonPhoto.deleted_at.is_(None), Person.deleted_at.is_(None), PhotoFace.chosen.is_not(None))
        .order_by(FaceEncoding.photo_id, FaceEncoding.feature)))
