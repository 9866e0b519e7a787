"""The recorded viser view: a self-contained page whose recording holds the arm's frames and the ink."""

from __future__ import annotations

import base64
import re
import threading

import msgspec
import numpy as np
import pytest
import rich
import viser.transforms as vtf
import zstandard

from app.kinematics import nao
from app.simulation.mjcf import site_positions
from app.simulation.pipeline import simulate_drawing
from app.viewer.scene import frame_times, record_scene
from tests.simulation.shapes import square_and_circle

pytest.importorskip("app.kinematics.ik")


def decode_recording(html: str) -> dict:
    """The msgpack payload viser embeds in the page (zstd-compressed, base64)."""
    b64 = re.search(r'window\.__VISER_EMBED_DATA__="([^"]+)"', html).group(1)
    raw = base64.b64decode(b64)
    size = int.from_bytes(raw[:8], "little")
    inner = zstandard.ZstdDecompressor().decompress(raw[8:], max_output_size=size)
    n = int.from_bytes(inner[:8], "little")
    return msgspec.msgpack.decode(inner[8:8 + n])


@pytest.fixture(scope="module")
def run():
    return simulate_drawing(square_and_circle()[:1])


@pytest.fixture(scope="module")
def html(run):
    return record_scene(run.result, run.board, title="square")


def test_page_is_self_contained_and_small(html):
    assert html.lstrip().lower().startswith("<!doctype html")
    assert len(html.encode()) < 5_000_000
    assert "__VISER_EMBED_DATA__" in html
    # Nothing is fetched: no script, style, image or import from a network address.
    assert not re.search(r"""(?:src|href)\s*=\s*["']?(?:https?:)?//""", html, re.I)
    assert not re.search(r"""url\(\s*["']?(?:https?:)?//""", html, re.I)
    assert not re.search(r"@import", html)


def joint_turns(payload: dict) -> list[tuple[float, int, float]]:
    """(time, joint index, angle) of every recorded joint rotation."""
    index = {j.name: i for i, j in enumerate(nao.RIGHT_ARM)}
    out = []
    for t, m in payload["messages"]:
        name = m.get("name", "").rsplit("/", 1)[-1]
        if m["type"] == "SetOrientationMessage" and name in index:
            i = index[name]
            rotvec = vtf.SO3(np.asarray(m["wxyz"])).log()
            out.append((t, i, float(rotvec @ np.asarray(nao.RIGHT_ARM[i].axis, dtype=float))))
    return out


def test_recording_holds_every_frame_of_the_arm(run, html):
    payload = decode_recording(html)
    times = frame_times(run.result, 25.0, 1500)
    duration = run.result.times[-1] - run.result.times[0]
    assert payload["durationSeconds"] == pytest.approx(duration, rel=1e-6)
    turns = joint_turns(payload)
    # viser skips a rotation that did not change (np.allclose), so most frames, not all, carry one.
    stamps = sorted({round(t / (times[1] - times[0])) for t, _, _ in turns})
    assert 0.8 * len(times) <= len(stamps) <= len(times)
    # Each recorded rotation is the joint angle the simulation reached at that frame's instant.
    for t, i, angle in turns:
        expected = np.interp(times[0] + t, run.result.times, run.result.angles[:, i])
        assert angle == pytest.approx(expected, abs=1e-4)
    ink = [m for _, m in payload["messages"]
           if m["type"] == "LineSegmentsMessage" and m["name"].startswith("/ink/")]
    assert len(ink) > 10
    stamps = [t for t, m in payload["messages"] if m["type"] == "LineSegmentsMessage"
              and m["name"].startswith("/ink/")]
    assert stamps == sorted(stamps) and stamps[-1] > stamps[0]  # the ink grows over time


def test_scene_tree_poses_the_pen_where_the_simulation_had_it(run, html):
    payload = decode_recording(html)
    position, orientation = {}, {}
    for _, m in payload["messages"]:  # latest pose of every node = the last frame
        if m["type"] == "SetPositionMessage":
            position[m["name"]] = np.asarray(m["position"])
        elif m["type"] == "SetOrientationMessage":
            orientation[m["name"]] = np.asarray(m["wxyz"])
    pose = vtf.SE3.identity()
    path = ""
    for joint in nao.RIGHT_ARM:
        path += f"/{joint.name}"
        pose = pose @ vtf.SE3.from_rotation_and_translation(
            vtf.SO3(orientation[path]), position.get(path, np.zeros(3)))
    tip_local = position[path + "/pen_tip"]
    tip = pose.apply(tip_local)
    expected = site_positions(run.model, run.result.angles[-1])[0]
    np.testing.assert_allclose(tip, expected, atol=1e-5)  # viser skips sub-1e-5 changes


def test_frame_count_is_capped(run):
    html = record_scene(run.result, run.board, fps=25.0, max_frames=20)
    payload = decode_recording(html)
    frame_dt = (run.result.times[-1] - run.result.times[0]) / 19
    stamps = {round(t / frame_dt) for t, _, _ in joint_turns(payload)}
    assert len(stamps) <= 20 and max(stamps) == 19
    duration = run.result.times[-1] - run.result.times[0]
    assert payload["durationSeconds"] == pytest.approx(duration, rel=1e-6)


def test_concurrent_recordings_do_not_collide(run):
    pages, errors = [], []

    def work():
        try:
            pages.append(record_scene(run.result, run.board, max_frames=15))
        except Exception as exc:  # noqa: BLE001 - reported below
            errors.append(exc)

    threads = [threading.Thread(target=work) for _ in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(timeout=120)
    assert not errors and len(pages) == 2
    assert all("__VISER_EMBED_DATA__" in p for p in pages)


def test_recording_prints_nothing_and_restores_the_console(run, capfd):
    console = rich.get_console()
    before = console.quiet
    record_scene(run.result, run.board, max_frames=5)
    out, err = capfd.readouterr()
    assert "viser" not in out and "viser" not in err  # neither the banner nor "Server stopped"
    assert console.quiet == before
    rich.print("rich prints again")
    assert "rich prints again" in capfd.readouterr().out
