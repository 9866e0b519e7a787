"""App factory: routers, error handlers, security headers and the built web console."""

from __future__ import annotations

import logging
import uuid
from contextlib import asynccontextmanager
from pathlib import Path
from typing import Annotated

from fastapi import APIRouter, Depends, FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import FileResponse, JSONResponse, Response
from fastapi.staticfiles import StaticFiles
from sqlalchemy.exc import DBAPIError, OperationalError
from sqlalchemy.exc import TimeoutError as PoolTimeout
from starlette.concurrency import run_in_threadpool
from starlette.exceptions import HTTPException as StarletteHTTPException

from app import vocabulary
from app.auth.deps import Officer
from app.runtime import gcwatch
from app.runtime.stallwatch import StallWatch, StallWatchMiddleware
from app.vocabulary_schema import VocabularyOut
from app.config import configure_logging, get_settings
from app.db import database_state, get_read_scope
from app.errors import AppError
from app.guard import MULTIPART_OVERHEAD, PUBLIC, BodyCaps, RequestGuard

log = logging.getLogger("app")

API_CSP = "default-src 'none'; frame-ancestors 'none'"
CONSOLE_CSP = ("default-src 'self'; img-src 'self' data: blob:; style-src 'self' 'unsafe-inline'; "
               "script-src 'self'; connect-src 'self'; media-src 'self' blob:; frame-src 'self'; "
               "frame-ancestors 'self'; base-uri 'none'; form-action 'self'; object-src 'none'")
# The recorded 3-D view is one self-contained viser page with inline scripts, shown in an iframe.
SCENE_CSP = ("default-src 'self' data: blob:; script-src 'self' 'unsafe-inline' 'unsafe-eval' blob:; "
             "style-src 'self' 'unsafe-inline'; img-src 'self' data: blob:; worker-src 'self' blob:; "
             "connect-src 'self' data: blob:; font-src 'self' data:; frame-ancestors 'self'; object-src 'none'")


SVG_CSP = "default-src 'none'; style-src 'unsafe-inline'; frame-ancestors 'self'"
COMMON_HEADERS = ((b"x-content-type-options", b"nosniff"), (b"referrer-policy", b"no-referrer"),
                  (b"permissions-policy", b"camera=(self), geolocation=(), microphone=(self)"),
                  (b"cross-origin-opener-policy", b"same-origin"))


_OVERRIDDEN = (b"cache-control", b"content-security-policy", b"x-frame-options")


def _header_set(*pairs: tuple[str, str]) -> tuple[tuple[tuple[bytes, bytes], ...], frozenset[bytes]]:
    """(headers to add, the ones among them that replace what the endpoint set), built once."""
    headers = tuple((name.encode(), value.encode()) for name, value in pairs)
    return headers, frozenset(name for name, _ in headers if name in _OVERRIDDEN)


def _api_headers(csp: str, frames: str):  # noqa: ANN202
    return _header_set(("cache-control", "no-store"), ("content-security-policy", csp), ("x-frame-options", frames))


_SCENE_HEADERS = _api_headers(SCENE_CSP, "SAMEORIGIN")
_SVG_HEADERS = _api_headers(SVG_CSP, "SAMEORIGIN")
_API_HEADERS = _api_headers(API_CSP, "DENY")
_DOCS_HEADERS = _header_set(("x-frame-options", "DENY"))
_CONSOLE_HEADERS = _header_set(("content-security-policy", CONSOLE_CSP), ("x-frame-options", "SAMEORIGIN"))


def security_headers_for(path: str) -> tuple[tuple[tuple[bytes, bytes], ...], frozenset[bytes]]:
    """Which headers an answer gets, by path: API answers are never cached nor framed; the console may
    frame only itself (the recorded 3-D view); pictures and scene pages carry their own CSP."""
    if path.startswith("/api/"):
        if path.endswith("/scene.html"):
            return _SCENE_HEADERS
        return _SVG_HEADERS if path.endswith(".svg") else _API_HEADERS
    return _DOCS_HEADERS if path.startswith("/docs") else _CONSOLE_HEADERS


class SecurityHeaders:
    """A plain ASGI middleware (Starlette's BaseHTTPMiddleware costs a task and a queue per request)."""

    def __init__(self, app) -> None:  # noqa: ANN001
        self.app = app

    async def __call__(self, scope, receive, send) -> None:  # noqa: ANN001
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        extra, overriding = security_headers_for(scope.get("path", ""))

        async def with_headers(message) -> None:  # noqa: ANN001
            if message["type"] == "http.response.start":
                headers = [(n, v) for n, v in message.get("headers", []) if n.lower() not in overriding]
                names = {name.lower() for name, _ in headers}
                headers += [(n, v) for n, v in COMMON_HEADERS if n not in names]
                headers += extra
                message = {**message, "headers": headers}
            await send(message)

        await self.app(scope, receive, with_headers)


def _validation_detail(error: RequestValidationError) -> list[dict]:
    out = []
    for item in error.errors():
        location = [str(p) for p in item.get("loc", ()) if p not in ("body",)]
        message = str(item.get("msg", "invalid value")).removeprefix("Value error, ")
        out.append({"field": ".".join(location), "message": message, "type": item.get("type")})
    return out


async def _caller_refused(request: Request) -> AppError | None:
    """For a request refused as invalid before its route checked the caller (the searches check the
    session on the thread they search on): the Unauthorized its session gets, if it is not valid."""
    path = request.url.path
    if (not path.startswith("/api/") or (request.method, path) in PUBLIC
            or getattr(request.state, "principal", None) is not None):
        return None
    token = request.headers.get("authorization", "")[7:].strip() or request.cookies.get(get_settings().cookie_name)
    open_read = request.app.dependency_overrides.get(get_read_scope, get_read_scope)()

    def check() -> AppError | None:
        from app.auth.service import authenticate

        try:
            with open_read() as session:
                authenticate(session, token or "")
        except AppError as refused:
            return refused
        return None

    return await run_in_threadpool(check)


def create_app() -> FastAPI:
    settings = get_settings()
    configure_logging()
    gcwatch.watch()
    stalls = StallWatch()

    @asynccontextmanager
    async def lifespan(app: FastAPI):  # noqa: ANN202
        # Bound the request threads so the database pool (2 per thread) can never be exhausted.
        import anyio.to_thread

        from app.db import start_wal_checkpointer, stop_wal_checkpointer
        from app.worker import start_embedded_worker, stop_embedded_worker

        anyio.to_thread.current_default_thread_limiter().total_tokens = settings.request_threads
        checkpointer = start_wal_checkpointer(settings.database_url)
        from app.audit.anchor import start_anchorer

        anchorer = start_anchorer(settings)  # signed checkpoints of the audit chain's head (SECURITY.md)
        stalls.start()
        consumer = start_embedded_worker() if settings.embedded_worker else None
        from app.db import get_read_sessionmaker
        from app.search.methods import METHODS
        from app.search.service import ENGINE

        if settings.warm_up:
            ENGINE.prepare_in_background(get_read_sessionmaker(), list(METHODS))
        follower = (ENGINE.follow_changes(get_read_sessionmaker(), settings.follow_changes_seconds)
                    if settings.follow_changes_seconds > 0 else None)
        try:
            yield
        finally:
            if follower is not None:
                follower.stop()
            stalls.stop()
            if consumer is not None:
                stop_embedded_worker(consumer)
            if anchorer is not None:
                anchorer.stop()  # after the worker: its last events are anchored too
            if checkpointer is not None:
                stop_wal_checkpointer(checkpointer)

    app = FastAPI(
        title="Eyewitness identification service",
        version="0.1.0",
        description=(
            "Possible matches for a suspect from what an eyewitness remembers (after the thesis's chapter 3), "
            "and a composite sketch drawn by a simulated NAO arm when no record matches (chapter 4). "
            "Results are possible matches for an investigator to review, never identifications."
        ),
        lifespan=lifespan,
        openapi_url="/api/openapi.json",
        docs_url=None,  # served by _mount_docs, with a CSP
        redoc_url=None,
        # The service exports no OpenTelemetry data. FastAPI's own layer is off: FastAPI 0.163.2 does not
        # know opentelemetry-api 1.46's unconfigured logs provider, took it for a configured one, and ran
        # its per-request telemetry on every request for nothing (docs/findings.md B13).
        telemetry={"tracing": False, "metrics": False, "logs": False, "operation_spans": False},
    )

    @app.exception_handler(AppError)
    async def app_error(_: Request, exc: AppError) -> JSONResponse:
        return JSONResponse(exc.body(), status_code=exc.status_code, headers=exc.headers)

    @app.exception_handler(RequestValidationError)
    async def validation_error(request: Request, exc: RequestValidationError) -> JSONResponse:
        refused = await _caller_refused(request)
        if refused is not None:  # an unknown caller learns nothing of what the route takes
            return JSONResponse(refused.body(), status_code=refused.status_code, headers=refused.headers)
        detail = _validation_detail(exc)
        message = "; ".join(d["message"] if d["field"] and d["message"].startswith(d["field"].split(".")[-1])
                            else f"{d['field'] or 'body'}: {d['message']}" for d in detail[:5])
        return JSONResponse({"error": "invalid_input", "message": message, "detail": detail}, status_code=422)

    @app.exception_handler(StarletteHTTPException)
    async def http_error(_: Request, exc: StarletteHTTPException) -> JSONResponse:
        names = {404: "not_found", 405: "method_not_allowed", 413: "payload_too_large"}
        return JSONResponse({"error": names.get(exc.status_code, "http_error"), "message": str(exc.detail),
                             "detail": None}, status_code=exc.status_code, headers=getattr(exc, "headers", None))

    @app.exception_handler(OperationalError)
    @app.exception_handler(PoolTimeout)
    async def database_down(_: Request, exc: Exception) -> JSONResponse:
        log.warning("database unavailable: %s", exc)
        return JSONResponse({"error": "service_unavailable", "message": "The database is unavailable right "
                             "now; nothing was changed. Try again in a few seconds.", "detail": None},
                            status_code=503, headers={"Retry-After": "5"})

    @app.exception_handler(DBAPIError)
    async def database_error(request: Request, exc: DBAPIError) -> JSONResponse:
        if exc.connection_invalidated:
            return await database_down(request, exc)
        incident = uuid.uuid4().hex[:12]
        log.exception("database error %s", incident)
        return JSONResponse({"error": "internal_error", "message": f"Unexpected database error (incident "
                             f"{incident}); nothing was changed.", "detail": None}, status_code=500)

    @app.exception_handler(Exception)
    async def unexpected(_: Request, exc: Exception) -> JSONResponse:
        incident = uuid.uuid4().hex[:12]
        log.exception("unexpected error %s", incident, exc_info=exc)
        return JSONResponse({"error": "internal_error", "message": f"Unexpected error (incident {incident}); "
                             "nothing was changed.", "detail": None}, status_code=500)

    app.add_middleware(RequestGuard, cookie_name=settings.cookie_name, caps=BodyCaps(
        default=settings.max_json_bytes, csv=settings.max_csv_bytes,
        photo=settings.max_photo_bytes + MULTIPART_OVERHEAD, analysis=settings.max_analysis_bytes,
        video=settings.max_video_bytes + MULTIPART_OVERHEAD, stereo=2 * settings.max_photo_bytes + MULTIPART_OVERHEAD))
    app.add_middleware(SecurityHeaders)
    app.add_middleware(StallWatchMiddleware, watch=stalls)  # outermost: it times the whole request

    @app.get("/api/health", tags=["service"], operation_id="health")
    def health(state: Annotated[str, Depends(database_state)]) -> JSONResponse:
        """200 when the service answers and its database takes writes (no login); 503 naming what is wrong
        ("down", or "not_writable": e.g. a transaction holding SQLite's write lock)."""
        if state != "ok":
            return JSONResponse({"status": "unavailable", "database": state}, status_code=503,
                                headers={"Retry-After": "5"})
        return JSONResponse({"status": "ok", "database": "ok"})

    @app.get("/api/vocabulary", tags=["service"], operation_id="get_vocabulary", response_model=VocabularyOut)
    def get_vocabulary(_: Officer) -> dict:
        """Every attribute, code, label and band (thesis Tables 3.3.1-3.3.10): the console never hard-codes them."""
        return vocabulary.as_dict()

    for router in api_routers():
        app.include_router(router)
    from app.search.service import retrain_learned_in_background

    app.state.after_views_change = retrain_learned_in_background  # (app.views.router: views are below search)

    _mount_docs(app)
    _mount_console(app, settings.frontend_dist)
    _document_extra_models(app)
    return app


def api_routers() -> tuple[APIRouter, ...]:
    """The API's routers, busiest first: a request is matched against the routers in this order, and
    FastAPI 0.163 walks every route of each included router before the next (POST /api/search took
    96 us to match when included sixth, 13 us first). Safe only while no path fits routes of two
    routers (tested)."""
    from app.audit.router import router as audit_router
    from app.auth.router import router as auth_router
    from app.calibration.router import router as calibration_router
    from app.faces.router import router as faces_router
    from app.cases.router import router as cases_router
    from app.kinematics.router import router as kinematics_router
    from app.liveness.router import router as liveness_router
    from app.persons.router import router as persons_router
    from app.prototypes.router import router as prototypes_router
    from app.roughset.router import router as roughset_router
    from app.search.router import router as search_router
    from app.sketches.router import router as sketches_router
    from app.views.router import router as views_router

    return (search_router, cases_router, persons_router, auth_router, sketches_router, prototypes_router,
            views_router, roughset_router, audit_router, calibration_router, kinematics_router,
            faces_router, liveness_router)


def _document_extra_models(app: FastAPI) -> None:
    """Models used only in hand-written request bodies (POST /api/sketches takes JSON or multipart)."""
    from fastapi.openapi.utils import get_openapi

    from app.sketches.schemas import SketchIn

    def openapi() -> dict:
        if app.openapi_schema is None:
            schema = get_openapi(title=app.title, version=app.version, description=app.description,
                                 routes=app.routes)
            model = SketchIn.model_json_schema(ref_template="#/components/schemas/{model}")
            components = schema.setdefault("components", {}).setdefault("schemas", {})
            for name, sub in model.pop("$defs", {}).items():
                components.setdefault(name, sub)
            components["SketchIn"] = model
            app.openapi_schema = schema
        return app.openapi_schema

    app.openapi = openapi  # type: ignore[method-assign]


def _mount_docs(app: FastAPI) -> None:
    """Swagger UI at /docs under a CSP: its assets from the CDN FastAPI names, its one inline script by hash."""
    import base64
    import hashlib
    import re

    from fastapi.openapi.docs import get_swagger_ui_html

    page = get_swagger_ui_html(openapi_url=app.openapi_url or "", title=f"{app.title} - API",
                               oauth2_redirect_url=None)
    scripts = re.findall(rb"<script>(.*?)</script>", page.body, flags=re.S)
    hashes = " ".join("'sha256-" + base64.b64encode(hashlib.sha256(s).digest()).decode() + "'" for s in scripts)
    csp = (f"default-src 'none'; script-src https://cdn.jsdelivr.net {hashes}; "
           "style-src https://cdn.jsdelivr.net 'unsafe-inline'; img-src 'self' data: https://fastapi.tiangolo.com; "
           "connect-src 'self'; frame-ancestors 'none'; base-uri 'none'; form-action 'self'; object-src 'none'")

    @app.get("/docs", include_in_schema=False)
    def docs() -> Response:
        return Response(page.body, media_type="text/html", headers={"Content-Security-Policy": csp})


def _mount_console(app: FastAPI, dist: Path) -> None:
    index = dist / "index.html"
    if (dist / "assets").is_dir():
        app.mount("/assets", StaticFiles(directory=dist / "assets"), name="assets")

    @app.get("/", include_in_schema=False)
    @app.get("/{path:path}", include_in_schema=False)
    def console(path: str = "") -> Response:
        if path.startswith("api/") or path == "api":
            return JSONResponse({"error": "not_found", "message": f"no API route /{path}", "detail": None},
                                status_code=404)
        candidate = (dist / path).resolve()
        if path and candidate.is_file() and dist.resolve() in candidate.parents:
            return FileResponse(candidate)
        if index.is_file():
            return FileResponse(index, headers={"Cache-Control": "no-cache"})
        return JSONResponse({"error": "console_not_built", "message": "The web console is not built; run "
                             "`make run` (it builds frontend/).", "detail": None}, status_code=503)
