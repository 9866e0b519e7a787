"""A short drawing end to end: pen IK, timing, MuJoCo, contact, trace metrics, SVG and PNG."""

from __future__ import annotations

import xml.etree.ElementTree as ET

import cv2
import numpy as np
import pytest

from app.drawing.raster import rasterize
from app.simulation.board import BoardPlacement
from app.simulation.mjcf import Pen, build_model
from app.simulation.output import (
    CROP_MARGIN_MM,
    PEN_WIDTH_MM,
    PNG_HEIGHT_PX,
    cv2_thickness,
    drawing_image,
    drawing_png,
    drawing_svg,
    picture_window,
)
from app.simulation.pipeline import simulate_drawing
from app.simulation.plan import pen_targets
from app.simulation.simulate import _brute_force, _segments, distance_to_polylines
from tests.simulation.shapes import square_and_circle

pytest.importorskip("app.kinematics.ik")


@pytest.fixture(scope="module")
def run():
    fractions = []
    run = simulate_drawing(square_and_circle(), progress=fractions.append)
    run.progress = fractions
    return run


def test_trace_follows_the_square_and_the_circle_within_a_millimetre(run):
    m = run.metrics
    assert m["ik_unreachable"] == 0 and m["ik_max_error_mm"] < 0.05
    assert m["strokes"] == m["strokes_planned"] == 2  # one unbroken contact run per stroke
    assert m["trace_mean_error_mm"] <= 1.0
    assert m["trace_max_error_mm"] <= 2.0
    assert m["coverage"] >= 0.95
    assert m["pen_down_mm"] == pytest.approx(m["planned_pen_down_mm"], rel=0.05)


def test_contact_only_during_pen_down(run):
    res, board = run.result, run.board
    assert res.contact.any()
    assert run.metrics["spurious_contact_s"] == 0.0
    # Independently of the metric: wherever the planned tip is 2 mm or more above the paper, no ink.
    planned_height = board.to_board(res.planned_tip)[:, 2] - res.tip_radius
    assert not (res.contact & (planned_height > 0.002)).any()
    # And while the plan has the pen on the paper, it is (apart from a few ms at touch-down).
    assert run.metrics["missed_contact_s"] < 0.05
    # Ink is where the pen tip really is: within a ball radius of the surface.
    heights = res.tip_board[res.contact, 2]
    assert np.all(heights <= res.tip_radius + 1e-6)


def test_progress_runs_from_zero_to_one(run):
    p = np.array(run.progress)
    assert len(p) > 10
    assert p[0] >= 0 and p[-1] == 1.0 and np.all(np.diff(p) >= 0)


def test_pen_stays_near_vertical_and_reached_angles_track_the_plan(run):
    assert run.metrics["pen_tilt_max_deg"] < 15
    assert np.abs(run.result.angles - run.result.planned_angles).max() < 0.05
    assert run.metrics["tracking_max_error_mm"] < 2.0


def test_drawing_svg_is_parseable_and_holds_the_ink(run):
    svg = drawing_svg(run.result, run.board)
    root = ET.fromstring(svg)
    assert root.tag.endswith("svg")
    assert root.get("viewBox") == f"0 0 {run.board.width * 1e3:g} {run.board.height * 1e3:g}"
    paths = [el for el in root.iter() if el.tag.endswith("path")]
    assert len(paths) == 1
    assert paths[0].get("d").count("M") == len(run.result.drawn) == 2
    with_planned = ET.fromstring(drawing_svg(run.result, run.board, include_planned=True))
    assert len([el for el in with_planned.iter() if el.tag.endswith("path")]) == 2


def _ink_on_board(image, lower, scale, board):
    """Board (x, y) of the dark pixels' centres, for an image of the window at `lower` (picture mm)."""
    ys, xs = np.nonzero(image < 128)
    picture = lower + (np.column_stack([xs, ys]) + 0.5) / scale
    return np.column_stack([picture[:, 0] / 1e3, board.height - picture[:, 1] / 1e3])


def test_drawing_png_is_cropped_to_the_ink_at_800_px_with_a_half_millimetre_pen(run):
    image = cv2.imdecode(np.frombuffer(drawing_png(run.result, run.board), np.uint8), cv2.IMREAD_GRAYSCALE)
    assert image.shape[0] == PNG_HEIGHT_PX
    lower, upper = picture_window(run.result, run.board)
    scale = PNG_HEIGHT_PX / (upper - lower)[1]
    assert image.shape[1] == round((upper - lower)[0] * scale)
    assert np.array_equal(drawing_image(run.result, run.board), image)
    # Ink pixels map back onto the planned strokes (picture y is flipped board y): within the pen's
    # half width, a pixel and the trace error; a wrong flip or offset would be centimetres off.
    ink = image < 128
    board_xy = _ink_on_board(image, lower, scale, run.board)
    assert np.percentile(distance_to_polylines(board_xy, run.result.planned_strokes), 99) < 0.001
    # Cropped: the ink comes within the margin (and half a pen) of every side of the picture.
    rows, cols = np.flatnonzero(ink.any(axis=1)), np.flatnonzero(ink.any(axis=0))
    slack = (CROP_MARGIN_MM + PEN_WIDTH_MM) * scale
    assert rows[0] < slack and cols[0] < slack
    assert image.shape[0] - 1 - rows[-1] < slack and image.shape[1] - 1 - cols[-1] < slack
    # The line is about as wide as the pen: inked area over drawn length.
    width_mm = ink.sum() / scale**2 / run.metrics["pen_down_mm"]
    assert 0.6 * PEN_WIDTH_MM < width_mm < 1.6 * PEN_WIDTH_MM


def test_uncropped_png_is_the_whole_board(run):
    png = drawing_png(run.result, run.board, px_per_mm=4, crop=False)
    image = cv2.imdecode(np.frombuffer(png, np.uint8), cv2.IMREAD_GRAYSCALE)
    assert image.shape == (round(run.board.height * 4e3), round(run.board.width * 4e3))
    ink = image < 128
    assert 0.001 < ink.mean() < 0.1
    board_xy = _ink_on_board(image, np.zeros(2), 4.0, run.board)
    assert np.percentile(distance_to_polylines(board_xy, run.result.planned_strokes), 99) < 0.001
    with_planned = drawing_image(run.result, run.board, include_planned=True)
    assert ((with_planned > 128) & (with_planned < 255)).any()  # the grey planned layer


def test_targets_press_into_the_paper_and_lift_clear():
    board = BoardPlacement()
    pen = Pen()
    targets, spans = pen_targets(square_and_circle(), board, pen, lift=0.01, press_depth=0.002,
                                 travel_spacing=0.02)
    assert [down for down, _ in spans] == [False, True, False, True, False]
    for down, span in spans:
        z = targets[span, 2]
        if down:
            np.testing.assert_allclose(z, pen.tip_radius - 0.002)
        else:
            assert z.max() == pytest.approx(pen.tip_radius + 0.01)
    travel = targets[spans[2][1]]
    assert np.linalg.norm(np.diff(travel[:, :2], axis=0), axis=1).max() <= 0.02 + 1e-12
    # consecutive moves share their end / start target
    for (_, a), (_, b) in zip(spans, spans[1:]):
        assert a.stop - 1 == b.start


def test_a_rigid_pen_still_draws_but_less_accurately():
    strokes = square_and_circle()[:1]
    compliant = simulate_drawing(strokes)
    rigid = simulate_drawing(strokes, pen=Pen(spring=0.0))
    assert rigid.metrics["strokes"] >= 1 and rigid.metrics["coverage"] > 0.9
    assert compliant.metrics["trace_mean_error_mm"] < rigid.metrics["trace_mean_error_mm"]


def test_grid_distance_equals_brute_force():
    rng = np.random.default_rng(0)
    lines = [np.cumsum(rng.normal(0, 0.002, (int(rng.integers(1, 40)), 2)), axis=0) + rng.uniform(0, 0.05, 2)
             for _ in range(20)]
    near = np.vstack(lines)[::3] + rng.normal(0, 0.0015, (len(np.vstack(lines)[::3]), 2))
    far = rng.uniform(-0.02, 0.08, (300, 2))
    points = np.vstack([near, far])
    a, b = _segments(lines)
    np.testing.assert_allclose(distance_to_polylines(points, lines), _brute_force(points, a, b), atol=1e-12)
    assert np.isinf(distance_to_polylines(points, [])).all()


def test_model_builds_for_a_calibrated_tilted_board():
    # A board tilted 10 degrees about torso x, as a calibration matrix would give it.
    c, s = np.cos(np.radians(10)), np.sin(np.radians(10))
    h = np.eye(4)
    h[:3, 0], h[:3, 1] = (0, -c, -s), (1, 0, 0)
    h[:3, 2] = np.cross(h[:3, 0], h[:3, 1])
    h[:3, 3] = (0.12, 0.0, 0.0)
    board = BoardPlacement.from_matrix(h, width=0.2, height=0.09)
    np.testing.assert_allclose(board.matrix, h, atol=1e-12)
    model = build_model(board)
    assert model.ngeom > 5


@pytest.mark.parametrize("width_px", [2.0, 3.7, 5.0, 7.4, 9.0])
def test_cv2_thickness_draws_lines_about_that_wide(width_px):
    line = [np.array([[5.0, 20.0], [95.0, 20.0]])]
    image = rasterize(line, size=(100, 40), scale=1.0, thickness=cv2_thickness(width_px))
    measured = (255 - image[:, 50].astype(float)).sum() / 255  # ink across the line, in pixels
    assert abs(measured - width_px) <= 1.05
