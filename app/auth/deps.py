"""Request authentication (Bearer token or the console's HttpOnly cookie) and role checks."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Annotated

from fastapi import Depends, Request
from fastapi.security import OAuth2PasswordBearer
from sqlalchemy.orm import Session
from starlette.concurrency import run_in_threadpool

from app.audit.service import Actor, record
from app.auth.models import AuthToken, User
from app.auth.service import authenticate, touch
from app.config import get_settings
from app.db import ReadSessionDep, SessionDep
from app.errors import Forbidden, Unauthorized

ROLE_RANK = {"officer": 1, "analyst": 2, "admin": 3}
UNSAFE_METHODS = {"POST", "PUT", "PATCH", "DELETE"}
CSRF_HEADER = "x-requested-with"

oauth2_scheme = OAuth2PasswordBearer(tokenUrl="/api/auth/token", auto_error=False)


@dataclass
class Principal:
    user: User
    token: AuthToken
    actor: Actor

    @property
    def role(self) -> str:
        return self.user.role


def client_ip(request: Request) -> str:
    return request.client.host if request.client else ""


def get_principal(request: Request, session: SessionDep, reader: ReadSessionDep,
                  bearer: Annotated[str | None, Depends(oauth2_scheme)]) -> Principal:
    token = bearer
    if not token:
        token = request.cookies.get(get_settings().cookie_name)
        # A cookie rides along on cross-site requests; a custom header cannot without CORS, which is off.
        if token and request.method in UNSAFE_METHODS and not request.headers.get(CSRF_HEADER):
            raise Forbidden("Cookie sessions need the X-Requested-With header on changes (CSRF protection).")
    if not token:
        raise Unauthorized()
    user, row, due = authenticate(reader, token)
    if due:  # at most once a minute per session: the idle clock
        touch(session, row.id)
    principal = Principal(user, row, Actor(user.id, user.username, client_ip(request)))
    request.state.principal = principal
    return principal


CurrentPrincipal = Annotated[Principal, Depends(get_principal)]


def require(role: str):
    """Dependency: the caller's role must be at least `role` (officer < analyst < admin)."""

    # async: the role check itself is a dictionary lookup, so an allowed request does not pay a thread
    # hop for it (FINDINGS.md B10); a denial writes its audit event on a worker thread.
    async def dependency(request: Request, principal: CurrentPrincipal, session: SessionDep) -> Principal:
        if ROLE_RANK[principal.role] < ROLE_RANK[role]:
            detail = {"path": request.url.path, "method": request.method, "needs": role, "role": principal.role}
            await run_in_threadpool(_record_denial, session, principal, detail)
            raise Forbidden(f"This needs the {role} role; your account is {principal.role}.",
                            {"needs": role, "role": principal.role})
        return principal

    dependency.required_role = role  # read by the access-matrix test and the docs
    return dependency


def _record_denial(session: Session, principal: Principal, detail: dict) -> None:
    record(session, principal.actor, "access.denied", outcome="denied", detail=detail)
    session.commit()


Officer = Annotated[Principal, Depends(require("officer"))]
Analyst = Annotated[Principal, Depends(require("analyst"))]
Admin = Annotated[Principal, Depends(require("admin"))]
