"""SVG documents of strokes: a job's strokes.svg, the composite, the console's numbered pictures.

Every document is standalone: an XML declaration-free ``<svg>`` with ``viewBox``, a ``<title>``, only
``<path>`` elements inside ``<g>`` layers, no scripts, no external references, no CSS imports.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from xml.sax.saxutils import escape

import numpy as np

from app.drawing.geometry import Stroke


@dataclass(frozen=True)
class Layer:
    strokes: Sequence[Stroke]
    stroke: str = "#000000"
    width: float = 0.6          # in viewBox units
    opacity: float = 1.0
    name: str = ""
    fill: str = "none"          # a closed stroke filled (the skin colour of an on-screen face)


def _number(value: float) -> str:
    text = f"{value:.2f}".rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text


def path_data(strokes: Iterable[Stroke]) -> str:
    """One SVG path 'd' attribute: M x y L x y ... per stroke (a 1-point stroke becomes a dot)."""
    parts = []
    for stroke in strokes:
        points = np.asarray(stroke, dtype=float)
        if len(points) == 0:
            continue
        if len(points) == 1:
            points = np.vstack([points, points])  # a zero-length segment draws a dot with round caps
        coords = " ".join(f"{_number(x)} {_number(y)}" for x, y in points[1:])
        parts.append(f"M{_number(points[0, 0])} {_number(points[0, 1])}L{coords}")
    return "".join(parts)


def svg_document(layers: Sequence[Layer], *, view_box: tuple[float, float, float, float], title: str,
                 width: str, height: str, description: str | None = None) -> str:
    x, y, w, h = view_box
    lines = [
        f'<svg xmlns="http://www.w3.org/2000/svg" version="1.1" width="{escape(width)}" '
        f'height="{escape(height)}" viewBox="{_number(x)} {_number(y)} {_number(w)} {_number(h)}">',
        f"<title>{escape(title)}</title>",
    ]
    if description:
        lines.append(f"<desc>{escape(description)}</desc>")
    for layer in layers:
        d = path_data(layer.strokes)
        if not d:
            continue
        name = f' id="{escape(layer.name)}"' if layer.name else ""
        lines.append(
            f'<g{name} fill="{escape(layer.fill)}" stroke="{escape(layer.stroke)}" '
            f'stroke-width="{_number(layer.width)}" '
            f'stroke-opacity="{_number(layer.opacity)}" stroke-linecap="round" stroke-linejoin="round">'
            f'<path d="{d}"/></g>')
    lines.append("</svg>")
    return "\n".join(lines) + "\n"


def strokes_svg(strokes: Sequence[Stroke], *, width_mm: float, height_mm: float,
                view_box: tuple[float, float, float, float] | None = None, title: str = "Strokes",
                pen_width: float | None = None) -> str:
    """The strokes of a job as a plotter-ready SVG of a physical size in millimetres.

    ``view_box`` is the strokes' own frame (x, y, width, height); default (0, 0, width_mm,
    height_mm), i.e. strokes given in millimetres. ``pen_width`` is in the same units as the
    strokes (default: 0.4 mm expressed in those units).
    """
    if view_box is None:
        view_box = (0.0, 0.0, float(width_mm), float(height_mm))
    if pen_width is None:
        pen_width = 0.4 * view_box[2] / float(width_mm)
    return svg_document([Layer(strokes, width=pen_width, name="strokes")], view_box=view_box, title=title,
                        width=f"{_number(width_mm)}mm", height=f"{_number(height_mm)}mm")
