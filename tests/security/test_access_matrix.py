"""Every route, every role: no session -> 401, a lower role -> 403, the required role -> neither.

The required role of each route is read from its dependencies (app.auth.deps.require), so a new route
is covered the day it is added; a route with no role at all must be on the short public list.
"""

from __future__ import annotations

import re

import pytest
from fastapi.routing import APIRoute

from app.auth.deps import ROLE_RANK, get_principal
from app.main import create_app

PUBLIC = {("GET", "/api/health"), ("POST", "/api/auth/token"), ("POST", "/api/auth/session")}
SESSION_ONLY = {("GET", "/api/auth/me"), ("POST", "/api/auth/logout")}


def _required_role(dependant) -> str | None:
    stack = [dependant]
    while stack:
        node = stack.pop()
        role = getattr(node.call, "required_role", None)
        if role:
            return role
        stack.extend(node.dependencies)
    return None


def _needs_session(dependant) -> bool:
    stack = [dependant]
    while stack:
        node = stack.pop()
        if node.call is get_principal:
            return True
        stack.extend(node.dependencies)
    return False


def _api_routes(routes):
    """APIRoutes, including those of included routers (FastAPI keeps those nested)."""
    for route in routes:
        if isinstance(route, APIRoute):
            yield route
        elif hasattr(route, "effective_route_contexts"):
            yield from route.effective_route_contexts()


def routes():
    out = []
    for route in _api_routes(create_app().routes):
        if route.path.startswith("/api"):
            for method in sorted(route.methods):
                out.append((method, route.path, _required_role(route.dependant), _needs_session(route.dependant)))
    return sorted(set(out))


ROUTES = routes()


def concrete(path: str) -> str:
    path = path.replace("{attribute}", "nose").replace("{code}", "1").replace("{name}", "drawing.svg")
    return re.sub(r"\{[^}]+\}", "1", path)


def test_every_route_is_public_session_or_role_protected():
    for method, path, role, session in ROUTES:
        if (method, path) in PUBLIC:
            assert role is None and not session, (method, path)
        elif (method, path) in SESSION_ONLY:
            assert session, (method, path)
        else:
            assert role in ROLE_RANK, f"{method} {path} has no role check"


@pytest.mark.parametrize(("method", "path", "role"), [(m, p, r) for m, p, r, _ in ROUTES if r])
def test_no_session_is_401(client, method, path, role):
    response = client.request(method, concrete(path))
    assert response.status_code == 401, (method, path, response.text)


@pytest.mark.parametrize(("method", "path", "role"), [(m, p, r) for m, p, r, _ in ROUTES if r])
def test_roles_below_the_required_one_are_403(client, login, method, path, role):
    for lower in [name for name, rank in ROLE_RANK.items() if rank < ROLE_RANK[role]]:
        response = client.request(method, concrete(path), headers=login(lower))
        assert response.status_code == 403, (method, path, lower, response.text)
        assert role in response.json()["message"]


@pytest.mark.parametrize(("method", "path", "role"), [(m, p, r) for m, p, r, _ in ROUTES if r])
def test_the_required_role_gets_past_the_check(client, login, method, path, role):
    response = client.request(method, concrete(path), headers=login(role), json={})
    assert response.status_code not in (401, 403), (method, path, role, response.text)
    assert response.status_code < 500, (method, path, response.text)
