"""axe-core on every main screen (no serious or critical violation), and the dialogue on a tablet."""

from __future__ import annotations

import re
from datetime import UTC, datetime

import pytest
from playwright.sync_api import Page, expect

from tests.e2e.support import Server, api_case, api_statement, axe_violations, has_endpoint, screenshot, sign_in

S1 = {"gender": "F", "age": 33, "height_cm": 162.56, "face_type": 1, "face_tone": 3, "eye_shape": 4,
      "eyebrow": 3, "lip": 2, "nose": 5, "special_mark": 1}


def draft_at(server: Server, case_id: int, step: str, answers: dict) -> None:
    """Puts a dialogue in progress into the case's server draft, as the console saves it."""
    data = {"format": "eyewitness-dialogue/1", "witness": "Witness A", "free_recall": "tall, in a grey coat",
            "viewing_condition": "forensic", "condition_notes": "20 m, dusk", "answers": answers, "step": step,
            "from_review": False, "started_at": datetime.now(UTC).isoformat()}
    status, body = server.api("PUT", f"/api/cases/{case_id}/draft", {"data": data}, token=server.token("officer"))
    assert status == 200, body


def answers_for(description: dict, vocabulary: dict) -> dict:
    out = {}
    for key, value in description.items():
        attribute = next(a for a in vocabulary["attributes"] if a["key"] == key)
        if attribute["kind"] == "interval":
            number = None  # an exact age or height; the console shows the range it falls in
        elif isinstance(value, int):
            number = value
        else:
            number = [v["code"] for v in attribute["values"]].index(value) + 1
        out[key] = {"value": value, "confidence": "sure", "number": number, "exact": attribute["kind"] == "interval"}
    return out


@pytest.fixture(scope="module")
def vocabulary(server: Server) -> dict:
    return server.api("GET", "/api/vocabulary", token=server.token("officer"))[1]  # type: ignore[return-value]


def check(page: Page, axe_source: str, name: str, found: dict) -> None:
    screenshot(page, name)
    violations = axe_violations(page, axe_source)
    if violations:
        found[name] = violations


def test_officer_screens_have_no_serious_axe_violations(page: Page, server: Server, axe_source: str,
                                                         vocabulary: dict) -> None:
    found: dict = {}
    page.goto("/")
    expect(page.get_by_label("Username")).to_be_visible()
    check(page, axe_source, "login", found)

    case_id, reference = api_case(server)
    api_statement(server, case_id, S1, confidences={"nose": "unsure"})
    sign_in(page, "officer")
    expect(page.get_by_role("link", name=reference)).to_be_visible()
    check(page, axe_source, "cases", found)

    page.goto(f"/cases/{case_id}")
    expect(page.locator("li.statement")).to_have_count(1)
    check(page, axe_source, "case", found)

    draft_at(server, case_id, "face_type", answers_for({"gender": "F", "age": 33, "height_cm": 162.56}, vocabulary))
    page.goto(f"/cases/{case_id}/statement")
    expect(page.locator("label.choice img").first).to_be_visible()
    check(page, axe_source, "dialogue-face-type", found)

    draft_at(server, case_id, "special_mark", answers_for({k: v for k, v in S1.items() if k != "special_mark"}, vocabulary))
    page.reload()
    expect(page.locator("table.mark-grid")).to_be_visible()
    check(page, axe_source, "dialogue-special-mark", found)

    draft_at(server, case_id, "age", answers_for({"gender": "F"}, vocabulary))
    page.reload()
    page.get_by_label("Age said by the witness").fill("17")
    page.keyboard.press("Enter")
    expect(page.get_by_role("group", name=re.compile("Which did the witness mean"))).to_be_visible()
    check(page, axe_source, "dialogue-age-asked-back", found)

    draft_at(server, case_id, "review", answers_for(S1, vocabulary))
    page.reload()
    expect(page.get_by_role("button", name="Submit the statement")).to_be_visible()
    expect(page.get_by_role("img", name="Composite face built from the answers above")).to_be_visible()
    check(page, axe_source, "dialogue-review", found)

    if has_endpoint(server, "post", "/api/cases/{case_id}/search"):
        page.goto(f"/cases/{case_id}/search")
        page.get_by_role("button", name="Search", exact=True).click()
        expect(page.locator("ol.matches > li").first).to_be_visible(timeout=30_000)
        check(page, axe_source, "search-results", found)
        page.get_by_label("Show the method's internals (for experts)").check()
        check(page, axe_source, "search-results-expert", found)
        page.locator("ol.matches > li").first.get_by_role("heading").get_by_role("link").click()
        expect(page.get_by_role("heading", name=re.compile("^Record "))).to_be_visible()
        expect(page.get_by_role("heading", name="Searches and cases")).to_be_visible()
        check(page, axe_source, "record-page", found)

    assert not found, f"serious/critical axe violations: {found}"


def test_analyst_and_admin_screens_have_no_serious_axe_violations(page: Page, server: Server, axe_source: str) -> None:
    found: dict = {}
    sign_in(page, "admin")
    page.goto("/records")
    expect(page.locator("table.records tbody tr").first).to_be_visible()
    page.get_by_role("button", name="Import CSV").click()
    check(page, axe_source, "records", found)
    page.goto("/views")
    expect(page.get_by_role("heading", name="Training views")).to_be_visible()
    expect(page.get_by_role("status")).to_have_count(0)  # loaded
    check(page, axe_source, "training-views", found)
    page.goto("/audit")
    expect(page.locator("table.audit tbody tr").first).to_be_visible()
    check(page, axe_source, "audit", found)
    page.goto("/accounts")
    expect(page.get_by_role("cell", name="officer", exact=True).first).to_be_visible()
    check(page, axe_source, "accounts", found)
    assert not found, f"serious/critical axe violations: {found}"


def test_dialogue_fits_a_tablet(tablet_page: Page, server: Server, axe_source: str, vocabulary: dict) -> None:
    page = tablet_page
    case_id, _ = api_case(server)
    sign_in(page, "officer")
    found: dict = {}
    for step, done in (("face_type", {"gender": "M", "age": 28, "height_cm": 180}),
                       ("special_mark", {k: v for k, v in S1.items() if k != "special_mark"}),
                       ("review", S1)):
        draft_at(server, case_id, step, answers_for(done, vocabulary))
        page.goto(f"/cases/{case_id}/statement")
        expect(page.get_by_text("Resumed the statement in progress")).to_be_visible()
        if step != "review":
            cards = page.locator("label.choice")
            values = next(a for a in vocabulary["attributes"] if a["key"] == step)["values"]
            expect(cards).to_have_count(len(values))
            expect(cards.locator("img").last).to_be_visible()
            for box in (cards.nth(i).bounding_box() for i in range(cards.count())):
                assert box and box["height"] >= 44 and box["width"] >= 44  # touch targets
        else:
            expect(page.get_by_role("button", name="Submit the statement")).to_be_visible()
        overflow = page.evaluate("() => document.documentElement.scrollWidth - document.documentElement.clientWidth")
        assert overflow <= 0, f"{step}: the page scrolls sideways by {overflow}px on a 768 px tablet"
        check(page, axe_source, f"tablet-dialogue-{step.replace('_', '-')}", found)
    api_statement(server, case_id, S1)
    page.goto(f"/cases/{case_id}")
    expect(page.locator("li.statement")).to_have_count(1)
    check(page, axe_source, "tablet-case", found)
    screens = ["/records"]
    if has_endpoint(server, "post", "/api/cases/{case_id}/search"):
        screens.append(f"/cases/{case_id}/search")
    for path in screens:
        page.goto(path)
        if "search" in path:
            page.get_by_role("button", name="Search", exact=True).click()
            expect(page.locator("ol.matches > li").first).to_be_visible(timeout=30_000)
        else:
            expect(page.locator("table.records tbody tr").first).to_be_visible()
        overflow = page.evaluate("() => document.documentElement.scrollWidth - document.documentElement.clientWidth")
        assert overflow <= 0, f"{path}: the page scrolls sideways by {overflow}px on a 768 px tablet"
        check(page, axe_source, "tablet-" + ("search-results" if "search" in path else "records"), found)
    assert not found, f"serious/critical axe violations: {found}"
