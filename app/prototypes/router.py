"""The numbered prototype pictures of the dialogue (section 3.3.1) and composite sketches, as SVG."""

from __future__ import annotations

from functools import lru_cache

from fastapi import APIRouter, Response
from pydantic import BaseModel

from app import vocabulary as vocab
from app.audit.service import record
from app.auth.deps import Officer
from app.common.attributes import Description
from app.common.types import PathId
from app.db import SessionDep
from app.drawing.composite import composite_svg
from app.drawing.prototypes import DEFAULT_CODES, prototype_svg
from app.errors import NotFound, responses
from app.persons.service import get_active

router = APIRouter(prefix="/api", tags=["prototypes"])

SVG = "image/svg+xml"
SVG_RESPONSE = {200: {"content": {SVG: {}}, "description": "SVG picture"}}


class PrototypeOut(BaseModel):
    attribute: str
    code: int
    label: str
    url: str


@lru_cache(maxsize=256)
def _prototype(attribute: str, code: int, size: int) -> str:
    return prototype_svg(attribute, code, size=size)


@router.get("/prototypes", response_model=list[PrototypeOut], operation_id="list_prototypes",
            responses=responses())
def list_prototypes(_: Officer) -> list[PrototypeOut]:
    """Every facial attribute value with the URL of its numbered picture."""
    return [PrototypeOut(attribute=key, code=int(code), label=label, url=f"/api/prototypes/{key}/{code}.svg")
            for key in DEFAULT_CODES for code, label in vocab.BY_KEY[key].values.items()]


@router.get("/prototypes/{attribute}/{code}.svg", operation_id="get_prototype_svg", response_class=Response,
            responses={**SVG_RESPONSE, **responses(404)})
def get_prototype(attribute: str, code: int, _: Officer, size: int = 240) -> Response:
    if attribute not in DEFAULT_CODES:
        raise NotFound(f"no prototypes for {attribute!r}; facial attributes: {', '.join(DEFAULT_CODES)}")
    if code not in vocab.BY_KEY[attribute].values:
        raise NotFound(f"{attribute} has no value {code}; allowed values: {vocab.BY_KEY[attribute].domain_text()}")
    size = min(max(size, 32), 1024)
    return Response(_prototype(attribute, code, size), media_type=SVG,
                    headers={"Cache-Control": "private, max-age=3600"})


@router.post("/composite.svg", operation_id="composite_svg", response_class=Response,
             responses={**SVG_RESPONSE, **responses()})
def post_composite(description: Description, _: Officer) -> Response:
    """The composite face of a description (Figure 4.1.1): the chosen prototypes placed together."""
    return Response(composite_svg(description.answers()), media_type=SVG)


@router.get("/persons/{person_id}/composite.svg", operation_id="person_composite_svg", response_class=Response,
            responses={**SVG_RESPONSE, **responses(404)})
def person_composite(person_id: PathId, session: SessionDep, principal: Officer) -> Response:
    """A record's own composite, shown where the record has no photo."""
    person = get_active(session, person_id)
    record(session, principal.actor, "person.composite_view", object_type="person", object_id=person_id)
    return Response(composite_svg({key: getattr(person, key) for key in vocab.ATTRIBUTE_KEYS},
                                  title=f"Composite of record {person.external_id}"), media_type=SVG)
