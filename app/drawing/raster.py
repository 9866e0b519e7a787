"""Rasterise strokes to a greyscale image with OpenCV (previews, contact sheets, drawn-vs-planned checks)."""

from __future__ import annotations

from collections.abc import Iterable, Sequence

import cv2
import numpy as np

from app.drawing.geometry import Stroke


def rasterize(strokes: Iterable[Stroke], *, size: tuple[float, float], scale: float = 2.0,
              thickness: int = 1, image: np.ndarray | None = None, value: int = 0,
              background: int = 255) -> np.ndarray:
    """Draw strokes given in a frame of ``size`` = (width, height) units at ``scale`` pixels per unit.

    Returns a uint8 image (white background, black lines unless ``value`` says otherwise); pass
    ``image`` to draw over an existing picture (e.g. a faint context layer first).
    """
    width, height = int(round(size[0] * scale)), int(round(size[1] * scale))
    if image is None:
        image = np.full((height, width), background, dtype=np.uint8)
    shift = 4  # sub-pixel precision for anti-aliased lines
    polylines = [np.round(np.asarray(s, float) * scale * (1 << shift)).astype(np.int32).reshape(-1, 1, 2)
                 for s in strokes if len(s) >= 2]
    if polylines:
        cv2.polylines(image, polylines, False, int(value), thickness, cv2.LINE_AA, shift)
    for s in strokes:
        if len(s) == 1:
            x, y = np.round(np.asarray(s[0], float) * scale).astype(int)
            cv2.circle(image, (int(x), int(y)), max(thickness, 1), int(value), -1, cv2.LINE_AA)
    return image


def contact_sheet(tiles: Sequence[np.ndarray], labels: Sequence[str], *, columns: int = 6,
                  label_height: int = 18) -> np.ndarray:
    """Tiles (same size, uint8) in a grid with a caption under each."""
    h, w = tiles[0].shape[:2]
    rows = (len(tiles) + columns - 1) // columns
    sheet = np.full((rows * (h + label_height), columns * w), 255, dtype=np.uint8)
    for i, (tile, label) in enumerate(zip(tiles, labels)):
        r, c = divmod(i, columns)
        y, x = r * (h + label_height), c * w
        sheet[y:y + h, x:x + w] = tile
        cv2.rectangle(sheet, (x, y), (x + w - 1, y + h - 1), 200, 1)
        cv2.putText(sheet, label[: max(w // 7, 4)], (x + 3, y + h + label_height - 5),
                    cv2.FONT_HERSHEY_SIMPLEX, 0.38, 0, 1, cv2.LINE_AA)
    return sheet
