"""Search by photo from a case, in Chromium: record photos of ORL persons enrolled, a probe with half the
face hidden, the right person among the possible matches, its record opened."""

from __future__ import annotations

import json
import urllib.request
import uuid

import cv2
import numpy as np
from playwright.sync_api import Page, expect

from app.faces.dataset import default_dataset
from app.faces.degrade import degrade
from tests.e2e.support import Server, api_case, screenshot, sign_in, unique

PERSONS = (3, 7, 12, 21, 33)


def _png(image: np.ndarray) -> bytes:
    ok, buffer = cv2.imencode(".png", image)
    assert ok
    return buffer.tobytes()


def _orl(person: int, number: int) -> np.ndarray:
    image = cv2.imread(str(default_dataset() / f"s{person}" / f"{number}.pgm"), cv2.IMREAD_GRAYSCALE)
    assert image is not None
    return image


def _upload_photo(server: Server, person_id: int, data: bytes, token: str) -> dict:
    boundary = uuid.uuid4().hex
    body = (f"--{boundary}\r\nContent-Disposition: form-data; name=\"photo\"; filename=\"face.png\"\r\n"
            f"Content-Type: image/png\r\n\r\n").encode() + data + f"\r\n--{boundary}--\r\n".encode()
    request = urllib.request.Request(server.url + f"/api/persons/{person_id}/photos", data=body, method="POST",
                                     headers={"Authorization": f"Bearer {token}",
                                              "Content-Type": f"multipart/form-data; boundary={boundary}"})
    with urllib.request.urlopen(request, timeout=60) as response:
        assert response.status == 201
        return json.loads(response.read())


def test_search_by_photo_finds_the_person_from_half_a_face(page: Page, server: Server) -> None:
    token = server.token("analyst")
    names = {}
    for person in PERSONS:
        external_id = unique(f"orl{person}")
        status, record = server.api("POST", "/api/persons", {"external_id": external_id, "gender": "M", "age": 30,
                                                           "height_cm": 175}, token=token)
        assert status == 201, record
        enrolled = _upload_photo(server, record["id"], _png(_orl(person, 1)), token)  # type: ignore[index]
        assert enrolled["face"] is not None, enrolled
        names[person] = external_id
    case_id, _ = api_case(server)
    target = 12
    probe = degrade(_orl(target, 6), "right_hidden")

    sign_in(page, "officer")
    page.goto(f"/cases/{case_id}")
    page.get_by_role("link", name="Search by photo").click()
    expect(page.get_by_role("heading", name="Search by photo")).to_be_visible()
    page.locator("input[type=file][name=photo]").set_input_files(
        {"name": "probe.png", "mimeType": "image/png", "buffer": _png(probe)})
    page.get_by_role("button", name="Search possible matches").click()

    results = page.get_by_test_id("face-result")
    expect(results.first).to_be_visible(timeout=60_000)
    expect(page.locator("svg[aria-label='Faces found'] rect")).to_have_count(1)  # the face found, drawn
    expect(page.get_by_text("right hidden")).to_be_visible()
    ranked = [results.nth(i).locator("h3").inner_text() for i in range(results.count())]
    assert any(names[target] in text for text in ranked[:3]), ranked
    mine = results.filter(has_text=names[target]).first
    expect(mine.get_by_role("img", name=f"Record photo of {names[target]}")).to_be_visible()
    expect(mine.get_by_role("img", name="Probe")).to_be_visible()
    expect(mine.locator("tr", has_text="Right half")).to_contain_text("hidden on the probe")
    expect(mine.locator("tr", has_text="Left half").locator("meter")).to_have_count(1)
    screenshot(page, "faces-search-results")

    mine.get_by_role("button", name="Open the record").click()
    record = page.get_by_role("complementary", name="Record")
    expect(record.get_by_role("heading")).to_contain_text(names[target])
    loaded = record.get_by_role("img", name=f"Photo ")
    expect(loaded.first).to_be_visible()
    assert page.evaluate("(img) => img.naturalWidth", loaded.first.element_handle()) == 92  # the ORL photo itself
