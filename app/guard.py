"""What every request passes before the app reads its body: a credential presented, and a size cap.

FastAPI reads a request's whole body before any dependency runs, so without this a caller with no
token could make the server read and parse any size of body before being refused (issue 17: 300 MB
took 7.5 s and 1.6 GB). Here, before a byte of body is read:
- a request to the API, other than the few public routes, that presents no session token (Bearer
  header or the console's cookie) is answered 401; whether the token is valid is the routes' check;
- a body larger than its route's cap is answered 413: at once when Content-Length says so, else as
  soon as the bytes read pass the cap.
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass

from fastapi import HTTPException

PUBLIC = frozenset({("GET", "/api/health"), ("POST", "/api/auth/token"), ("POST", "/api/auth/session"),
                    ("GET", "/api/openapi.json"), ("HEAD", "/api/health")})
BODY_METHODS = frozenset({"POST", "PUT", "PATCH", "DELETE"})


@dataclass(frozen=True)
class BodyCaps:
    """Bytes a request body may have, by route; JSON bodies of a few fields get the default."""

    default: int
    csv: int
    photo: int
    analysis: int
    video: int = 0  # 0: the default cap
    stereo: int = 0

    def for_path(self, path: str) -> int:
        for pattern, kind in _ROUTE_CAPS:
            if pattern.fullmatch(path):
                return getattr(self, kind) or self.default
        return self.default


_ROUTE_CAPS = tuple((re.compile(pattern), kind) for pattern, kind in (
    (r"/api/(persons|views)/import", "csv"),
    (r"/api/persons/\d+/photos", "photo"),
    (r"/api/sketches", "photo"),
    (r"/api/faces/search", "photo"),
    (r"/api/roughset/analyze", "analysis"),
    (r"/api/kinematics/(ik|fk)", "analysis"),
    (r"/api/calibration", "analysis"),
    (r"/api/liveness/challenges/[^/]+/response", "video"),
    (r"/api/liveness/stereo", "stereo"),
    (r"/api/liveness/challenges/[^/]+/preview", "photo"),
))

MULTIPART_OVERHEAD = 64 * 1024


def _error(status: int, error: str, message: str, headers: tuple[tuple[bytes, bytes], ...] = ()):  # noqa: ANN202
    body = json.dumps({"error": error, "message": message, "detail": None}).encode()
    start = {"type": "http.response.start", "status": status,
             "headers": [(b"content-type", b"application/json"), (b"content-length", str(len(body)).encode()),
                         (b"connection", b"close"), *headers]}
    return start, {"type": "http.response.body", "body": body}


def presents_credential(scope: dict, cookie_name: bytes) -> bool:
    for name, value in scope.get("headers", ()):
        if name == b"authorization" and value[:7].lower() == b"bearer " and value[7:].strip():
            return True
        if name == b"cookie" and cookie_name + b"=" in value:
            return True
    return False


class RequestGuard:
    """A plain ASGI middleware (see SecurityHeaders in main.py for why not BaseHTTPMiddleware)."""

    def __init__(self, app, caps: BodyCaps, cookie_name: str) -> None:  # noqa: ANN001
        self.app, self.caps, self.cookie_name = app, caps, cookie_name.encode()

    async def __call__(self, scope, receive, send) -> None:  # noqa: ANN001
        path = scope.get("path", "") if scope["type"] == "http" else ""
        if not path.startswith("/api/"):
            await self.app(scope, receive, send)
            return
        method = scope["method"]
        if (method, path) not in PUBLIC and not presents_credential(scope, self.cookie_name):
            for message in _error(401, "not_authenticated", "Log in first: this needs a valid session.",
                                  ((b"www-authenticate", b"Bearer"),)):
                await send(message)
            return
        if method not in BODY_METHODS:
            await self.app(scope, receive, send)
            return
        cap = self.caps.for_path(path)
        declared = next((v for n, v in scope.get("headers", ()) if n == b"content-length"), None)
        if declared is not None and declared.isdigit() and int(declared) > cap:
            for message in _error(413, "payload_too_large", f"The request body is {int(declared):,} bytes; "
                                  f"this route takes at most {cap:,} bytes."):
                await send(message)
            return
        seen = 0

        async def counted():  # noqa: ANN202
            nonlocal seen
            message = await receive()
            if message["type"] == "http.request":
                seen += len(message.get("body", b""))
                if seen > cap:
                    # fastapi's HTTPException: FastAPI passes it on from its body parsing as it is.
                    raise HTTPException(413, f"The request body is larger than this route's limit of {cap:,} bytes.")
            return message

        await self.app(scope, counted, send)
