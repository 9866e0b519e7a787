"""The robot's voice and ears: the question is spoken, a heard number answers (or is asked again), mute works.

Headless Chromium has no microphone or voices, so the page gets stand-ins for SpeechRecognition and
speechSynthesis (an init script: they record what was said and hand over the test's "heard" phrases).
"""

from __future__ import annotations

import pytest
from playwright.sync_api import Page, expect

from tests.e2e.support import Server, api_case, draft_when, robot_says, sign_in

FAKE_SPEECH = """
window.__spoken = [];
window.__heard = [];
const synth = {
  speaking: false,
  cancel() {},
  speak(utterance) { window.__spoken.push(utterance.text); },
  getVoices() { return []; },
};
Object.defineProperty(window, 'speechSynthesis', { value: synth, configurable: true });
window.SpeechSynthesisUtterance = class { constructor(text) { this.text = text; } };
class FakeRecognition {
  start() {
    const said = window.__heard.shift();
    setTimeout(() => {
      if (said === undefined) { this.onerror && this.onerror({ error: 'no-speech' }); }
      else { this.onresult({ results: [[{ transcript: said, confidence: 0.9 }]] }); }
      this.onend && this.onend();
    }, 30);
  }
  abort() { this.onerror && this.onerror({ error: 'aborted' }); this.onend && this.onend(); }
}
window.SpeechRecognition = FakeRecognition;
window.webkitSpeechRecognition = FakeRecognition;
"""

NO_RECOGNITION = "delete window.SpeechRecognition; delete window.webkitSpeechRecognition;"


@pytest.fixture(scope="module")
def vocabulary(server: Server) -> dict:
    return server.api("GET", "/api/vocabulary", token=server.token("officer"))[1]  # type: ignore[return-value]


def to_attribute(page: Page, vocabulary: dict, key: str) -> dict:
    """Opens a new statement and answers, by keyboard, everything asked before `key`."""
    expect(page.get_by_label("Witness label")).to_be_focused()
    page.keyboard.press("Enter")
    page.keyboard.press("Control+Enter")
    expect(page.locator("h2.question")).to_have_text("Viewing condition")
    page.keyboard.press("Space")
    page.keyboard.press("Enter")
    order = vocabulary["dialogue_order"]
    for earlier in order[: order.index(key)]:
        attribute = next(a for a in vocabulary["attributes"] if a["key"] == earlier)
        expect(page.locator("h2.question")).to_contain_text(attribute["label"])
        page.keyboard.type("range 1" if attribute["kind"] == "interval" else "1")  # a bare 1 is no age
        page.keyboard.press("Enter")
    attribute = next(a for a in vocabulary["attributes"] if a["key"] == key)
    expect(page.locator("h2.question")).to_contain_text(attribute["label"])
    return attribute


def hear(page: Page, phrase: str) -> None:
    page.evaluate("(p) => window.__heard.push(p)", phrase)
    page.get_by_role("button", name="Listen for the number").click()


def spoken(page: Page) -> list[str]:
    return page.evaluate("() => window.__spoken")


def test_spoken_number_answers_and_out_of_range_is_asked_again(page: Page, server: Server, vocabulary: dict) -> None:
    page.context.add_init_script(FAKE_SPEECH)
    case_id, _ = api_case(server)
    sign_in(page, "officer")
    page.goto(f"/cases/{case_id}/statement")
    face = to_attribute(page, vocabulary, "face_type")
    expect(robot_says(page)).to_contain_text(face["question"])
    assert any(face["question"] in line for line in spoken(page)), spoken(page)
    codes = [v["code"] for v in face["values"]]

    hear(page, "fourteen")
    expect(robot_says(page)).to_have_text(f"I heard 14; please say a number from {min(codes)} to {max(codes)}.")
    assert spoken(page)[-1] == robot_says(page).inner_text()
    hear(page, "banana")
    expect(robot_says(page)).to_contain_text("I heard “banana”")

    hear(page, "number three")
    following = vocabulary["dialogue_order"][vocabulary["dialogue_order"].index("face_type") + 1]
    label = next(a for a in vocabulary["attributes"] if a["key"] == following)["label"]
    expect(page.locator("h2.question")).to_contain_text(label)
    page.get_by_role("button", name="Back").click()
    expect(page.get_by_role("radio", name="3: " + next(v["label"] for v in face["values"] if v["code"] == 3))).to_be_checked()
    page.keyboard.press("Enter")

    hear(page, "I don't know")
    expect(page.locator("h2.question")).not_to_contain_text(label)
    data = draft_when(server, case_id, lambda d: following in d.get("answers", {}))
    assert data["answers"][following]["confidence"] == "unknown"

    # Muted, the robot stops talking; the question is still on screen.
    mute = page.get_by_role("button", name="Voice on")
    mute.click()
    expect(page.get_by_role("button", name="Voice off")).to_have_attribute("aria-pressed", "true")
    before = len(spoken(page))
    page.keyboard.type("1")
    page.get_by_label("Number said by the witness").press("Enter")
    expect(robot_says(page)).to_contain_text("Question")
    page.wait_for_timeout(200)
    assert len(spoken(page)) == before
    assert page.evaluate("() => ({...localStorage, ...sessionStorage})") == {}  # the switch lives in memory


def test_without_speech_recognition_the_dialogue_says_so(page: Page, server: Server, vocabulary: dict) -> None:
    page.context.add_init_script(NO_RECOGNITION)
    case_id, _ = api_case(server)
    sign_in(page, "officer")
    page.goto(f"/cases/{case_id}/statement")
    to_attribute(page, vocabulary, "gender")
    expect(page.get_by_role("button", name="Listen for the number")).to_be_disabled()
    expect(page.get_by_text("Speech recognition is not available in this browser.")).to_be_visible()
    page.keyboard.type("2")
    page.keyboard.press("Enter")
    age = next(a for a in vocabulary["attributes"] if a["key"] == "age")
    expect(page.locator("h2.question")).to_contain_text(age["label"])


def test_a_spoken_age_is_years_and_a_spoken_range_says_range(page: Page, server: Server, vocabulary: dict) -> None:
    """Issue 19 item 2 by voice: "seventeen" is asked back, "range four" is range 4, "thirty three" is 33."""
    page.context.add_init_script(FAKE_SPEECH)
    case_id, _ = api_case(server)
    sign_in(page, "officer")
    page.goto(f"/cases/{case_id}/statement")
    to_attribute(page, vocabulary, "age")
    expect(robot_says(page)).to_contain_text("“range” and the number of the range")
    hear(page, "seventeen")
    expect(robot_says(page)).to_have_text("I heard 17. Is that an age of 17 years, or range 17 (96-100 years)?")
    assert spoken(page)[-1] == robot_says(page).inner_text()
    hear(page, "range four")
    height = next(a for a in vocabulary["attributes"] if a["key"] == "height_cm")
    expect(page.locator("h2.question")).to_contain_text(height["label"])
    data = draft_when(server, case_id, lambda d: "age" in d.get("answers", {}))
    assert data["answers"]["age"]["value"] == {"from": 31, "to": 35} and data["answers"]["age"]["reasked"] == 1
    page.get_by_role("button", name="Back").click()
    hear(page, "33")
    expect(page.locator("h2.question")).to_contain_text(height["label"])
    data = draft_when(server, case_id, lambda d: d["answers"]["age"]["value"] == 33)
    assert data["answers"]["age"]["exact"] is True
