from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, File, Path, UploadFile

from app.auth.deps import Officer
from app.config import get_settings
from app.db import ReadSessionDep, SessionDep
from app.errors import PayloadTooLarge, responses
from app.liveness import service, stereo_service
from app.liveness.schemas import ChallengeCreate, ChallengeOut, PreviewOut, StereoOut, VerdictOut

router = APIRouter(prefix="/api/liveness", tags=["liveness"])

PREVIEW_BYTES = 512 * 1024
ChallengeId = Annotated[str, Path(min_length=1, max_length=64)]


def _read_capped(upload: UploadFile, limit: int, name: str) -> bytes:
    data = upload.file.read(limit + 1)
    if len(data) > limit:
        raise PayloadTooLarge(f"{name}: larger than {limit:,} bytes.", {"field": name, "max_bytes": limit})
    return data


@router.post("/challenges", response_model=ChallengeOut, status_code=201, operation_id="create_liveness_challenge",
             responses=responses())
def create_challenge(session: SessionDep, principal: Officer, body: ChallengeCreate | None = None) -> ChallengeOut:
    """A random, single-use, expiring sequence of actions (section 6.2), chosen by the server."""
    challenge = service.issue(session, body or ChallengeCreate(), principal, get_settings())
    return service.to_out(challenge)


@router.post("/challenges/{challenge_id}/response", response_model=VerdictOut,
             operation_id="answer_liveness_challenge", responses=responses(404, 409, 410, 413, 415))
def answer_challenge(challenge_id: ChallengeId, session: SessionDep, reader: ReadSessionDep, principal: Officer,
                     video: Annotated[UploadFile, File(description="WebM or MP4, as MediaRecorder makes it")]
                     ) -> VerdictOut:
    """The server decides from its own analysis of the frames: each action in the issued order and in
    time, one face throughout, and the record's person when the challenge named one. Answered once."""
    settings = get_settings()
    data = _read_capped(video, settings.max_video_bytes, "video")
    return service.answer(session, reader, challenge_id, data, principal, settings)


@router.post("/challenges/{challenge_id}/preview", response_model=PreviewOut,
             operation_id="preview_liveness_face", responses=responses(404, 409, 410, 413, 415))
def preview_face(challenge_id: ChallengeId, session: SessionDep, reader: ReadSessionDep, principal: Officer,
                 frame: Annotated[UploadFile, File(description="A small still of the camera (JPEG or PNG)")]
                 ) -> PreviewOut:
    """The face box the console draws on its live preview while the challenge is open; a guide only."""
    data = _read_capped(frame, PREVIEW_BYTES, "frame")
    return service.preview_box(session, reader, challenge_id, data, principal)


@router.post("/stereo", response_model=StereoOut, operation_id="check_liveness_stereo",
             responses=responses(413, 415))
def check_stereo(session: SessionDep, principal: Officer,
                 left: Annotated[UploadFile, File(description="Left camera image (JPEG, PNG or WebP)")],
                 right: Annotated[UploadFile, File(description="Right camera image, rectified with the left")]
                 ) -> StereoOut:
    """Section 6.3: block-matching disparity, the eight summed-gradient features from the nose tip, and
    the Fisher (LDA) decision: a face is three-dimensional, a photo is flat."""
    limit = get_settings().max_photo_bytes
    return stereo_service.check(session, _read_capped(left, limit, "left"), _read_capped(right, limit, "right"),
                                principal)
