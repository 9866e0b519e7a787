"""What the simulated arm drew: drawing.svg and a PNG raster, from the contact runs only.

Both are in the board's own size (millimetres) and in picture orientation: board +y runs "up the
page" (away from NAO, app/calibration/image_board.py), so it is flipped to the image's downward y,
and the drawing reads like the job's strokes.svg. Nothing is rendered: the ink is the pen-tip trace
during contact, drawn as polylines (app/drawing/svg.py, app/drawing/raster.py).
"""

from __future__ import annotations

import cv2
import numpy as np

from app.drawing.raster import rasterize
from app.drawing.svg import Layer, svg_document
from app.simulation.board import BoardPlacement
from app.simulation.simulate import SimulationResult

PEN_WIDTH_MM = 0.5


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


def drawing_image(result: SimulationResult, board: BoardPlacement, px_per_mm: float = 8.0,
                  include_planned: bool = False) -> np.ndarray:
    """Greyscale uint8 raster of the ink (black on white), planned strokes optionally in grey."""
    size = (board.width * 1e3, board.height * 1e3)
    thickness = max(1, int(round(PEN_WIDTH_MM * px_per_mm)))
    image = None
    if include_planned:
        image = rasterize(_to_picture_mm(result.planned_strokes, board), size=size, scale=px_per_mm,
                          thickness=thickness, value=190)
    return rasterize(_to_picture_mm(result.drawn, board), size=size, scale=px_per_mm,
                     thickness=thickness, image=image, value=0)


def drawing_png(result: SimulationResult, board: BoardPlacement, px_per_mm: float = 8.0,
                include_planned: bool = False) -> bytes:
    """PNG bytes of `drawing_image`."""
    ok, buf = cv2.imencode(".png", drawing_image(result, board, px_per_mm, include_planned))
    if not ok:
        raise RuntimeError("PNG encoding failed")
    return buf.tobytes()
