"""Taking a statement in the browser as the NAO dialogue: by mouse, by keyboard only, re-asking, resuming."""

from __future__ import annotations

import re

import pytest
from playwright.sync_api import Page, expect

from tests.e2e.support import (
    PASSWORD,
    Server,
    api_case,
    draft_when,
    robot_says,
    screenshot,
    sign_in,
    statements,
    tab_to,
    unique,
    web_storage,
)


@pytest.fixture(scope="module")
def vocabulary(server: Server) -> dict:
    status, body = server.api("GET", "/api/vocabulary", token=server.token("officer"))
    assert status == 200
    return body  # type: ignore[return-value]


def band_range(vocabulary: dict, key: str, code: int) -> dict:
    """What a picked range is stored as: the range itself (the API's `range` of the band), never a value in it."""
    bands = vocabulary["age_bands"] if key == "age" else vocabulary["height_bands"]
    return next(b for b in bands if b["code"] == code)["range"]


def interval(vocabulary: dict, key: str) -> bool:
    return next(a for a in vocabulary["attributes"] if a["key"] == key)["kind"] == "interval"


def say_for(vocabulary: dict, key: str, number: int) -> str:
    """What the officer types for numbered choice `number`: a range is typed as "range N", never a bare N."""
    return f"range {number}" if interval(vocabulary, key) else str(number)


def number_range(vocabulary: dict, key: str) -> tuple[int, int]:
    attribute = next(a for a in vocabulary["attributes"] if a["key"] == key)
    if attribute["kind"] == "interval":
        bands = vocabulary["age_bands"] if key == "age" else vocabulary["height_bands"]
        return min(b["code"] for b in bands), max(b["code"] for b in bands)
    codes = [v["code"] for v in attribute["values"]]
    if all(isinstance(c, int) for c in codes):
        return min(codes), max(codes)
    return 1, len(codes)


def choose(page: Page, number: int) -> None:
    """Clicks the numbered picture (or range) card `number`, as a witness pointing at it."""
    radio = page.get_by_role("radio", name=re.compile(rf"^(Range )?{number}: "))
    page.locator("label.choice", has=radio).click()
    expect(radio).to_be_checked()


def next_step(page: Page) -> None:
    page.locator(".step-nav").get_by_role("button", name=re.compile("^(Next|Review the answers)$")).click()


def start_dialogue(page: Page, case_id: int) -> None:
    page.goto(f"/cases/{case_id}/statement")
    expect(robot_says(page)).to_contain_text("Hello")


def through_opening_steps(page: Page) -> None:
    """Witness label, free recall and viewing condition, with the keyboard."""
    expect(page.get_by_label("Witness label")).to_be_focused()
    page.keyboard.press("Enter")
    expect(robot_says(page)).to_have_text("Tell me everything you remember about the person.")
    page.keyboard.type("Short, dark hair.")
    page.keyboard.press("Control+Enter")
    expect(page.locator("h2.question")).to_have_text("Viewing condition")
    page.keyboard.press("Space")  # the first choice (viewed) has the focus
    page.keyboard.press("Enter")


def test_statement_by_mouse(page: Page, server: Server, vocabulary: dict) -> None:
    sign_in(page, "officer")
    reference = unique("MOUSE")
    page.get_by_role("button", name="New case").click()
    page.get_by_label("Reference").fill(reference)
    page.get_by_label("Title").fill("Bag snatched at the market")
    page.get_by_role("button", name="Open case").click()
    expect(page.get_by_role("heading", level=1)).to_contain_text(reference)
    case_id = int(page.url.rstrip("/").rsplit("/", 1)[-1])

    page.get_by_role("link", name="Take a statement").click()
    expect(robot_says(page)).to_contain_text("Hello")
    page.get_by_label("Witness label").fill("Witness M")
    next_step(page)
    expect(robot_says(page)).to_have_text("Tell me everything you remember about the person.")
    page.get_by_label("What the witness said").fill("A woman in her thirties with a long face.")
    next_step(page)
    page.locator(".condition label", has_text="Viewed").click()
    page.get_by_label("Notes on how the person was seen").fill("3 m away, daylight, about 10 s")
    next_step(page)

    order = vocabulary["dialogue_order"]
    plan = {"gender": 2, "age": 4, "height_cm": 3, "face_type": 1, "face_tone": 3, "eye_shape": None,
            "eyebrow": 3, "lip": 2, "nose": 5, "special_mark": 1}
    assert set(plan) == set(order), "the test's plan must cover the vocabulary's dialogue"
    for position, key in enumerate(order, start=1):
        attribute = next(a for a in vocabulary["attributes"] if a["key"] == key)
        expect(page.locator("h2.question")).to_contain_text(attribute["label"])
        expect(robot_says(page)).to_contain_text(f"Question {position} of {len(order)}. {attribute['question']}")
        if key == "face_type":
            expect(page.locator("label.choice img")).to_have_count(len(attribute["values"]))
            screenshot(page, "dialogue-face-type-desktop")
        if key == "special_mark":
            screenshot(page, "dialogue-special-mark-desktop")
        if plan[key] is None:
            page.locator(".confidence label", has_text="Don't know").click()
        else:
            choose(page, plan[key])
        if key == "face_tone":
            page.locator(".confidence label", has_text="Not sure").click()
        next_step(page)

    expect(page.locator("h2.question")).to_have_text("Review the statement")
    review = page.locator("table.review")
    expect(review.locator("tr[data-attribute=eye_shape]")).to_contain_text("don't know")
    expect(review.locator("tr[data-attribute=face_tone]")).to_contain_text("not sure")
    expect(review.locator("tr[data-attribute=age]")).to_contain_text("31-35 years (range 4)")
    expect(review.locator("tr[data-attribute=face_type] img")).to_be_visible()
    expect(page.get_by_role("img", name="Composite face built from the answers above")).to_be_visible()
    screenshot(page, "dialogue-review-desktop")

    # Change one answer from the review page and come straight back.
    review.get_by_role("button", name="Change lips").click()
    choose(page, 4)
    page.get_by_role("button", name="Back to the review").click()
    expect(review.locator("tr[data-attribute=lip]")).to_contain_text("4: Wide")

    page.get_by_label("I have read these answers back to the witness").check()
    page.get_by_role("button", name="Submit the statement").click()
    expect(page.get_by_role("heading", name="Statement submitted")).to_be_visible()

    stored = [s for s in statements(server, case_id) if s["witness"] == "Witness M"]
    assert len(stored) == 1
    s = stored[0]
    assert s["viewing_condition"] == "viewed"
    assert s["condition_notes"] == "3 m away, daylight, about 10 s"
    assert s["free_recall"] == "A woman in her thirties with a long face."
    d = s["description"]
    assert d["gender"] == "F"
    # A picked range is on file as that range, as the witness said it.
    assert d["age"] == band_range(vocabulary, "age", 4) == {"from": 31, "to": 35}
    assert d["height_cm"] == band_range(vocabulary, "height_cm", 3)
    assert (d["face_type"], d["face_tone"], d["eyebrow"], d["lip"], d["nose"], d["special_mark"]) == (1, 3, 3, 4, 5, 1)
    assert d.get("eye_shape") is None
    assert s["confidences"]["face_tone"] == "unsure"
    assert s["confidences"]["eye_shape"] == "unknown"
    assert s["confidences"]["gender"] == "sure"
    # Submitting ended the draft, and nothing about the witness stayed in the browser.
    status, draft = server.api("GET", f"/api/cases/{case_id}/draft", token=server.token("officer"))
    assert status == 200 and draft is None
    assert web_storage(page) == {"local": {}, "session": {}}

    # The next witness of the same case gives a separate statement, with the next free label.
    page.get_by_role("button", name="Take another witness's statement").click()
    expect(page.get_by_label("Witness label")).to_have_value("Witness A")
    expect(page.locator("h2.question")).to_have_text("Who is giving this statement?")


def test_statement_by_keyboard_only(page: Page, server: Server, vocabulary: dict) -> None:
    case_id, reference = api_case(server)
    page.goto("/")
    expect(page.get_by_label("Username")).to_be_focused()
    page.keyboard.type("officer")
    page.keyboard.press("Tab")
    page.keyboard.type(PASSWORD)
    page.keyboard.press("Enter")
    expect(page.get_by_role("heading", name="Cases")).to_be_visible()
    tab_to(page, reference)
    page.keyboard.press("Enter")
    expect(page.get_by_role("heading", level=1)).to_contain_text(reference)
    tab_to(page, "Take a statement")
    page.keyboard.press("Enter")
    expect(robot_says(page)).to_contain_text("Hello")
    expect(page.get_by_label("Witness label")).to_be_focused()
    through_opening_steps(page)

    order = vocabulary["dialogue_order"]
    for key in order:
        attribute = next(a for a in vocabulary["attributes"] if a["key"] == key)
        expect(page.locator("h2.question")).to_contain_text(attribute["label"])
        number_field = page.get_by_label(re.compile("said by the witness$"))
        expect(number_field).to_be_focused()
        if key == order[0]:
            # The focus is visible (a 3 px outline), not just present.
            assert page.evaluate("() => getComputedStyle(document.activeElement).outlineStyle") != "none"
        if key == "face_tone":
            # Not sure: Tab to the confidence choices, arrow to "Not sure", then say the number.
            tab_to(page, re.compile("^Sure$"))
            page.keyboard.press("ArrowRight")
            page.keyboard.type("4")
            expect(number_field).to_be_focused()
            page.keyboard.press("Enter")
        elif key == "eye_shape":
            tab_to(page, re.compile("^Sure$"))
            page.keyboard.press("ArrowRight")
            page.keyboard.press("ArrowRight")
            expect(page.get_by_role("radio", name="Don't know")).to_be_checked()
            page.keyboard.press("Enter")
        else:
            low, _ = number_range(vocabulary, key)
            page.keyboard.type(say_for(vocabulary, key, low + 1))
            page.keyboard.press("Enter")

    expect(page.locator("h2.question")).to_have_text("Review the statement")
    # The focus is on the review's heading, not on Submit; submitting takes the read-back box, by keyboard too.
    expect(page.locator("h2.question")).to_be_focused()
    tab_to(page, "I have read these answers back")
    page.keyboard.press("Space")
    tab_to(page, "Submit the statement")
    page.keyboard.press("Enter")
    expect(page.get_by_role("heading", name="Statement submitted")).to_be_visible()

    [s] = statements(server, case_id)
    d, c = s["description"], s["confidences"]
    assert s["viewing_condition"] == "viewed" and s["free_recall"] == "Short, dark hair."
    assert d["face_tone"] == 4 and c["face_tone"] == "unsure"
    assert d.get("eye_shape") is None and c["eye_shape"] == "unknown"
    genders = next(a for a in vocabulary["attributes"] if a["key"] == "gender")["values"]
    assert d["gender"] == genders[1]["code"]  # number 2 = the second value (Table 3.3.10's [1-2])
    assert d["age"] == band_range(vocabulary, "age", number_range(vocabulary, "age")[0] + 1)
    assert d["face_type"] == 2 and d["special_mark"] == 2
    assert all(c[k] == "sure" for k in order if k not in ("face_tone", "eye_shape"))


def test_out_of_range_number_is_asked_again(page: Page, server: Server, vocabulary: dict) -> None:
    case_id, _ = api_case(server)
    sign_in(page, "officer")
    start_dialogue(page, case_id)
    through_opening_steps(page)
    order = vocabulary["dialogue_order"]
    for key in order[: order.index("face_type")]:
        low, _ = number_range(vocabulary, key)
        page.keyboard.type(say_for(vocabulary, key, low + 1))
        page.keyboard.press("Enter")
    face = next(a for a in vocabulary["attributes"] if a["key"] == "face_type")
    low, high = number_range(vocabulary, "face_type")
    expect(page.locator("h2.question")).to_contain_text(face["label"])

    page.keyboard.type(str(high + 6))
    page.keyboard.press("Enter")
    expect(robot_says(page)).to_have_text(f"I heard {high + 6}; please say a number from {low} to {high}.")
    expect(page.locator("h2.question")).to_contain_text(face["label"])
    screenshot(page, "dialogue-reasked")
    page.keyboard.type("0")
    page.keyboard.press("Enter")
    expect(robot_says(page)).to_have_text(f"I heard 0; please say a number from {low} to {high}.")
    page.keyboard.type("abc")
    page.keyboard.press("Enter")
    expect(robot_says(page)).to_have_text(f"I heard “abc”; please say a number from {low} to {high}.")
    expect(page.locator("h2.question")).to_contain_text(face["label"])

    page.keyboard.type("3")
    page.keyboard.press("Enter")
    following = next(a for a in vocabulary["attributes"] if a["key"] == order[order.index("face_type") + 1])
    expect(page.locator("h2.question")).to_contain_text(following["label"])
    expect(page.get_by_role("status").filter(has_text="Saved")).to_be_visible()
    status, draft = server.api("GET", f"/api/cases/{case_id}/draft", token=server.token("officer"))
    assert status == 200
    answer = draft["data"]["answers"]["face_type"]  # type: ignore[index]
    assert answer["value"] == 3 and answer["reasked"] == 3


def test_reload_resumes_the_dialogue_from_the_server_draft(page: Page, server: Server, vocabulary: dict) -> None:
    case_id, _ = api_case(server)
    sign_in(page, "officer")
    start_dialogue(page, case_id)
    through_opening_steps(page)
    order = vocabulary["dialogue_order"]
    for key in order[:3]:
        low, _ = number_range(vocabulary, key)
        page.keyboard.type(say_for(vocabulary, key, low + 1))
        page.keyboard.press("Enter")
    current = next(a for a in vocabulary["attributes"] if a["key"] == order[3])
    expect(page.locator("h2.question")).to_contain_text(current["label"])
    expect(page.get_by_role("status").filter(has_text="Saved")).to_be_visible()

    page.reload()
    expect(page.get_by_text("Resumed the statement in progress")).to_be_visible()
    expect(page.locator("h2.question")).to_contain_text(current["label"])
    page.get_by_role("button", name="Back").click()
    previous = order[2]
    low, _ = number_range(vocabulary, previous)
    expect(page.get_by_role("radio", name=re.compile(rf"^(Range )?{low + 1}: "))).to_be_checked()
    # The notice is said once, on the step the dialogue resumed at; moving on dismisses it.
    expect(page.get_by_text("Resumed the statement in progress")).to_have_count(0)
    assert web_storage(page) == {"local": {}, "session": {}}

    # Starting over throws the draft away on the server too.
    page.reload()
    expect(page.get_by_text("Resumed the statement in progress")).to_be_visible()
    page.get_by_role("button", name="Discard it and start over").click()
    expect(page.get_by_label("Witness label")).to_be_visible()
    status, draft = server.api("GET", f"/api/cases/{case_id}/draft", token=server.token("officer"))
    assert status == 200 and draft is None


def to_age(page: Page, case_id: int) -> None:
    start_dialogue(page, case_id)
    through_opening_steps(page)
    page.keyboard.type("1")  # gender
    page.keyboard.press("Enter")
    question_is_age = page.locator("h2.question")
    expect(question_is_age).to_contain_text("Age")


def draft_answer(server: Server, case_id: int, key: str) -> dict | None:
    status, draft = server.api("GET", f"/api/cases/{case_id}/draft", token=server.token("officer"))
    assert status == 200
    return ((draft or {}).get("data") or {}).get("answers", {}).get(key)  # type: ignore[union-attr]


def test_an_age_typed_is_an_age_and_a_range_is_picked_as_a_range(page: Page, server: Server, vocabulary: dict) -> None:
    """Issue 19 item 2: "17" once recorded range 17 (96-100 years) without a word; now it is asked back."""
    case_id, _ = api_case(server)
    sign_in(page, "officer")
    to_age(page, case_id)
    field = page.get_by_label("Age said by the witness")
    expect(field).to_be_focused()
    expect(robot_says(page)).to_contain_text("the age in years")
    expect(robot_says(page)).to_contain_text("“range” and the number of the range")

    # A number that is both an age and a range number: asked back, nothing recorded, Enter chooses nothing.
    page.keyboard.type("17")
    page.keyboard.press("Enter")
    expect(robot_says(page)).to_have_text("I heard 17. Is that an age of 17 years, or range 17 (96-100 years)?")
    asking = page.get_by_role("group", name=re.compile("Which did the witness mean"))
    expect(asking.get_by_role("button")).to_have_text(["An age of 17 years", "Range 17: 96-100 years"])
    page.keyboard.press("Enter")
    expect(page.locator("h2.question")).to_contain_text("Age")
    assert draft_answer(server, case_id, "age") is None
    screenshot(page, "dialogue-age-asked-back-desktop")
    asking.get_by_role("button", name="An age of 17 years").click()
    expect(page.locator("h2.question")).to_contain_text("Height")
    assert draft_when(server, case_id, lambda d: "age" in d["answers"])["answers"]["age"]["value"] == 17

    # A small number is no height: offered back as the range it may be; "range 3" is a range at once.
    page.keyboard.type("5")
    page.keyboard.press("Enter")
    expect(robot_says(page)).to_contain_text(
        "I heard 5, which is not a height in centimetres from 120 to 230. Did you mean range 5")
    expect(page.locator("h2.question")).to_contain_text("Height")
    page.keyboard.type("range 3")
    page.keyboard.press("Enter")
    expect(page.locator("h2.question")).to_contain_text("Face type")

    # Back to the age: an exact age above the range numbers and the witness's own range are taken as said.
    page.get_by_role("button", name="Back").click()
    page.get_by_role("button", name="Back").click()
    expect(page.locator("h2.question")).to_contain_text("Age")
    expect(page.locator(".recorded")).to_have_text("Recorded: 17 years (exact)")
    page.keyboard.type("30-40")
    page.keyboard.press("Enter")
    expect(page.locator("h2.question")).to_contain_text("Height")
    page.get_by_role("button", name="Back").click()
    expect(page.locator(".recorded")).to_have_text("Recorded: 30-40 years (a range)")
    page.keyboard.type("range 4")
    page.keyboard.press("Enter")
    expect(page.locator("h2.question")).to_contain_text("Height")
    page.keyboard.type("178")
    page.keyboard.press("Enter")
    expect(page.locator("h2.question")).to_contain_text("Face type")
    data = draft_when(server, case_id, lambda d: d["answers"].get("height_cm", {}).get("value") == 178)
    assert data["answers"]["age"]["value"] == {"from": 31, "to": 35}

    # The statement round-trips through the API exactly as said.
    for _ in vocabulary["dialogue_order"][3:]:
        page.locator(".confidence label", has_text="Don't know").click()
        next_step(page)
    expect(page.locator("h2.question")).to_have_text("Review the statement")
    review = page.locator("table.review")
    expect(review.locator("tr[data-attribute=age]")).to_contain_text("31-35 years (range 4)")
    expect(review.locator("tr[data-attribute=height_cm]")).to_contain_text("178 cm (exact)")
    page.get_by_label("I have read these answers back to the witness").check()
    page.get_by_role("button", name="Submit the statement").click()
    expect(page.get_by_role("heading", name="Statement submitted")).to_be_visible()
    [s] = statements(server, case_id)
    assert s["description"]["age"] == {"from": 31, "to": 35}
    assert s["description"]["height_cm"] == 178


def test_enter_twice_on_the_last_question_does_not_submit(page: Page, server: Server, vocabulary: dict) -> None:
    """Issue 19 item 6: the review put the focus on Submit, so Enter, Enter stored an immutable statement."""
    case_id, _ = api_case(server)
    sign_in(page, "officer")
    start_dialogue(page, case_id)
    through_opening_steps(page)
    order = vocabulary["dialogue_order"]
    for key in order:
        low, _ = number_range(vocabulary, key)
        page.keyboard.type(say_for(vocabulary, key, low + 1))
        page.keyboard.press("Enter")
    expect(page.locator("h2.question")).to_have_text("Review the statement")
    page.keyboard.press("Enter")
    page.keyboard.press("Enter")
    submit = page.get_by_role("button", name="Submit the statement")
    expect(submit).to_be_disabled()
    expect(page.get_by_role("heading", name="Statement submitted")).to_have_count(0)
    assert statements(server, case_id) == []
    box = page.get_by_label("I have read these answers back to the witness")
    box.focus()
    page.keyboard.press("Enter")  # Enter on the box neither ticks it nor submits
    expect(box).not_to_be_checked()
    page.keyboard.press("Space")
    expect(submit).to_be_enabled()
    submit.click()
    expect(page.get_by_role("heading", name="Statement submitted")).to_be_visible()
    assert len(statements(server, case_id)) == 1


def test_digits_typed_after_a_click_on_blank_space_still_answer(page: Page, server: Server, vocabulary: dict) -> None:
    """Issue 19 item 10: a click on blank space took the focus away and typed digits did nothing, silently."""
    case_id, _ = api_case(server)
    sign_in(page, "officer")
    start_dialogue(page, case_id)
    through_opening_steps(page)
    expect(page.locator("h2.question")).to_contain_text("Gender")
    box = page.locator("main").bounding_box()
    assert box is not None
    page.mouse.click(box["x"] + box["width"] - 8, box["y"] + box["height"] - 8)  # blank space of <main>
    expect(page.get_by_label("Number said by the witness")).not_to_be_focused()
    page.keyboard.type("2")
    expect(page.get_by_label("Number said by the witness")).to_be_focused()
    expect(page.get_by_label("Number said by the witness")).to_have_value("2")
    page.keyboard.press("Enter")
    expect(page.locator("h2.question")).to_contain_text("Age")
    assert draft_when(server, case_id, lambda d: "gender" in d["answers"])["answers"]["gender"]["number"] == 2


def test_pictures_read_as_skin_and_choices_in_a_witness_s_words(page: Page, server: Server, vocabulary: dict) -> None:
    """Issue 19 item 7: hatched tones (a net on a dark face), tiny pale eyes, "Monroe", "quadrant 2"."""
    case_id, _ = api_case(server)
    sign_in(page, "officer")
    page.set_viewport_size({"width": 1366, "height": 900})
    start_dialogue(page, case_id)
    through_opening_steps(page)
    for key in vocabulary["dialogue_order"]:
        attribute = next(a for a in vocabulary["attributes"] if a["key"] == key)
        expect(page.locator("h2.question")).to_contain_text(attribute["label"])
        step = page.locator(".step")
        if key == "age":
            expect(step).not_to_contain_text("Table")
            screenshot(page, "dialogue-age-1366")
        if key == "face_tone":
            # Skin swatches: each tone's picture is a face filled with a skin colour, darker tone by tone.
            fills = []
            for img in page.locator("label.choice img").all():
                svg = page.request.get(img.get_attribute("src") or "").text()
                found = re.search(r'<g id="face_tone" fill="(#[0-9a-f]{6})"', svg)
                assert found, svg[:400]
                fills.append(sum(int(found.group(1)[i:i + 2], 16) for i in (1, 3, 5)))
            assert fills == sorted(fills, reverse=True) and len(fills) == 6, fills
            screenshot(page, "dialogue-face-tone-1366")
            page.set_viewport_size({"width": 390, "height": 844})
            screenshot(page, "dialogue-face-tone-phone")
            page.set_viewport_size({"width": 1366, "height": 900})
        if key == "eye_shape":
            box = page.locator("label.choice img").first.bounding_box()
            assert box and box["width"] >= 110 and box["height"] < box["width"], box  # a wide close-up, not a stamp
            screenshot(page, "dialogue-eyes-1366")
        if key == "nose":
            text = step.inner_text()
            assert "Monroe" not in text and "Sean Penn" not in text, text
            expect(page.get_by_role("radio", name="2: Small, with a turned-up tip")).to_have_count(1)
        if key == "special_mark":
            text = step.inner_text()
            assert "quadrant" not in text.lower(), text
            expect(page.get_by_role("radio", name=re.compile("^6: Cut, upper right"))).to_have_count(1)
            screenshot(page, "dialogue-special-mark-1366")
            page.set_viewport_size({"width": 390, "height": 844})
            screenshot(page, "dialogue-special-mark-phone")
            page.set_viewport_size({"width": 1366, "height": 900})
        low, _ = number_range(vocabulary, key)
        page.keyboard.type(say_for(vocabulary, key, low + 1))
        page.keyboard.press("Enter")
    expect(page.locator("h2.question")).to_have_text("Review the statement")
    composite = page.get_by_role("img", name="Composite face built from the answers above")
    expect(composite).to_be_visible()
    screenshot(page, "dialogue-review-1366")
    page.set_viewport_size({"width": 390, "height": 844})
    screenshot(page, "dialogue-review-phone")
    # The review's Change buttons stay on a phone's screen (they were cut off at 390 px).
    for button in page.locator("table.review").get_by_role("button", name=re.compile("^Change")).all():
        b = button.bounding_box()
        assert b and b["x"] >= 0 and b["x"] + b["width"] <= 390, b
    assert page.evaluate("() => document.documentElement.scrollWidth") <= 390
