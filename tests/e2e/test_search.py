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
    # Issue 19 item 5: a score a person reads (against the top one), and each answer beside the record's value.
    expect(first.locator(".score")).to_contain_text("top score")
    grid = first.locator("table.match-grid")
    expect(grid.locator("tr[data-attribute=face_type]")).to_contain_text("agrees")
    expect(grid.locator("tr[data-attribute=age] td").first).to_have_text("33 years")
    expect(grid.locator("tr.disagrees")).to_have_count(0)
    expect(results.get_by_role("heading", level=2)).to_contain_text(
        re.compile(r"\d+ possible match(es)? carr(y|ies) real weight \(of \d+ listed\)"))
    expect(results).to_contain_text("Ranked by Description filter and match count")
    expect(first.get_by_role("img")).to_have_attribute("alt", re.compile("Composite drawn from record thesis-S1"))
    screenshot(page, "search-results")
    page.set_viewport_size({"width": 390, "height": 844})
    screenshot(page, "search-results-phone")
    assert page.evaluate("() => document.documentElement.scrollWidth") <= 390  # no sideways scrolling
    page.set_viewport_size({"width": 1366, "height": 900})
    screenshot(page, "search-results-1366")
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
    expect(s1.locator("table.match-grid tr[data-attribute=face_type]")).to_contain_text("disagrees")
    expect(s1.locator("table.match-grid tr[data-attribute=face_type] td").first).to_have_text("Rectangle (2)")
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
    searches = page.get_by_role("table", name="Searches of this case")
    expect(searches.locator("tbody tr")).to_have_count(2)
    expect(page.get_by_role("heading", level=1)).to_contain_text(reference)

    # A past search reopens from the case page, as it answered then (the first one: before the change).
    searches.locator("tbody tr").last.get_by_role("link").click()
    expect(page.get_by_role("status").filter(has_text="A past search, reopened")).to_be_visible()
    reopened = page.locator("ol.matches > li").first
    expect(reopened.get_by_role("heading")).to_contain_text("thesis-S1")
    expect(reopened.locator("table.match-grid tr[data-attribute=face_type]")).to_contain_text("agrees")

    # Every possible match opens its record's page, which lists the searches it appeared in.
    reopened.get_by_role("heading").get_by_role("link", name="thesis-S1").click()
    expect(page.get_by_role("heading", level=1)).to_have_text("Record thesis-S1")
    appeared = page.get_by_role("table", name="Searches in which this record was a possible match")
    expect(appeared.locator("tbody tr", has_text=reference)).to_have_count(2)
    expect(page.get_by_role("img", name="Composite drawn from record thesis-S1")).to_be_visible()
    expect(page.locator(".record-attributes")).to_contain_text("Oblong (1)")
    screenshot(page, "record-page")
    page.set_viewport_size({"width": 390, "height": 844})
    screenshot(page, "record-page-phone")


def test_fused_case_search_pages_through_possible_matches(page: Page, server: Server) -> None:
    case_id, _ = api_case(server)
    api_statement(server, case_id, S1, witness="Witness A")
    api_statement(server, case_id, {**S1, "nose": None, "lip": 6}, witness="Witness B", confidences={"lip": "unsure"})
    sign_in(page, "officer")
    page.goto(f"/cases/{case_id}/search")
    for witness in ("Witness A", "Witness B"):
        expect(page.get_by_role("checkbox", name=re.compile(witness))).to_be_checked()
    expect(page.get_by_text("their statements are fused into one ranking")).to_be_visible()
    options = page.get_by_label("Method").locator("option")
    methods = [o.get_attribute("value") for o in options.all()]
    assert {"query", "roughset"} <= set(methods)
    # Methods are named in words, with a note on how each works; the code name is for experts.
    assert not {"query", "roughset"} & set(options.all_inner_texts())
    page.get_by_label("Method").select_option("roughset")
    page.get_by_text(re.compile("^How “.*” works$")).click()
    expect(page.locator(".how-it-works")).to_contain_text("roughset")
    ranking_all = next((m for m in methods if m not in ("query", "roughset")), methods[0])
    page.get_by_label("Method").select_option(ranking_all)
    page.get_by_role("button", name="Search", exact=True).click()
    heading = page.locator("section.results").get_by_role("heading", level=2)
    expect(heading).to_contain_text("possible match")
    counted = re.search(r"^(\d+) .*\(of (\d+) listed\)", heading.inner_text())
    assert counted, heading.inner_text()
    weight, total = map(int, counted.groups())
    assert 1 <= weight <= total
    items = page.locator("ol.matches > li")
    expect(items).to_have_count(min(total, 10))
    if total > 10:
        page.get_by_role("button", name="Next 10").click()
        expect(items.first).to_have_attribute("data-rank", "11")
        page.get_by_label("Possible matches per page").select_option("20")
        expect(items).to_have_count(min(total, 20))
    expect(items.first.locator("table.match-grid").first).to_be_visible()
    # Both witnesses' answers as said, side by side in one cell; internals only behind the expert toggle.
    expect(items.first.locator("table.match-grid tr[data-attribute=lip] td").first).to_contain_text("; ")
    text = page.locator("section.results").inner_text()
    assert "llr" not in text and "{" not in text, text
    page.get_by_label("Show the method's internals (for experts)").check()
    expect(items.first.locator(".internals")).to_be_visible()
    screenshot(page, "search-fused")


def test_ties_are_said_as_ties(page: Page, server: Server) -> None:
    """Issue 19 item 5: with `query` every result tied at 0.500 and nothing said so."""
    case_id, _ = api_case(server)
    statement = api_statement(server, case_id, {"gender": "F", "face_type": 1})
    sign_in(page, "officer")
    page.goto(f"/cases/{case_id}/search?statement={statement['id']}")
    page.get_by_label("Method").select_option("query")
    page.get_by_role("button", name="Search", exact=True).click()
    results = page.locator("section.results")
    expect(results.get_by_role("heading", level=2)).to_contain_text("real weight")
    first = page.locator("ol.matches > li").first
    expect(first.locator(".score")).to_have_class(re.compile("tied"))
    expect(first.locator(".score")).to_contain_text(re.compile(r"top score, tied \d+ ways"))
    expect(results.locator(".result-summary")).to_contain_text(re.compile(r"\d+ records share the top score"))
    expect(first.locator("table.match-grid tr[data-attribute=eye_shape]")).to_contain_text("not compared")
