"""A sketch job from a statement, watched to the end in the browser: composite, drawing, figures, 3-D view."""

from __future__ import annotations

import re

import pytest
from playwright.sync_api import Page, expect

from tests.e2e.support import ROOT, Server, api_case, api_statement, has_endpoint, screenshot, sign_in

S1 = {"gender": "F", "age": 33, "height_cm": 162.56, "face_type": 1, "face_tone": 3, "eye_shape": 4,
      "eyebrow": 3, "lip": 2, "nose": 5, "special_mark": 1}
CONTRACT_METRICS = ("strokes", "pen_down_mm", "pen_up_mm", "ik_max_error_mm", "trace_mean_error_mm",
                    "trace_max_error_mm", "draw_time_s")


@pytest.fixture(autouse=True)
def _sketch_api(server: Server) -> None:
    if not has_endpoint(server, "post", "/api/sketches"):
        pytest.xfail("the sketch API (POST /api/sketches) is not in this build yet")


def test_sketch_from_a_statement_runs_to_done(page: Page, server: Server) -> None:
    case_id, reference = api_case(server)
    api_statement(server, case_id, S1)
    sign_in(page, "officer")
    page.goto(f"/cases/{case_id}")
    seen: list[tuple[str, float]] = []

    def watch(response) -> None:
        if re.search(r"/api/sketches/\d+$", response.url) and response.request.method == "GET":
            body = response.json()
            seen.append((body["status"], body.get("progress") or 0.0))

    page.on("response", watch)
    page.get_by_role("button", name="Draw a sketch").click()
    expect(page.get_by_role("heading", level=1)).to_contain_text("Sketch")
    # Issue 19 item 9: the case by its reference, not "case 1".
    expect(page.locator(".crumbs")).to_contain_text(reference)
    status = page.locator(".sketch-status .badge")
    expect(status).to_have_attribute("data-status", "running", timeout=60_000)
    running = status.inner_text()
    assert running.startswith("Drawing") and "running" not in running, running  # not "running starting"
    expect(status).to_have_text("Done", timeout=150_000)  # not "done done"
    screenshot(page, "sketch-done", timeout=60_000)
    page.set_viewport_size({"width": 390, "height": 844})
    screenshot(page, "sketch-done-phone", timeout=60_000)
    page.set_viewport_size({"width": 1366, "height": 900})
    screenshot(page, "sketch-done-1366", timeout=60_000)

    # The progress moved with the work: several steps on the way (not 0, then 88 %, then done), none most
    # of the way at once. (A job takes 4-10 s here; the page asks twice a second.)
    progress = [p for st, p in seen if st == "running"]
    between = sorted({p for p in progress if 0.0 < p < 1.0})
    assert len(between) >= 3, seen
    jumps = [b - a for a, b in zip([0.0, *progress], progress, strict=False)]
    assert max(jumps) <= 0.6, seen

    expect(page.get_by_role("img", name="Composite sketch built from the chosen prototypes")).to_be_visible()
    drawing = page.get_by_role("img", name="The drawing the simulated NAO arm made with its pen")
    expect(drawing).to_be_visible()
    assert page.evaluate("(img) => img.naturalWidth > 0", drawing.element_handle())
    metrics = page.locator("table.metrics").first
    for name in CONTRACT_METRICS:
        expect(metrics).to_contain_text(name.replace("_", " "))
    # The robotics figures beyond those seven are behind "Details", below the 3-D view, not 29 rows above it.
    expect(metrics.locator("tr")).to_have_count(len(CONTRACT_METRICS))
    expect(page.locator("details.more-figures")).not_to_have_attribute("open", "")
    assert page.evaluate("() => document.querySelector('iframe.scene').getBoundingClientRect().top"
                         " < document.querySelector('table.metrics').getBoundingClientRect().top")
    expect(page.get_by_text(re.compile(r"Played back \d+× faster than the arm drew"))).to_be_visible()
    scene = page.locator("iframe.scene")
    expect(scene).to_have_attribute("title", "Recorded 3-D view of the simulated NAO arm drawing the sketch "
                                             "(play button and time slider inside)")
    response = page.request.get(scene.get_attribute("src") or "")
    assert response.status == 200 and "text/html" in response.headers["content-type"]
    expect(page.get_by_role("link", name="trajectory.json")).to_be_visible()

    page.goto(f"/cases/{case_id}")
    expect(page.locator(".sketch-list li")).to_have_count(1)
    expect(page.locator(".sketch-list .badge")).to_have_text("done")


PHOTOS = ROOT / "tests" / "drawing" / "data"


def test_sketch_from_an_uploaded_photo(page: Page, server: Server) -> None:
    case_id, _ = api_case(server)
    sign_in(page, "officer")
    page.goto(f"/cases/{case_id}")
    page.get_by_label("Sketch from a photo").set_input_files(str(PHOTOS / "astronaut.jpg"))
    page.get_by_role("button", name="Start sketch").click()
    expect(page.get_by_text("Drawn from an uploaded photo.")).to_be_visible()
    expect(page.locator(".sketch-status .badge")).to_have_text("Done", timeout=150_000)
    expect(page.get_by_role("img", name="The drawing the simulated NAO arm made with its pen")).to_be_visible()
    screenshot(page, "sketch-photo-done", timeout=60_000)


def test_a_photo_without_a_face_fails_with_a_reason(page: Page, server: Server) -> None:
    case_id, _ = api_case(server)
    sign_in(page, "officer")
    page.goto(f"/cases/{case_id}")
    page.get_by_label("Sketch from a photo").set_input_files(str(PHOTOS / "rocket.jpg"))
    page.get_by_role("button", name="Start sketch").click()
    expect(page.locator(".sketch-status .badge")).to_have_text("Failed", timeout=150_000)
    reason = page.get_by_role("alert")
    expect(reason).to_contain_text("The sketch failed:")
    assert len(reason.inner_text()) > len("The sketch failed: ") + 5  # says why, not just that
