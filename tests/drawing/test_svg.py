"""strokes_svg: a plotter-ready document whose path data gives back the strokes."""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET

import numpy as np

from app.drawing.svg import path_data, strokes_svg

SVG = "{http://www.w3.org/2000/svg}"


def parse_d(d: str) -> list[np.ndarray]:
    strokes = []
    for part in re.findall(r"M[^M]+", d):
        numbers = [float(v) for v in re.findall(r"-?\d+(?:\.\d+)?", part)]
        strokes.append(np.array(numbers).reshape(-1, 2))
    return strokes


def test_strokes_svg_round_trips_the_strokes_at_the_given_size():
    rng = np.random.default_rng(3)
    strokes = [rng.uniform(0, 180, size=(rng.integers(2, 9), 2)) for _ in range(12)]
    text = strokes_svg(strokes, width_mm=180, height_mm=120, title="Job 7 strokes")
    root = ET.fromstring(text)
    assert root.get("width") == "180mm" and root.get("height") == "120mm"
    assert root.get("viewBox") == "0 0 180 120"
    assert root.find(f"{SVG}title").text == "Job 7 strokes"
    back = parse_d(root.find(f".//{SVG}path").get("d"))
    assert len(back) == len(strokes)
    for a, b in zip(strokes, back):
        assert np.allclose(a, b, atol=0.006)


def test_view_box_in_other_units_and_escaped_title():
    text = strokes_svg([np.array([[0, 0], [200, 260]])], width_mm=100, height_mm=130,
                       view_box=(0, 0, 200, 260), title='Face <"A"> & co')
    root = ET.fromstring(text)
    assert root.get("viewBox") == "0 0 200 260"
    assert root.find(f"{SVG}title").text == 'Face <"A"> & co'
    assert float(root.find(f"{SVG}g").get("stroke-width")) == 0.8  # 0.4 mm pen in 2 units/mm


def test_single_points_become_dots_and_empty_strokes_vanish():
    d = path_data([np.array([[5.0, 5.0]]), np.zeros((0, 2))])
    assert parse_d(d)[0].shape == (2, 2)
    assert len(parse_d(d)) == 1
