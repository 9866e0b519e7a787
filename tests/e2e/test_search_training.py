"""A learned method training in the background, in the browser: the search page says so (what trains, on
how many views, which model answers meanwhile) instead of a spinner that never ends, then shows the
new model's state and its possible matches once it is ready (issue 20).

Its own server (a fresh seeded database, ``search_training`` "background"): the city-sized import here
(10,000 persons, 50,000 training views over the API) would change every other browser test's rankings.
"""

from __future__ import annotations

import re
import time
from collections.abc import Iterator

import pytest
from playwright.sync_api import Page, expect

from app.evaluation import witnesses
from tests.e2e.conftest import serving
from tests.e2e.support import Server, api_case, api_statement, screenshot, sign_in
from tests.faults.deployment import CSV_COLUMNS, VIEW_COLUMNS, to_csv

PERSONS = 10_000
VIEWS_PER_PERSON = 5
METHOD = "witness_model"  # the page's preferred method, and the slower of the two learned ones to train
S1 = {"gender": "F", "age": 33, "height_cm": 162.56, "face_type": 1, "face_tone": 3, "eye_shape": 4,
      "eyebrow": 3, "lip": 2, "nose": 5, "special_mark": 1}


@pytest.fixture(scope="module")
def server() -> Iterator[Server]:
    with serving({"EYEWITNESS_SEARCH_TRAINING": "background"}) as running:
        yield running


def method_state(server: Server, name: str = METHOD) -> dict:
    status, body = server.api("GET", "/api/search/methods", token=server.token("officer"))
    assert status == 200, body
    return next(m for m in body if m["name"] == name)  # type: ignore[union-attr]


def ready(server: Server, timeout: float, name: str = METHOD) -> dict:
    deadline = time.monotonic() + timeout
    while (state := method_state(server, name))["state"] != "ready":
        assert state["status"] != "failed", state
        assert time.monotonic() < deadline, f"{name} not ready in {timeout:.0f} s: {state}"
        time.sleep(0.5)
    return state


def import_city(server: Server) -> int:
    """PERSONS simulated persons and VIEWS_PER_PERSON training views of each, as an analyst imports them."""
    token = server.token("analyst")
    population = witnesses.simulate_population(PERSONS, 2020)
    records = [{**r, "external_id": f"E2ECITY{i:06d}"} for i, r in enumerate(population.records())]
    status, body = server.api("POST", "/api/persons/import", to_csv(CSV_COLUMNS, records).decode(), token=token,
                              content_type="text/csv")
    assert status == 200 and not body["errors"], body  # type: ignore[index]
    simulated = witnesses.simulate_views(population, VIEWS_PER_PERSON, "viewed", seed=2021)
    views = [{**v, "person_external_id": f"E2ECITY{int(p):06d}", "condition": "viewed"}
             for v, p in zip(simulated.descriptions(), simulated.person, strict=True)]
    status, body = server.api("POST", "/api/views/import", to_csv(VIEW_COLUMNS, views).decode(), token=token,
                              content_type="text/csv")
    assert status == 200, body
    return body["created"]  # type: ignore[index]


def search(page: Page, button: str) -> dict:
    """Clicks the search button; the answer's JSON (what the page was given to show)."""
    with page.expect_response(lambda r: r.request.method == "POST" and r.url.endswith("/search")) as answer:
        page.get_by_role("button", name=button, exact=True).click()
    assert answer.value.status == 200, answer.value.text()
    return answer.value.json()


def test_console_shows_training_state_then_the_new_models_matches(page: Page, server: Server) -> None:
    seeded = ready(server, 120)["trained_on"]  # the seeded views' model, trained as the server started
    assert seeded > 0
    case_id, _ = api_case(server)
    api_statement(server, case_id, S1)
    sign_in(page, "officer")
    page.goto(f"/cases/{case_id}/search")
    expect(page.get_by_label("Method")).to_have_value(METHOD)
    expect(page.get_by_text(f"Trained on {seeded} training views.")).to_be_visible()

    imported = import_city(server)
    assert imported == PERSONS * VIEWS_PER_PERSON
    page.reload()  # (as a user opening the page while the import's training runs)
    training = page.get_by_role("status").filter(has_text="It is being trained")
    expect(training).to_be_visible()
    expect(training).to_contain_text(f"Searches answer meanwhile from the model trained on {seeded} views.")
    label = method_state(server)["label"]  # the method named in words (issue 19)
    expect(page.get_by_role("option", name=f"{label} (training)")).to_be_attached()
    screenshot(page, "search-training")

    # A search meanwhile answers at once; from the previous model it says so, with that model's views.
    stale = page.get_by_role("status").filter(has_text="come from the model trained on")
    answer = search(page, "Search")
    expect(page.locator("ol.matches > li").first).to_be_visible()
    if answer["model"]["current"]:  # (the training was done by then: nothing stale to say)
        expect(stale).to_have_count(0)
    else:
        assert answer["model"]["views"] == seeded, answer["model"]
        expect(stale).to_contain_text(f"model trained on {seeded} training views")

    # Once trained, the page (which polls while a method trains) shows the new model, and searches use it.
    after = ready(server, 300)
    assert after["trained_on"] >= seeded + imported, after
    expect(page.get_by_text(f"Trained on {after['trained_on']} training views.")).to_be_visible(timeout=30_000)
    expect(training).to_have_count(0)
    expect(page.get_by_role("option", name=method_state(server)["label"], exact=True)).to_be_attached()
    answer = search(page, "Search again")
    assert answer["model"]["current"] is True and answer["model"]["views"] == after["trained_on"], answer["model"]
    expect(stale).to_have_count(0)
    expect(page.locator("ol.matches > li").first).to_be_visible()
    expect(page.locator("ol.matches > li").first.get_by_role("heading")).to_contain_text(re.compile(r"\S"))
    screenshot(page, "search-trained")
