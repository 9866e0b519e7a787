"""A whole composite face at the full default drawing area: reached everywhere, drawn within a millimetre."""

from __future__ import annotations

import numpy as np
import pytest

from app.calibration import image_to_board
from app.drawing.composite import composite
from app.drawing.pathplan import plan
from app.drawing.prototypes import FRAME_HEIGHT, FRAME_WIDTH
from app.simulation.board import DEFAULT_DRAWING_AREA, BoardPlacement
from app.simulation.pipeline import simulate_drawing
from app.simulation.simulate import distance_to_polylines

# Every feature, the widest face outline and shading hatches, which reach the area's edges.
DESCRIPTION = {"face_type": 6, "face_tone": 3, "eye_shape": 5, "eyebrow": 2, "lip": 4, "nose": 6,
               "special_mark": 9}


def face_on_board(description: dict, area=DEFAULT_DRAWING_AREA) -> list[np.ndarray]:
    """The composite, path-planned, with its 200 x 260 frame scaled into `area` (aspect kept)."""
    strokes = plan(composite(description).strokes, start=(0.0, FRAME_HEIGHT), time_limit_s=0.3).strokes
    return [image_to_board(s, area, image_rect=(0.0, 0.0, FRAME_WIDTH, FRAME_HEIGHT))[:, :2]
            for s in strokes if len(s) >= 2]


@pytest.fixture(scope="module")
def face():
    strokes = face_on_board(DESCRIPTION)
    return strokes, simulate_drawing(strokes)


def test_the_face_fills_the_area(face):
    strokes, _ = face
    x0, y0, x1, y1 = DEFAULT_DRAWING_AREA
    points = np.vstack(strokes)
    extent = np.ptp(points, axis=0)
    # The outline spans most of the frame (this face is narrow): about 5.7 x 8.5 cm of ink.
    assert extent[0] > 0.7 * (x1 - x0) and extent[1] > 0.8 * (y1 - y0)
    assert np.all(points >= [x0 - 1e-9, y0 - 1e-9]) and np.all(points <= [x1 + 1e-9, y1 + 1e-9])


def test_the_whole_face_is_reached_and_drawn_within_a_millimetre(face):
    strokes, run = face
    m = run.metrics
    assert m["ik_unreachable"] == 0 and m["ik_max_error_mm"] < 0.01
    assert m["trace_mean_error_mm"] <= 1.0 and m["trace_max_error_mm"] <= 2.0
    assert m["coverage"] >= 0.99
    assert m["strokes"] == m["strokes_planned"] == len(strokes)  # one contact run per stroke
    assert m["spurious_contact_s"] == 0.0
    assert m["pen_tilt_max_deg"] < 26


def test_ink_lies_on_the_strokes_everywhere_in_the_area(face):
    strokes, run = face
    res = run.result
    ink = res.tip_board[res.contact, :2]
    # Split the area in quarters: accuracy holds at its edges too, not only on average.
    x0, y0, x1, y1 = DEFAULT_DRAWING_AREA
    mid = np.array([(x0 + x1) / 2, (y0 + y1) / 2])
    err = distance_to_polylines(ink, strokes)
    for qx in (False, True):
        for qy in (False, True):
            part = ((ink[:, 0] > mid[0]) == qx) & ((ink[:, 1] > mid[1]) == qy)
            assert part.sum() > 100 and err[part].mean() < 0.5e-3


def test_the_board_is_the_default_table(face):
    _, run = face
    assert run.board == BoardPlacement()
    np.testing.assert_allclose(run.board.normal, [0.0, 0.0, 1.0])
