"""What the simulated arm drew: drawing.svg and a PNG raster, from the contact runs only.

Both are in picture orientation: board +y runs "up the page" (app/calibration/image_board.py), so it
is flipped to the image's downward y, and the drawing reads like the job's strokes.svg. Nothing is
rendered: the ink is the pen-tip trace during contact, drawn as polylines (app/drawing/svg.py,
app/drawing/raster.py), `PEN_WIDTH_MM` wide (a 0.5 mm fine marker; the simulated tip is a 1 mm
ball, whose contact with the paper is a point).

drawing.svg keeps the whole board (millimetres, viewBox = the board). The PNG is cropped to the
ink (and the planned strokes, if drawn too) plus `CROP_MARGIN_MM`, and scaled to `PNG_HEIGHT_PX`
pixels high unless a scale is given, the pen keeping its 0.5 mm at that scale: a face drawing comes
out as a clean line drawing about 800 px high, whatever the board's size.
"""

from __future__ import annotations

import cv2
import numpy as np

from app.drawing.raster import rasterize
from app.drawing.svg import Layer, svg_document
from app.simulation.board import BoardPlacement
from app.simulation.simulate import SimulationResult

PEN_WIDTH_MM = 0.5
PNG_HEIGHT_PX = 800
CROP_MARGIN_MM = 4.0


def _to_picture_mm(polylines: list[np.ndarray], board: BoardPlacement) -> list[np.ndarray]:
    out = []
    for line in polylines:
        p = np.asarray(line, dtype=float)[:, :2] * 1e3
        out.append(np.column_stack([p[:, 0], board.height * 1e3 - p[:, 1]]))
    return out


def drawing_svg(result: SimulationResult, board: BoardPlacement, include_planned: bool = False) -> str:
    """drawing.svg: the ink, optionally over the planned strokes in light grey."""
    width, height = board.width * 1e3, board.height * 1e3
    layers = []
    if include_planned:
        layers.append(Layer(_to_picture_mm(result.planned_strokes, board), stroke="#b0b0b0",
                            width=PEN_WIDTH_MM, name="planned"))
    layers.append(Layer(_to_picture_mm(result.drawn, board), width=PEN_WIDTH_MM, name="drawn"))
    m = result.metrics
    desc = None
    if m.get("trace_mean_error_mm") is not None:
        desc = (f"{m['strokes']} contact runs, trace error mean {m['trace_mean_error_mm']:.3f} mm, "
                f"max {m['trace_max_error_mm']:.3f} mm, coverage {m['coverage']:.3f}")
    return svg_document(layers, view_box=(0.0, 0.0, width, height), title="Simulated drawing",
                        width=f"{width:.2f}mm", height=f"{height:.2f}mm", description=desc)


def cv2_thickness(width_px: float) -> int:
    """OpenCV `thickness` whose anti-aliased line is closest to `width_px` wide.

    cv2.polylines(..., LINE_AA) draws thickness 1 about 1.35 px wide, and thickness t >= 2 about
    2 floor(t / 2) + 1.4 px (measured: 3 and 4 both give 5.4 px), so only even t matter.
    """
    return max(1, 2 * int(round((width_px - 1.4) / 2)))


def picture_window(result: SimulationResult, board: BoardPlacement, include_planned: bool = False,
                   crop: bool = True, margin_mm: float = CROP_MARGIN_MM) -> tuple[np.ndarray, np.ndarray]:
    """(lower, upper) corners in picture millimetres of what the PNG shows.

    crop: the ink (plus the planned strokes if included) grown by `margin_mm`; without it, or with
    nothing drawn, the whole board.
    """
    lines = _to_picture_mm(result.drawn, board)
    if include_planned:
        lines += _to_picture_mm(result.planned_strokes, board)
    lines = [line for line in lines if len(line)]
    if not crop or not lines:
        return np.zeros(2), np.array([board.width, board.height]) * 1e3
    points = np.vstack(lines)
    return points.min(axis=0) - margin_mm, points.max(axis=0) + margin_mm


def drawing_image(result: SimulationResult, board: BoardPlacement, px_per_mm: float | None = None,
                  include_planned: bool = False, crop: bool = True, height_px: int = PNG_HEIGHT_PX,
                  margin_mm: float = CROP_MARGIN_MM) -> np.ndarray:
    """Greyscale uint8 raster of the ink (black on white), planned strokes optionally in grey.

    The window is `picture_window`'s; px_per_mm defaults to `height_px` over its height. Pixel
    (column c, row r) covers picture millimetres lower + ((c, r) + [0, 1)) / px_per_mm.
    """
    lower, upper = picture_window(result, board, include_planned, crop, margin_mm)
    size = upper - lower
    scale = float(height_px / size[1]) if px_per_mm is None else float(px_per_mm)
    thickness = cv2_thickness(PEN_WIDTH_MM * scale)

    def shifted(lines):
        return [line - lower for line in _to_picture_mm(lines, board)]

    image = None
    if include_planned:
        image = rasterize(shifted(result.planned_strokes), size=tuple(size), scale=scale,
                          thickness=thickness, value=190)
    return rasterize(shifted(result.drawn), size=tuple(size), scale=scale, thickness=thickness,
                     image=image, value=0)


def drawing_png(result: SimulationResult, board: BoardPlacement, px_per_mm: float | None = None,
                include_planned: bool = False, crop: bool = True, height_px: int = PNG_HEIGHT_PX) -> bytes:
    """PNG bytes of `drawing_image`."""
    image = drawing_image(result, board, px_per_mm, include_planned, crop=crop, height_px=height_px)
    ok, buf = cv2.imencode(".png", image)
    if not ok:
        raise RuntimeError("PNG encoding failed")
    return buf.tobytes()
