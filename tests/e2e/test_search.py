"""Possible matches in the browser: a statement's search, why each record matched, pages, refinement."""

from __future__ import annotations

import re

import pytest
from playwright.sync_api import Page, expect

from tests.e2e.support import Server, api_case, api_statement, has_endpoint, screenshot, sign_in

# Record thesis-S1 of the seeded Table 3.3.12, as a witness who saw her would describe her.
S1 = {"gender": "F", "age": 33, "height_cm": 162.56, "face_type": 1, "face_tone": 3, "eye_shape": 4,
      "eyebrow": 3, "lip": 2, "nose": 5, "special_mark": 1}


@pytest.fixture(autouse=True)
def _search_api(server: Server) -> None:
    if not has_endpoint(server, "post", "/api/cases/{case_id}/search"):
        pytest.xfail("the search API (POST /api/cases/{case_id}/search) is not in this build yet")


def test_search_shows_possible_matches_with_explanations(page: Page, server: Server) -> None:
    case_id, reference = api_case(server)
    statement = api_statement(server, case_id, S1)
    sign_in(page, "officer")
    page.goto(f"/cases/{case_id}/search?statement={statement['id']}")
    expect(page.get_by_role("checkbox", name=re.compile("Witness A"))).to_be_checked()
    page.get_by_label("Method").select_option("query")
    page.get_by_role("button", name="Search", exact=True).click()

    results = page.locator("section.results")
    expect(results.get_by_role("heading", level=2)).to_contain_text("possible match")
    expect(results.get_by_role("note")).to_contain_text("Possible matches")
    first = page.locator("ol.matches > li").first
    expect(first.get_by_role("heading")).to_contain_text("thesis-S1")
    expect(first.locator(".score")).to_have_text("score 1.000")
    expect(first.locator("p.agreed")).to_contain_text("Face type")
    expect(first.locator("p.disagreed")).to_contain_text("none")
    expect(first.get_by_role("img")).to_have_attribute("alt", re.compile("Composite drawn from record thesis-S1"))
    screenshot(page, "search-results")
    # "Possible matches" throughout: the console never calls a result an identification.
    text = page.locator("main").inner_text().replace(results.get_by_role("note").inner_text(), "")
    assert not re.search(r"identif", text, re.IGNORECASE), text

    # The refinement loop: change one answer, search again, the statement itself stays as given.
    page.get_by_text("Change answers and search again").click()
    page.get_by_label("Face type for Witness A").select_option(label="2: Rectangle")
    expect(page.locator("td.edited")).to_have_count(1)
    page.get_by_role("button", name="Search again").click()
    expect(results.get_by_role("heading", level=2)).to_contain_text("with changed answers")
    s1 = page.locator("ol.matches > li", has=page.get_by_role("heading", name=re.compile("thesis-S1")))
    expect(s1.locator("p.disagreed")).to_contain_text("Face type")
    status, stored = server.api("GET", f"/api/statements/{statement['id']}", token=server.token("officer"))
    assert status == 200 and stored["description"]["face_type"] == 1  # type: ignore[index]

    # Kept for good, the change is a correction: a new version; the witness's original stays as given.
    page.get_by_label(re.compile("Reason, to store the changed answers")).fill("the witness corrected the face shape")
    page.get_by_role("button", name="Store as a correction").click()
    expect(page.get_by_role("status").filter(has_text="Stored as version 2")).to_be_visible()
    expect(page.locator("td.edited")).to_have_count(0)
    versions = {s["version"]: s for s in server.api("GET", f"/api/cases/{case_id}/statements",
                                                      token=server.token("officer"))[1]}  # type: ignore[union-attr]
    assert versions[1]["description"]["face_type"] == 1 and versions[1]["is_current"] is False
    assert versions[2]["description"]["face_type"] == 2 and versions[2]["correction_reason"]

    page.goto(f"/cases/{case_id}")
    expect(page.get_by_role("table", name="Searches of this case").locator("tbody tr")).to_have_count(2)
    expect(page.get_by_role("heading", level=1)).to_contain_text(reference)


def test_fused_case_search_pages_through_possible_matches(page: Page, server: Server) -> None:
    case_id, _ = api_case(server)
    api_statement(server, case_id, S1, witness="Witness A")
    api_statement(server, case_id, {**S1, "nose": None, "lip": 6}, witness="Witness B", confidences={"lip": "unsure"})
    sign_in(page, "officer")
    page.goto(f"/cases/{case_id}/search")
    for witness in ("Witness A", "Witness B"):
        expect(page.get_by_role("checkbox", name=re.compile(witness))).to_be_checked()
    expect(page.get_by_text("their statements are fused into one ranking")).to_be_visible()
    methods = page.get_by_label("Method").locator("option").all_inner_texts()
    assert {"query", "roughset"} <= set(methods)
    ranking_all = next((m for m in methods if m not in ("query", "roughset")), methods[0])
    page.get_by_label("Method").select_option(ranking_all)
    page.get_by_role("button", name="Search", exact=True).click()
    heading = page.locator("section.results").get_by_role("heading", level=2)
    expect(heading).to_contain_text("possible match")
    total = int(re.match(r"\d+", heading.inner_text()).group())  # type: ignore[union-attr]
    items = page.locator("ol.matches > li")
    expect(items).to_have_count(min(total, 10))
    if total > 10:
        page.get_by_role("button", name="Next 10").click()
        expect(items.first).to_have_attribute("data-rank", "11")
        page.get_by_label("Possible matches per page").select_option("20")
        expect(items).to_have_count(min(total, 20))
    expect(items.first.locator("p.agreed")).to_be_visible()
    screenshot(page, "search-fused")
