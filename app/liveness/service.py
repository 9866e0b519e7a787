"""Challenges issued, answered once, decided from the server's own analysis of the uploaded frames.

The request's write session is touched only at the end: the challenge is read on the read session, the
video decoded and analysed with no write transaction open (seconds of CPU; on SQLite a write transaction
would hold every other writer off), then one conditional UPDATE claims it (`repository.claim`)."""

from __future__ import annotations

import secrets
import threading
from datetime import datetime, timedelta

import numpy as np
from sqlalchemy.orm import Session

from app.audit.repository import append_committed
from app.audit.service import record
from app.auth.principal import Principal
from app.common.types import utcnow
from app.config import Settings
from app.errors import AppError, Conflict, InvalidInput, NotFound, PayloadTooLarge, UnsupportedMediaType
from app.liveness import challenge as drawing
from app.liveness import repository
from app.liveness.analysis import VideoAnalysis, analyse, default_tracker
from app.liveness.decision import Limits, Verdict, decide
from app.liveness.models import LivenessChallenge
from app.liveness.schemas import ChallengeCreate, ChallengeOut, MatchOut, PreviewOut, VerdictOut
from app.liveness.video import VideoError, read_video_bytes

# At most this many videos are decoded and analysed at once per process: each holds its frames in memory
# (a 10 s 640x360 clip is 200 MB decoded) and two cores' worth of CPU.
_ANALYSES = threading.BoundedSemaphore(2)
MAX_FPS = 30.0  # faster uploads keep every k-th frame: a blink lasts 100-400 ms, 3+ frames at 30 fps


class Gone(AppError):
    status_code = 410
    error = "gone"


def _visible(challenge: LivenessChallenge | None, principal: Principal) -> bool:
    """Officers see the challenges they were issued; analysts and admins see every one (as cases)."""
    return challenge is not None and (principal.role != "officer" or challenge.issued_by_id == principal.user.id)


def issue(session: Session, data: ChallengeCreate, principal: Principal, settings: Settings) -> LivenessChallenge:
    if data.person_id is not None:
        from app.persons import repository as persons

        person = persons.get(session, data.person_id)
        if person is None or person.deleted_at is not None:
            raise InvalidInput(f"person_id: no person record with id {data.person_id}.", {"field": "person_id"})
    actions = test_actions(settings) or drawing.draw()
    now = utcnow()
    challenge = repository.add(session, LivenessChallenge(
        public_id=secrets.token_hex(16), actions=list(actions), person_id=data.person_id,
        issued_by_id=principal.user.id, issued_by=principal.user.username, issued_at=now,
        expires_at=now + timedelta(seconds=settings.liveness_challenge_seconds)))
    # the actions are not in the audit event: the trail is readable by admins before the answer comes
    record(session, principal.actor, "liveness.challenge", object_type="liveness_challenge",
           object_id=challenge.public_id, detail={"person_id": data.person_id, "n_actions": len(actions)})
    return challenge


def test_actions(settings: Settings) -> tuple[str, ...] | None:
    """The deterministic challenge of the test environment (Settings refuses it anywhere else)."""
    if not settings.liveness_test_actions:
        return None
    if settings.environment != "test":  # (Settings already refuses this; a second lock on the same door)
        raise RuntimeError("EYEWITNESS_LIVENESS_TEST_ACTIONS is for the test environment only")
    return tuple(a.strip() for a in settings.liveness_test_actions.split(","))


def to_out(challenge: LivenessChallenge) -> ChallengeOut:
    return ChallengeOut(id=challenge.public_id, actions=challenge.actions, expires_at=challenge.expires_at)


def _refused(session: Session, principal: Principal, public_id: str, why: str, error: AppError) -> AppError:
    append_committed(session, principal.actor, "liveness.answer", object_type="liveness_challenge",
                     object_id=public_id[:64], outcome="refused", detail={"why": why})
    return error


def preview_box(session: Session, reader: Session, public_id: str, data: bytes, principal: Principal) -> PreviewOut:
    """The face box for the console's live preview (a small still of the camera, while the challenge is open):
    only a guide for the person; nothing of it counts toward the decision."""
    from app.common.images import decode
    from app.faces.locate import detect_faces

    challenge = repository.get(reader, public_id)
    if not _visible(challenge, principal):
        raise NotFound(f"no liveness challenge with id {public_id[:64]!r}")
    if challenge.answered_at is not None:
        raise Conflict("This challenge was already answered: ask for a new one.")
    if utcnow() > challenge.expires_at:
        raise Gone("This challenge expired: ask for a new one.")
    image = decode(data, "frame")
    boxes = detect_faces(image)
    if repository.first_preview(session, challenge.id, utcnow()):  # the camera started: once, not per frame
        record(session, principal.actor, "liveness.preview", object_type="liveness_challenge",
               object_id=public_id, detail={"face": bool(boxes)})
    return PreviewOut(box=list(boxes[0]) if boxes else None, width=image.shape[1], height=image.shape[0])


def check_answerable(session: Session, reader: Session, public_id: str, principal: Principal,
                     arrived: datetime) -> LivenessChallenge:
    challenge = repository.get(reader, public_id)
    if not _visible(challenge, principal):
        raise _refused(session, principal, public_id, "unknown",
                       NotFound(f"no liveness challenge with id {public_id[:64]!r}"))
    if challenge.answered_at is not None:
        raise _refused(session, principal, public_id, "answered",
                       Conflict("This challenge was already answered: ask for a new one.",
                                {"answered_at": challenge.answered_at.isoformat()}))
    if arrived > challenge.expires_at:
        raise _refused(session, principal, public_id, "expired",
                       Gone("This challenge expired: ask for a new one.",
                            {"expired_at": challenge.expires_at.isoformat()}))
    return challenge


MAX_MATCH_PHOTOS = 10  # of a record, encoded on the fly (~0.1 s each)
VIDEO_TYPES = {"webm": "video/webm", "mp4": "video/mp4"}


def video_kind(data: bytes) -> str:
    """WebM (Matroska's EBML magic) or MP4 (an ISO BMFF 'ftyp' box first), from the bytes themselves."""
    if data[:4] == b"\x1a\x45\xdf\xa3":
        return "webm"
    if data[4:8] == b"ftyp":
        return "mp4"
    raise UnsupportedMediaType("video: not a WebM or MP4 file; upload what the browser's MediaRecorder made.",
                               {"field": "video", "allowed": list(VIDEO_TYPES.values())})


def analyse_upload(data: bytes, settings: Settings) -> VideoAnalysis:
    """Decoded and analysed on the calling (worker) thread, never the event loop; 413 past the duration cap."""
    if not data:
        raise InvalidInput("video: the uploaded file is empty.", {"field": "video"})
    kind = video_kind(data)
    cap_s = settings.liveness_max_video_seconds
    with _ANALYSES:
        try:
            video = read_video_bytes(data, suffix="." + kind, max_frames=int(cap_s * MAX_FPS) + 2, max_fps=MAX_FPS)
        except VideoError as error:
            raise InvalidInput(f"video: {error} (a complete {kind.upper()} file is needed).",
                               {"field": "video", "allowed": list(VIDEO_TYPES.values())}) from None
        if video.duration_s > cap_s:
            raise PayloadTooLarge(f"video: longer than {cap_s:.0f} s; record only the challenge.",
                                  {"field": "video", "max_seconds": cap_s})
        return analyse(video)


def match_person(session: Session, person_id: int, analysis: VideoAnalysis) -> MatchOut | None:
    """The live face against the record's stored photos, encoded now with app/faces's encoder. None when
    no photo of the record shows a face the encoder can read (the reasons say so)."""
    import cv2

    from app.faces.embedding import embed
    from app.persons import repository as persons
    from app.persons import service as person_service

    if analysis.encodings is None or not len(analysis.encodings):
        return None
    person = persons.get(session, person_id)
    if person is None:
        return None
    templates = []
    for listed in persons.photos(session, [person_id])[person_id][:MAX_MATCH_PHOTOS]:
        photo = persons.photo(session, person_id, listed.id)
        image = cv2.imdecode(np.frombuffer(photo.data, np.uint8), cv2.IMREAD_COLOR) if photo else None
        if image is None:
            continue
        try:
            templates.append(embed(image))
        except RuntimeError:
            continue
    if not templates:
        return None
    probe = analysis.encodings.mean(axis=0)
    distance = float(min(np.linalg.norm(probe - t) for t in templates))
    threshold = default_tracker().same_person_distance
    return MatchOut(person=person_service.to_out(person).model_dump(mode="json"), score=round(1.0 - distance, 4),
                    possible_match=distance <= threshold, threshold=round(1.0 - threshold, 4))


def answer(session: Session, reader: Session, public_id: str, data: bytes, principal: Principal,
           settings: Settings) -> VerdictOut:
    arrived = utcnow()
    challenge = check_answerable(session, reader, public_id, principal, arrived)
    actions, person_id, challenge_id = tuple(challenge.actions), challenge.person_id, challenge.id
    analysis = analyse_upload(data, settings)
    verdict: Verdict = decide(analysis, actions, Limits())
    out = VerdictOut.model_validate(verdict.to_json())
    if person_id is not None:
        out.match = match_person(reader, person_id, analysis)
        if out.match is None:
            out.reasons.append(f"the record {person_id} has no photo with a readable face to compare")
        elif not out.match.possible_match:
            out.reasons.append(f"not a possible match for record {person_id} (score {out.match.score:.2f} < "
                               f"{out.match.threshold:.2f})")
        out.live = out.live and out.match is not None and out.match.possible_match
    stored = out.model_dump(mode="json", exclude={"match": {"person"}})
    if not repository.claim(session, challenge_id, arrived, out.live, stored):
        raise _refused(session, principal, public_id, "answered",
                       Conflict("This challenge was already answered: ask for a new one."))
    record(session, principal.actor, "liveness.answer", object_type="liveness_challenge", object_id=public_id,
           outcome="live" if out.live else "not_live",
           detail={"person_id": person_id, "live": out.live, "same_face": out.same_face,
                   "actions": [a.model_dump(mode="json") for a in out.actions], "reasons": out.reasons[:10],
                   "match_score": out.match.score if out.match else None, "frames": analysis.n_frames,
                   "seconds": round(analysis.duration_s, 2)})
    return out
