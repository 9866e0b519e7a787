"""The liveness check in Chromium, end to end: the fake camera plays a .y4m made from the real head-turn video,
the page asks for each action, records with MediaRecorder, uploads, and shows the server's decision.

A recorded video cannot follow a random challenge, so this test's own server runs in the test environment
with the deterministic challenge (EYEWITNESS_LIVENESS_TEST_ACTIONS), and the .y4m is assembled in that
order, on the page's schedule (LivenessPage.tsx: a 3 s countdown, a 1 s lead, a 3 s slot per action).
Chromium's fake camera starts its file when the page opens the camera."""

from __future__ import annotations

import tempfile
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest
from playwright.sync_api import expect

from tests.e2e.conftest import _new_page, serving
from tests.e2e.support import CHROMIUM, CHROMIUM_ARGS, DESKTOP, axe_violations, screenshot, sign_in
from tests.liveness import material

pytestmark = pytest.mark.skipif(not material.AVAILABLE, reason="shared/datasets/video not found")

COUNTDOWN_S, LEAD_S, SLOT_S = 3.0, 1.0, 3.0  # as LivenessPage.tsx
# the person starts each action this long after its prompt (the segments last 1.4-1.7 s of the 3 s slot;
# the slack absorbs a late start of the page's timers on a loaded machine)
ACTION_DELAY_S = 0.8
TOTAL_S = 24.0  # longer than countdown + recording, so the file does not loop into the recording


def write_y4m(path: Path, frames: list[np.ndarray], fps: int) -> None:
    """YUV4MPEG2, 4:2:0: the format Chromium's --use-file-for-fake-video-capture reads."""
    import cv2

    h, w = frames[0].shape[:2]
    with path.open("wb") as out:
        out.write(f"YUV4MPEG2 W{w} H{h} F{fps}:1 Ip A1:1 C420jpeg\n".encode())
        for frame in frames:
            out.write(b"FRAME\n")
            out.write(cv2.cvtColor(frame, cv2.COLOR_BGR2YUV_I420).tobytes())


def scheduled_frames(actions: tuple[str, ...]) -> tuple[list[np.ndarray], int]:
    """The real frames on the page's schedule: neutral (the lead segment played back and forth) until each
    action's slot, the action's real segment, neutral again."""
    src = material.evaluation._source(material.TURNS)
    seg = material.evaluation.SEGMENTS[material.TURNS]
    fps = int(round(src.fps))
    a, b = seg["lead"][0]
    swing = list(range(a, b)) + list(range(b - 2, a, -1))
    neutral_i = 0

    def neutral(n: int) -> list[np.ndarray]:
        nonlocal neutral_i
        out = [src.frames[swing[(neutral_i + k) % len(swing)]] for k in range(n)]
        neutral_i += n
        return out

    frames: list[np.ndarray] = []
    for k, action in enumerate(actions):
        start = int(round((COUNTDOWN_S + LEAD_S + k * SLOT_S + ACTION_DELAY_S) * fps))
        frames += neutral(start - len(frames))
        a, b = seg[action][0]
        frames += src.frames[a:b]
    frames += neutral(int(TOTAL_S * fps) - len(frames))
    return frames, fps


@pytest.fixture(scope="module")
def liveness_server() -> Iterator:
    with serving({"EYEWITNESS_ENVIRONMENT": "test",
                         "EYEWITNESS_LIVENESS_TEST_ACTIONS": ",".join(material.ORDER)}) as handle:
        yield handle


@pytest.fixture(scope="module")
def camera_browser(browser) -> Iterator:
    """A browser of its own (launched by the session's Playwright): its fake camera plays the assembled real
    video."""
    frames, fps = scheduled_frames(material.ORDER)
    y4m = Path(tempfile.mkdtemp(prefix="eyewitness-y4m-")) / "answer.y4m"
    write_y4m(y4m, frames, fps)
    args = [*CHROMIUM_ARGS, "--use-fake-device-for-media-stream", f"--use-file-for-fake-video-capture={y4m}",
            "--use-fake-ui-for-media-stream"]
    camera = browser.browser_type.launch(executable_path=CHROMIUM, args=args)
    yield camera
    camera.close()
    y4m.unlink(missing_ok=True)


def test_a_live_check_runs_end_to_end_from_the_console(camera_browser, liveness_server, axe_source) -> None:
    context, page = _new_page(camera_browser, liveness_server, DESKTOP)
    context.grant_permissions(["camera"])
    try:
        sign_in(page, "officer")
        page.get_by_role("link", name="Liveness check").click()
        expect(page.get_by_role("heading", name="Liveness check")).to_be_visible()
        page.get_by_role("button", name="Start the check").click()
        # each action's picture and prompt appears in the issued order
        for action in material.ORDER:
            expect(page.locator(f".liveness-action[data-action='{action}']")).to_be_visible(timeout=12_000)
        expect(page.get_by_text("Face found.")).to_be_visible(timeout=5_000)
        verdict = page.get_by_test_id("liveness-verdict")
        expect(verdict).to_be_visible(timeout=90_000)
        screenshot(page, "liveness-verdict")
        assert not axe_violations(page, axe_source)
        text = page.locator(".verdict").inner_text()
        assert verdict.inner_text() == "Check passed: a live person answered", text
        assert "Same face throughout: yes" in text
        assert page.locator(".verdict tbody tr").count() == len(material.ORDER)
        assert not page.broken, page.broken  # type: ignore[attr-defined]
    finally:
        context.close()


def test_a_refused_camera_says_so_and_offers_the_check_later(browser, server, axe_source) -> None:
    context, page = _new_page(browser, server, DESKTOP)
    # Chromium without a fake device or permission: getUserMedia is refused as a person refusing it would
    page.add_init_script("""
        navigator.mediaDevices.getUserMedia = () => Promise.reject(new DOMException('Permission denied', 'NotAllowedError'));
    """)
    try:
        sign_in(page, "officer")
        page.goto("/liveness")
        page.get_by_role("button", name="Start the check").click()
        alert = page.get_by_role("alert")
        expect(alert).to_contain_text("The camera was refused")
        expect(page.get_by_role("button", name="Try again")).to_be_visible()
        screenshot(page, "liveness-camera-refused")
        assert not axe_violations(page, axe_source)
        page.get_by_role("button", name="Do the check later").click()
        expect(page).to_have_url(f"{server.url}/records")
        assert not [e for e in page.http_errors if "/api/liveness" in e]  # type: ignore[attr-defined]
    finally:
        context.close()
