"""GET /api/faces/methods and POST /api/faces/search: possible matches for a face, never identifications."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, File, Form, UploadFile

from app.auth.deps import Officer
from app.common.text import Text
from app.common.types import MAX_ID
from app.config import get_settings
from app.db import ReadSessionDep, SessionDep
from app.errors import ErrorBody, InvalidInput, responses
from app.faces import service
from app.faces.schemas import FaceMethodOut, FaceSearchOut

router = APIRouter(prefix="/api/faces", tags=["faces"])


@router.get("/methods", response_model=list[FaceMethodOut], operation_id="list_face_methods",
            responses=responses())
def list_methods(_: Officer) -> list[FaceMethodOut]:
    """The face recognition methods: the thesis's (pca, half_pca, component_sift) and ours."""
    return [FaceMethodOut(**m) for m in service.methods()]


@router.post("/search", response_model=FaceSearchOut, operation_id="search_faces",
             responses={**responses(404, 413, 415),
                        422: {"model": ErrorBody, "description": "no_face: no face found on the photo; or "
                              "invalid_input naming the field"}})
def search_faces(
    session: SessionDep,
    reader: ReadSessionDep,
    principal: Officer,
    photo: Annotated[UploadFile, File(description="the probe: JPEG, PNG or WebP")],
    method: Annotated[Text | None, Form(max_length=64, description="a name from /api/faces/methods; "
                                       "default the best")] = None,
    limit: Annotated[int, Form(ge=1, le=100)] = 30,
    description: Annotated[Text | None, Form(max_length=20_000, description="a JSON object, the same as "
                                            "/api/search's description, fused with the photo")] = None,
    face: Annotated[int | None, Form(ge=0, le=1000, description="which face of faces to search with; "
                                     "default the largest")] = None,
    case_id: Annotated[int | None, Form(ge=1, le=MAX_ID, description="the case searched for: without a "
                                        "description, its current statements are fused with the photo")] = None,
    use_statements: Annotated[bool, Form(description="fuse the case's statements (when case_id is given "
                                         "and no description)")] = True,
) -> FaceSearchOut:
    """Record photos whose face is like the probe's, best first, with each face component's part."""
    data = photo.file.read(get_settings().max_photo_bytes + 1)
    if not data:
        raise InvalidInput("photo: the uploaded file is empty.", {"field": "photo"})
    answer = service.search(session, reader, principal, data=data, method=method or None, limit=limit,
                            description=description, face=face, case_id=case_id,
                            use_statements=use_statements)
    return FaceSearchOut.model_validate(answer)
