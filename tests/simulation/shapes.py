"""Test drawings in board coordinates (metres) inside the default drawing area."""

from __future__ import annotations

import numpy as np

from app.simulation.board import DEFAULT_DRAWING_AREA


def square(centre, side: float, per_edge: int = 15) -> np.ndarray:
    c = np.asarray(centre, dtype=float)
    corners = c + side / 2 * np.array([[-1, -1], [1, -1], [1, 1], [-1, 1], [-1, -1]])
    edges = [np.linspace(corners[i], corners[i + 1], per_edge, endpoint=False) for i in range(4)]
    return np.vstack(edges + [corners[-1:]])


def circle(centre, radius: float, points: int = 60) -> np.ndarray:
    t = np.linspace(0.0, 2 * np.pi, points)
    return np.asarray(centre, dtype=float) + radius * np.column_stack([np.cos(t), np.sin(t)])


def square_and_circle() -> list[np.ndarray]:
    """A 3 cm square and a 3 cm circle one above the other in the middle of the default drawing area."""
    x0, y0, x1, y1 = DEFAULT_DRAWING_AREA
    cy = (y0 + y1) / 2
    cx = (x0 + x1) / 2
    return [square((cx, cy - 0.025), 0.03), circle((cx, cy + 0.025), 0.015)]


def fit_to_area(strokes: list[np.ndarray], area=DEFAULT_DRAWING_AREA,
                flip_y: bool = True) -> list[np.ndarray]:
    """Picture strokes (any units, y down if flip_y) scaled uniformly into the board area, centred."""
    allp = np.vstack(strokes)
    lo, hi = allp.min(axis=0), allp.max(axis=0)
    x0, y0, x1, y1 = area
    scale = min((x1 - x0) / (hi[0] - lo[0]), (y1 - y0) / (hi[1] - lo[1]))
    mid = (lo + hi) / 2
    centre = np.array([(x0 + x1) / 2, (y0 + y1) / 2])
    sign = np.array([1.0, -1.0 if flip_y else 1.0])
    return [centre + (np.asarray(s, float) - mid) * scale * sign for s in strokes]
