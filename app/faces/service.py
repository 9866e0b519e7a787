"""Faces in the service: enrolment of record photos, the re-pick of a photo's face, re-encoding, search.

The search gallery (every enrolled photo's stored features, ``matching.FaceGallery``) and the thesis
methods fitted on it are kept per process, keyed by the change stamps of faces and persons: an
enrolment, a re-pick or a record's change bumps them, and the next search reloads and refits (PCA on
the gallery's ROIs is fitted lazily, once per gallery, per part).
"""

from __future__ import annotations

import hashlib
import json
import logging
import threading
from dataclasses import dataclass
from typing import Any

import cv2
import numpy as np
from sqlalchemy.orm import Session

from app.audit.service import Actor, record
from app.auth.principal import Principal
from app.common.images import decode
from app.config import get_settings
from app.errors import AppError, InvalidInput, NotFound
from app.faces import BEST_METHOD, METHODS, encoders, matching
from app.faces import repository
from app.faces.embedding import TEMPLATE_CONDITIONS
from app.faces.models import FaceEncoding, PhotoFace
from app.persons import repository as persons
from app.persons import versions
from app.persons.models import PersonPhoto
from app.persons.service import out_fields

log = logging.getLogger("app.faces")

FACES = "faces"  # the data-version counter of enrolments
METHOD_NAMES = tuple(m["name"] for m in METHODS)
DISCLAIMER = ("Possible matches: record photos ranked by how alike their face is to the probe's. They are "
              "leads for an investigator to check, not identifications.")
NO_FACE_WARNING = ("No face was found on this photo: it is stored with the record but cannot be found by a "
                   "face search. Upload a photo showing the face frontally, at least about 40 pixels wide.")


class NoFace(AppError):
    status_code = 422
    error = "no_face"


def _grey(data: bytes, name: str) -> np.ndarray:
    image = decode(data, name)  # 413/415/422 for what is not a complete JPEG, PNG or WebP
    return cv2.cvtColor(image, cv2.COLOR_BGR2GRAY)


# --- enrolment ---------------------------------------------------------------------------------------

def _encodings(photo: PersonPhoto, found: encoders.FoundFaces, k: int, templates: bool = True) -> list[FaceEncoding]:
    versions_ = encoders.model_versions()
    out = []
    for feature, encoded in encoders.encode(found.work, found.locations[k], templates=templates).items():
        name, model_version = versions_[feature]
        if feature == "embedding" and not templates:
            model_version += encoders.PENDING
        matrix = np.ascontiguousarray(encoded.matrix)
        out.append(FaceEncoding(photo_id=photo.id, person_id=photo.person_id, feature=feature, model_name=name,
                                model_version=model_version, parts=encoded.parts, dim=int(matrix.shape[1]),
                                dtype=str(matrix.dtype), data=matrix.tobytes()))
    return out


def _pick(found: encoders.FoundFaces, face: int | None, box: list[int] | None) -> int:
    """The face index asked for (by index, or the found box nearest a given box), else the largest."""
    boxes = found.boxes()
    if face is not None:
        if not 0 <= face < len(boxes):
            raise InvalidInput(f"face: {face} is not a face of this photo; it has {len(boxes)} "
                               f"(0 to {len(boxes) - 1})", {"field": "face", "faces": boxes})
        return face
    if box is not None:
        centre = np.array([box[0] + box[2] / 2, box[1] + box[3] / 2])
        gaps = [np.linalg.norm(centre - [b[0] + b[2] / 2, b[1] + b[3] / 2]) for b in boxes]
        best = int(np.argmin(gaps))
        b = boxes[best]
        if not (b[0] <= centre[0] <= b[0] + b[2] and b[1] <= centre[1] <= b[1] + b[3]):
            raise InvalidInput("box: no face found on this photo lies there; choose one of faces",
                               {"field": "box", "faces": boxes})
        return best
    return 0


def enrol_photo(session: Session, photo: PersonPhoto, actor: Actor, *, face: int | None = None,
                box: list[int] | None = None, grey: np.ndarray | None = None,
                templates: bool = True) -> dict[str, Any]:
    """Find, align and encode the face of a stored photo; {"face", "faces", "warning"} as the API gives.

    Several faces: the largest is enrolled unless ``face`` (an index) or ``box`` chooses another.
    No face: the photo stays stored, with a warning, and is not searchable.
    """
    grey = _grey(photo.data, "photo") if grey is None else grey
    found = encoders.find_faces(grey)
    boxes = found.boxes()
    if not boxes:
        if face is not None or box is not None:
            raise InvalidInput("face: no face was found on this photo to choose", {"field": "face"})
        row = PhotoFace(photo_id=photo.id, person_id=photo.person_id, faces=[], chosen=None, eyes=None,
                        found_by="", warning=NO_FACE_WARNING, enrolled_by=actor.username)
        repository.replace_enrolment(session, row, [])
        outcome = {"face": None, "faces": [], "warning": NO_FACE_WARNING}
    else:
        k = _pick(found, face, box)
        location = found.locations[k]
        eyes = (location.eyes / found.scale).round(1).tolist()
        warning = (f"{len(boxes)} faces were found; the largest is enrolled. Choose another if it is not this "
                   "record's person." if len(boxes) > 1 and face is None and box is None else None)
        row = PhotoFace(photo_id=photo.id, person_id=photo.person_id, faces=boxes, chosen=k, eyes=eyes,
                        found_by=location.found_by, warning=warning, enrolled_by=actor.username)
        repository.replace_enrolment(session, row, _encodings(photo, found, k, templates))
        outcome = {"face": {"box": boxes[k]}, "faces": [{"box": b} for b in boxes], "warning": warning}
    versions.bump(session, FACES)
    record(session, actor, "face.enrol", object_type="person", object_id=photo.person_id,
           detail={"photo_id": photo.id, "faces": len(boxes), "chosen": row.chosen})
    return outcome


def templates_in_request() -> bool:
    return get_settings().face_templates == "in_request"


def choose_face(session: Session, person_id: int, photo_id: int, actor: Actor, *, face: int | None,
                box: list[int] | None) -> dict[str, Any]:
    """An analyst's choice of another face found on a stored photo (re-enrolled with it)."""
    photo = persons.photo(session, person_id, photo_id)
    if photo is None:
        raise NotFound(f"no photo {photo_id} on person {person_id}")
    return enrol_photo(session, photo, actor, face=face, box=box, templates=templates_in_request())


def complete_templates(photo_id: int) -> None:
    """After an upload's commit: the photo's 7 condition templates computed and stored (on its own
    session). A photo whose templates never arrive (the process stopped) is completed by faces-reencode."""
    from app.db import get_sessionmaker

    try:
        with get_sessionmaker()() as session:
            row = repository.photo_face(session, photo_id)
            photo = repository.photo(session, photo_id)
            if row is None or row.chosen is None or photo is None:
                return
            found = encoders.find_faces(_grey(photo.data, "photo"))
            boxes = found.boxes()
            if row.chosen >= len(boxes) or boxes[row.chosen] != row.faces[row.chosen]:
                return  # enrolled again since, differently: that enrolment has its own completion
            encodings = [e for e in _encodings(photo, found, row.chosen) if e.feature == "embedding"]
            repository.replace_embedding(session, photo_id, encodings[0])
            versions.bump(session, FACES)
            session.commit()
    except Exception:  # noqa: BLE001 - a background step: logged, and faces-reencode completes it later
        log.exception("face templates of photo %s not computed", photo_id)


def enrolment_of(session: Session, photo_id: int) -> dict[str, Any]:
    row = repository.photo_face(session, photo_id)
    if row is None:
        return {"face": None, "faces": [], "warning": "not enrolled yet: run python -m app faces-reencode"}
    face = {"box": row.faces[row.chosen]} if row.chosen is not None else None
    return {"face": face, "faces": [{"box": b} for b in row.faces], "warning": row.warning}


def reencode(session_factory: Any, actor: Actor, *, everything: bool = False) -> dict[str, int]:
    """Re-encode photos whose encodings are missing or of another model version (all with ``everything``),
    each in its own transaction; the chosen face is kept (by its box) when still found."""
    with session_factory() as session:
        ids = repository.active_photo_ids(session)
        stored = repository.encoding_versions(session)
        faces = repository.photo_faces(session, ids)
    current = {f: v for f, (_, v) in encoders.model_versions().items()}
    counts = {"photos": len(ids), "encoded": 0, "no_face": 0, "up_to_date": 0}
    for photo_id in ids:
        previous = faces.get(photo_id)
        fresh = stored.get(photo_id, {}) == current or (previous is not None and previous.chosen is None)
        if fresh and not everything:
            counts["up_to_date"] += 1
            continue
        with session_factory() as session:
            photo = repository.photo(session, photo_id)
            chosen_box = previous.faces[previous.chosen] if previous is not None and previous.chosen is not None \
                and previous.chosen > 0 else None
            try:
                outcome = enrol_photo(session, photo, actor, box=chosen_box)
            except InvalidInput:  # the chosen face is no longer found: the largest instead
                outcome = enrol_photo(session, photo, actor)
            session.commit()
        counts["encoded" if outcome["face"] else "no_face"] += 1
    return counts


# --- the search gallery --------------------------------------------------------------------------------

@dataclass
class _Cached:
    key: tuple
    gallery: matching.FaceGallery


_CACHE: _Cached | None = None
_LOCK = threading.Lock()


def load_gallery(session: Session) -> matching.FaceGallery:
    current = {f: v for f, (_, v) in encoders.model_versions().items()}
    by_photo: dict[int, dict[str, Any]] = {}
    for row in repository.gallery_rows(session):
        version = row.model_version.removesuffix(encoders.PENDING)
        if version != current.get(row.feature):
            continue  # of another model: left out until re-encoded
        matrix = np.frombuffer(row.data, dtype=row.dtype).reshape(-1, row.dim)
        if row.feature == "embedding" and len(matrix) < len(TEMPLATE_CONDITIONS):
            # Templates still pending: every condition compares with the clean one meanwhile.
            matrix = np.repeat(matrix[:1], len(TEMPLATE_CONDITIONS), axis=0)
        entry = by_photo.setdefault(row.photo_id, {"person": row.person_id})
        entry[row.feature] = (row.parts, matrix)
    photo_ids, person_ids, embeddings, rois, sift = [], [], [], [], []
    for photo_id, entry in by_photo.items():
        if not all(f in entry for f in encoders.FEATURES):
            continue
        photo_ids.append(photo_id)
        person_ids.append(entry["person"])
        embeddings.append(entry["embedding"][1])
        rois.append(entry["roi"][1][0])
        parts, matrix = entry["sift"]
        windows, start = {}, 0
        for name, rows in parts:
            windows[name] = matrix[start:start + rows]
            start += rows
        sift.append(windows)
    return matching.FaceGallery.build(photo_ids, person_ids, embeddings, rois, sift)


def gallery(session: Session) -> matching.FaceGallery:
    """The cached gallery, reloaded when an enrolment or a record changed since it was read."""
    global _CACHE
    key = (versions.current(session, FACES), versions.current(session, versions.PERSONS))
    with _LOCK:
        if _CACHE is not None and _CACHE.key == key:
            return _CACHE.gallery
        loaded = load_gallery(session)
        _CACHE = _Cached(key, loaded)
        return loaded


# --- search --------------------------------------------------------------------------------------------

def methods() -> list[dict[str, str]]:
    return [dict(m) for m in METHODS]


def _description(raw: str | None) -> dict[str, Any] | None:
    if raw is None or not raw.strip():
        return None
    from app.search.schemas import Description

    try:
        value = json.loads(raw)
    except json.JSONDecodeError as error:
        raise InvalidInput(f"description: not JSON ({error.msg}); send the same object as /api/search's "
                           "description", {"field": "description"}) from None
    if not isinstance(value, dict):
        raise InvalidInput("description: a JSON object of attribute answers", {"field": "description"})
    from pydantic import ValidationError

    try:
        return Description.model_validate(value).answers()
    except ValidationError as error:
        first = error.errors()[0]
        where = ".".join(str(p) for p in first["loc"])
        raise InvalidInput(f"description.{where}: {first['msg']}", {"field": f"description.{where}"}) from None


def search(session: Session, reader: Session, principal: Principal, *, data: bytes, method: str | None,
           limit: int, description: str | None, face: int | None, case_id: int | None,
           use_statements: bool = True) -> dict[str, Any]:
    method = method or BEST_METHOD
    if method not in METHOD_NAMES:
        raise InvalidInput(f"method: {method!r} is not a face method; one of {', '.join(METHOD_NAMES)}",
                           {"field": "method", "allowed": list(METHOD_NAMES)})
    answers = _description(description)
    descriptions = [answers] if answers is not None else []
    if case_id is not None:
        from app.cases import service as cases

        cases.get_case(reader, case_id, principal)
        if not descriptions and use_statements:  # the case's current statements, fused with the photo
            descriptions = [dict(s.answers) for s in cases.case_statements(reader, case_id, principal,
                                                                         current_only=True)]
    grey = _grey(data, "photo")
    found = encoders.find_faces(grey)
    boxes = found.boxes()
    if not boxes:
        raise NoFace("No face was found on the photo. Use a photo where the face is at least about 40 "
                     "pixels wide, or crop the photo to the face.", {"field": "photo"})
    k = _pick(found, face, None)
    probe = encoders.probe_features(found.work, found.locations[k])
    faces = gallery(reader)
    ranked: list[tuple[int, int, float, int]] = []
    fusion = None
    if len(faces):
        scores = matching.method_scores(faces, probe, method)
        if descriptions:
            from app.faces import fusion as fuse

            scores, fusion = fuse.with_description(reader, faces, scores, descriptions)
        ranked = matching.rank_persons(faces, scores, limit)
    explanations = matching.contributions(faces, probe, np.array([r[3] for r in ranked], dtype=int))
    shown = persons.shown(reader, [r[0] for r in ranked])
    results = []
    for (person_id, photo_id, score, row), explanation in zip(ranked, explanations, strict=True):
        if person_id not in shown or shown[person_id][0].deleted_at is not None:
            continue
        explanation = {"components": explanation, "probe_conditions": list(probe.conditions),
                       **({"fusion": fusion[row]} if fusion else {})}
        results.append({"rank": len(results) + 1, "score": round(score, 6), "person": out_fields(*shown[person_id]),
                        "photo_id": photo_id, "photo_url": f"/api/persons/{person_id}/photos/{photo_id}",
                        "explanation": explanation})
    record(session, principal.actor, "face.search", object_type="face_search",
           detail={"method": method, "probe_sha256": hashlib.sha256(data).hexdigest(), "face": boxes[k],
                   "faces": len(boxes), "case_id": case_id, "descriptions": descriptions,
                   "returned": [r["person"]["id"] for r in results]})
    return {"method": method, "disclaimer": DISCLAIMER, "face": {"box": boxes[k]},
            "faces": [{"box": b} for b in boxes], "probe_conditions": list(probe.conditions),
            "gallery_photos": len(faces), "witnesses": len(descriptions), "results": results}
