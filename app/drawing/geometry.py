"""Small 2-D polyline geometry used by the prototype library, the photo tracer and the planner.

A stroke is a float array of shape (k, 2): the points the pen visits with the pen down, in order.
Nothing here knows about faces; coordinates are whatever frame the caller works in.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence

import numpy as np

Stroke = np.ndarray


def as_stroke(points: Iterable[Sequence[float]] | np.ndarray) -> Stroke:
    array = np.asarray(points, dtype=float)
    if array.ndim != 2 or array.shape[1] != 2:
        raise ValueError(f"a stroke is an array of shape (k, 2), got {array.shape}")
    return array


def stroke_length(stroke: Stroke) -> float:
    if len(stroke) < 2:
        return 0.0
    return float(np.hypot(*np.diff(stroke, axis=0).T).sum())


def total_length(strokes: Iterable[Stroke]) -> float:
    return sum(stroke_length(s) for s in strokes)


def bezier(p0, p1, p2, p3, n: int = 24) -> Stroke:
    """Cubic Bezier curve from p0 to p3 with control points p1, p2, sampled at n+1 points."""
    t = np.linspace(0.0, 1.0, n + 1)[:, None]
    p0, p1, p2, p3 = (np.asarray(p, dtype=float) for p in (p0, p1, p2, p3))
    return (1 - t) ** 3 * p0 + 3 * (1 - t) ** 2 * t * p1 + 3 * (1 - t) * t ** 2 * p2 + t ** 3 * p3


def catmull_rom(points: Sequence[Sequence[float]], *, closed: bool = False, samples: int = 10) -> Stroke:
    """Centripetal Catmull-Rom spline through the points (no overshoot at sharp turns)."""
    p = np.asarray(points, dtype=float)
    if closed:
        p = np.vstack([p[-1], p, p[0], p[1]])
    else:
        p = np.vstack([2 * p[0] - p[1], p, 2 * p[-1] - p[-2]])
    out = []
    for i in range(1, len(p) - 2):
        p0, p1, p2, p3 = p[i - 1], p[i], p[i + 1], p[i + 2]
        t0 = 0.0
        t1 = t0 + max(np.linalg.norm(p1 - p0) ** 0.5, 1e-9)
        t2 = t1 + max(np.linalg.norm(p2 - p1) ** 0.5, 1e-9)
        t3 = t2 + max(np.linalg.norm(p3 - p2) ** 0.5, 1e-9)
        t = np.linspace(t1, t2, samples, endpoint=False)[:, None]
        a1 = (t1 - t) / (t1 - t0) * p0 + (t - t0) / (t1 - t0) * p1
        a2 = (t2 - t) / (t2 - t1) * p1 + (t - t1) / (t2 - t1) * p2
        a3 = (t3 - t) / (t3 - t2) * p2 + (t - t2) / (t3 - t2) * p3
        b1 = (t2 - t) / (t2 - t0) * a1 + (t - t0) / (t2 - t0) * a2
        b2 = (t3 - t) / (t3 - t1) * a2 + (t - t1) / (t3 - t1) * a3
        out.append((t2 - t) / (t2 - t1) * b1 + (t - t1) / (t2 - t1) * b2)
    curve = np.vstack(out)
    last = p[-2] if not closed else curve[0]
    return np.vstack([curve, last])


def arc(cx: float, cy: float, rx: float, ry: float, a0: float, a1: float, n: int = 32) -> Stroke:
    """Elliptical arc, angles in degrees, measured with y down (90 deg points down)."""
    a = np.radians(np.linspace(a0, a1, n + 1))
    return np.column_stack([cx + rx * np.cos(a), cy + ry * np.sin(a)])


def ellipse(cx: float, cy: float, rx: float, ry: float, n: int = 48) -> Stroke:
    return arc(cx, cy, rx, ry, 0.0, 360.0, n)


def spiral(cx: float, cy: float, radius: float, pitch: float = 0.7) -> Stroke:
    """A filled dot drawn as one inward spiral (one pen-down stroke instead of rings)."""
    turns = max(radius / pitch, 1.0)
    t = np.linspace(0.0, 1.0, int(28 * turns) + 2)
    r = radius * (1 - t) + 0.2 * t
    a = 2 * np.pi * turns * t
    return np.column_stack([cx + r * np.cos(a), cy + r * np.sin(a)])


def rounded_polygon(vertices: Sequence[Sequence[float]], radii: Sequence[float], n: int = 10) -> Stroke:
    """Closed polygon whose vertex i is replaced by a circular fillet of radius radii[i]."""
    v = np.asarray(vertices, dtype=float)
    k = len(v)
    points = []
    for i in range(k):
        prev, here, nxt = v[i - 1], v[i], v[(i + 1) % k]
        d0 = prev - here
        d1 = nxt - here
        l0, l1 = np.linalg.norm(d0), np.linalg.norm(d1)
        d0, d1 = d0 / l0, d1 / l1
        cos_theta = float(np.clip(d0 @ d1, -1.0, 1.0))
        theta = np.arccos(cos_theta)
        r = radii[i]
        if r <= 0 or theta > np.pi - 1e-6:
            points.append(here)
            continue
        # tangent distance of a fillet of radius r between two edges meeting at angle theta
        tangent = min(r / np.tan(theta / 2), 0.49 * l0, 0.49 * l1)
        start = here + d0 * tangent
        end = here + d1 * tangent
        # the fillet as a quadratic-like cubic: control points at 0.55 of the way to the corner
        k_ctl = 0.55
        points.extend(bezier(start, start + (here - start) * k_ctl * 1.0,
                             end + (here - end) * k_ctl * 1.0, end, n))
    points.append(points[0])
    return np.asarray(points, dtype=float)


def mirror_x(stroke: Stroke, axis: float) -> Stroke:
    out = stroke.copy()
    out[:, 0] = 2 * axis - out[:, 0]
    return out


def translate(stroke: Stroke, dx: float, dy: float) -> Stroke:
    return stroke + np.array([dx, dy])


def points_in_polygon(points: np.ndarray, polygon: np.ndarray) -> np.ndarray:
    """Even-odd rule, vectorised over points; polygon is a closed or open ring of vertices."""
    x, y = points[:, 0][:, None], points[:, 1][:, None]
    a = polygon
    b = np.roll(polygon, -1, axis=0)
    crosses = (a[:, 1] > y) != (b[:, 1] > y)
    with np.errstate(divide="ignore", invalid="ignore"):
        x_at = a[:, 0] + (y - a[:, 1]) * (b[:, 0] - a[:, 0]) / (b[:, 1] - a[:, 1])
    return (np.count_nonzero(crosses & (x < x_at), axis=1) % 2) == 1


def split_where(stroke: Stroke, keep: np.ndarray, *, min_points: int = 2) -> list[Stroke]:
    """The runs of consecutive points where keep is True, as separate strokes."""
    pieces: list[Stroke] = []
    start = None
    for i, flag in enumerate(list(keep) + [False]):
        if flag and start is None:
            start = i
        elif not flag and start is not None:
            if i - start >= min_points:
                pieces.append(stroke[start:i])
            start = None
    return pieces


def clip_strokes(strokes: Iterable[Stroke], keep: Callable[[np.ndarray], np.ndarray]) -> list[Stroke]:
    out: list[Stroke] = []
    for stroke in strokes:
        out.extend(split_where(stroke, keep(stroke)))
    return out


def densify(stroke: Stroke, step: float) -> Stroke:
    """Insert points so that no segment is longer than step (for point-wise clipping)."""
    out = [stroke[:1]]
    for a, b in zip(stroke[:-1], stroke[1:]):
        n = max(int(np.ceil(np.hypot(*(b - a)) / step)), 1)
        t = np.linspace(0, 1, n + 1)[1:, None]
        out.append(a + (b - a) * t)
    return np.vstack(out)


def rdp(stroke: Stroke, tolerance: float) -> Stroke:
    """Ramer-Douglas-Peucker simplification; every dropped point lies within tolerance of the result."""
    n = len(stroke)
    if n < 3 or tolerance <= 0:
        return stroke.copy()
    keep = np.zeros(n, dtype=bool)
    keep[0] = keep[-1] = True
    stack = [(0, n - 1)]
    while stack:
        i, j = stack.pop()
        if j <= i + 1:
            continue
        a, b = stroke[i], stroke[j]
        seg = b - a
        pts = stroke[i + 1:j]
        seg_len2 = float(seg @ seg)
        if seg_len2 == 0.0:
            d = np.hypot(*(pts - a).T)
        else:
            # distance to the segment (not the infinite line) so closed loops simplify correctly
            t = np.clip(((pts - a) @ seg) / seg_len2, 0.0, 1.0)
            d = np.hypot(*(pts - (a + t[:, None] * seg)).T)
        k = int(np.argmax(d))
        if d[k] > tolerance:
            m = i + 1 + k
            keep[m] = True
            stack.append((i, m))
            stack.append((m, j))
    return stroke[keep]


def point_segment_distance(points: np.ndarray, polyline: Stroke) -> np.ndarray:
    """Distance from each point to the nearest point of a polyline (vectorised over segments)."""
    if len(polyline) == 1:
        return np.hypot(*(points - polyline[0]).T)
    a = polyline[:-1][None, :, :]
    b = polyline[1:][None, :, :]
    p = points[:, None, :]
    seg = b - a
    seg_len2 = np.maximum((seg ** 2).sum(-1), 1e-18)
    t = np.clip(((p - a) * seg).sum(-1) / seg_len2, 0.0, 1.0)
    nearest = a + t[..., None] * seg
    return np.sqrt(((p - nearest) ** 2).sum(-1)).min(axis=1)
