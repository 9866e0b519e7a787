"""What the browser tests share: the server handle, signing in, set-up through the API, reading the page."""

from __future__ import annotations

import itertools
import json
import re
import subprocess
import time
import urllib.error
import urllib.request
from dataclasses import dataclass, field
from pathlib import Path

from playwright.sync_api import Page, expect

ROOT = Path(__file__).resolve().parents[2]
DIST = ROOT / "frontend" / "dist"
AXE = ROOT / "frontend" / "node_modules" / "axe-core" / "axe.min.js"
SCREENSHOTS = ROOT / "test-artifacts" / "screenshots"
CHROMIUM = "/usr/bin/chromium"
CHROMIUM_ARGS = ["--no-sandbox", "--disable-gpu", "--disable-background-networking", "--disable-component-update",
                 "--disable-sync", "--no-first-run", "--disable-quic"]
PASSWORD = "e2e-password-0123"
TABLET = {"width": 768, "height": 1024}
DESKTOP = {"width": 1280, "height": 900}


@dataclass
class Server:
    url: str
    data_dir: Path
    process: subprocess.Popen
    tokens: dict = field(default_factory=dict)

    def api(self, method: str, path: str, body: object | None = None, *, token: str | None = None,
            content_type: str = "application/json") -> tuple[int, object]:
        """A direct API call (test set-up only; the tests themselves go through the browser)."""
        data = None
        headers = {"Accept": "application/json"}
        if body is not None:
            data = body.encode() if isinstance(body, str) else json.dumps(body).encode()
            headers["Content-Type"] = content_type
        if token:
            headers["Authorization"] = f"Bearer {token}"
        request = urllib.request.Request(self.url + path, data=data, method=method, headers=headers)
        try:
            with urllib.request.urlopen(request, timeout=30) as response:
                raw = response.read()
                return response.status, json.loads(raw) if raw else None
        except urllib.error.HTTPError as error:
            raw = error.read()
            return error.code, json.loads(raw) if raw else None

    def token(self, username: str) -> str:
        if username in self.tokens:
            return self.tokens[username]
        request = urllib.request.Request(
            self.url + "/api/auth/token", method="POST",
            data=f"username={username}&password={PASSWORD}".encode(),
            headers={"Content-Type": "application/x-www-form-urlencoded"})
        with urllib.request.urlopen(request, timeout=30) as response:
            self.tokens[username] = json.loads(response.read())["access_token"]
        return self.tokens[username]


def screenshot(page, name: str, timeout: float = 10_000) -> Path:
    """A full-page screenshot; pages with the 3-D view (software WebGL) need a longer `timeout`."""
    SCREENSHOTS.mkdir(parents=True, exist_ok=True)
    path = SCREENSHOTS / f"{name}.png"
    page.screenshot(path=str(path), full_page=True, timeout=timeout)
    return path


_counter = itertools.count(1)


def unique(prefix: str) -> str:
    return f"{prefix}-{int(time.time() * 1000) % 10_000_000}-{next(_counter)}"


def sign_in(page: Page, username: str) -> None:
    page.goto("/")
    page.get_by_label("Username").fill(username)
    page.get_by_label("Password").fill(PASSWORD)
    page.get_by_role("button", name="Sign in").click()
    try:
        expect(page.get_by_role("button", name="Sign out")).to_be_visible()
    except AssertionError as error:
        raise AssertionError(f"sign-in failed; HTTP errors: {getattr(page, 'http_errors', [])}") from error


def api_case(server: Server, username: str = "officer") -> tuple[int, str]:
    token = server.token(username)
    reference = unique("E2E")
    status, body = server.api("POST", "/api/cases", {"reference": reference, "title": f"Case {reference}"}, token=token)
    assert status == 201, body
    return body["id"], reference  # type: ignore[index]


def api_statement(server: Server, case_id: int, description: dict, *, witness: str = "Witness A",
                  username: str = "officer", confidences: dict | None = None) -> dict:
    token = server.token(username)
    status, body = server.api("POST", f"/api/cases/{case_id}/statements", {
        "witness": witness, "description": description, "viewing_condition": "viewed",
        "confidences": confidences or {}, "free_recall": "seen at the bus stop",
    }, token=token)
    assert status == 201, body
    return body  # type: ignore[return-value]


def statements(server: Server, case_id: int, username: str = "officer") -> list[dict]:
    status, body = server.api("GET", f"/api/cases/{case_id}/statements", token=server.token(username))
    assert status == 200, body
    return body  # type: ignore[return-value]


def draft_when(server: Server, case_id: int, ready, timeout: float = 10.0) -> dict:
    """The case's server-side draft once `ready(data)` holds: the console saves after it moves on."""
    deadline = time.monotonic() + timeout
    while True:
        status, draft = server.api("GET", f"/api/cases/{case_id}/draft", token=server.token("officer"))
        assert status == 200, draft
        data = draft["data"] if isinstance(draft, dict) else None
        if data is not None and ready(data):
            return data
        assert time.monotonic() < deadline, f"the draft never got there: {data}"
        time.sleep(0.1)


def has_endpoint(server: Server, method: str, path: str) -> bool:
    status, schema = server.api("GET", "/api/openapi.json")
    return status == 200 and method.lower() in schema.get("paths", {}).get(path, {})  # type: ignore[union-attr]


def robot_says(page: Page):
    return page.locator("#robot-says")


def pick(page: Page, accessible_name: str) -> None:
    """Clicks the picture card whose radio is named `accessible_name` (e.g. "3: Round")."""
    radio = page.get_by_role("radio", name=accessible_name, exact=True)
    page.locator("label.choice", has=radio).click()
    expect(radio).to_be_checked()


def question_is(page: Page, label: str) -> None:
    expect(page.locator("h2.question")).to_contain_text(label)


def web_storage(page: Page) -> dict:
    return page.evaluate("() => ({local: {...localStorage}, session: {...sessionStorage}})")


def tab_to(page: Page, name: str | re.Pattern, limit: int = 60) -> None:
    """Presses Tab until the focused element's text or label matches `name` (keyboard-only navigation)."""
    pattern = name if isinstance(name, re.Pattern) else re.compile(re.escape(name))
    for _ in range(limit):
        page.keyboard.press("Tab")
        # Not the page itself: once Tab has passed the last element focus is on <body>, whose text
        # holds every name on the page (a list still loading made this match and Enter do nothing).
        text = page.evaluate("() => { const e = document.activeElement; "
                             "if (!e || e === document.body || e === document.documentElement) return ''; "
                             "return e.getAttribute('aria-label') || (e.labels && e.labels[0] ? "
                             "e.labels[0].innerText : '') || e.innerText || e.value || '' }")
        if pattern.search((text or "").strip()):
            return
    raise AssertionError(f"no focusable element named {name!r} within {limit} Tab presses")


def axe_violations(page: Page, axe_source: str) -> list[dict]:
    """Serious and critical axe-core violations of the page as it is now."""
    if not page.evaluate("() => typeof window.axe !== 'undefined'"):
        page.evaluate(axe_source)
    found = page.evaluate("""async () => {
        const r = await axe.run(document, {resultTypes: ['violations']});
        return r.violations.map(v => ({id: v.id, impact: v.impact, help: v.help,
                                       nodes: v.nodes.slice(0, 5).map(n => n.target.join(' '))}));
    }""")
    return [v for v in found if v["impact"] in ("serious", "critical")]
