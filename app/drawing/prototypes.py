"""The facial prototype library: one vector line drawing for every value of every facial attribute.

After thesis section 3.3.1 (Figures 3.3.3-3.3.9) and Figure 4.1.1: every prototype is drawn at its
place in one common face frame (``FRAME_WIDTH`` x ``FRAME_HEIGHT`` = 200 x 260 units, origin top left,
y DOWN, as seen by the viewer; axis x = 100, eyes y = 118, mouth y = 195), so a composite is the union
of the chosen prototypes' strokes. Codes and labels come from ``app.vocabulary``. The choices where
the thesis leaves the drawing open (tone hatching, mark quadrants, eye sets, noses, unknown answers):
``DRAWING_NOTES`` and docs/drawing.md.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from app import vocabulary as vocab
from app.drawing.svg import Layer, svg_document
from app.drawing.geometry import (
    Stroke,
    arc,
    bezier,
    catmull_rom,
    ellipse,
    mirror_x,
    rounded_polygon,
    spiral,
    split_where,
)

FRAME_WIDTH = 200.0
FRAME_HEIGHT = 260.0
AXIS_X = 100.0
EYE_Y = 118.0
BROW_Y = 100.0
MOUTH_Y = 195.0
NOSE_SPLIT_Y = 140.0  # the horizontal quadrant boundary (the nose), Table 3.3.9

# The order in which Figure 4.1.1 adds the prototypes: outline first, shading, then the features.
FEATURE_ORDER: tuple[str, ...] = ("face_type", "face_tone", "eyebrow", "eye_shape", "nose", "lip",
                                  "special_mark")

# What an unknown answer draws: a code where the vocabulary has a neutral value, else None (a
# neutral drawing that is none of the coded shapes).
DEFAULT_CODES: dict[str, int | None] = {
    "face_type": 4,      # Oval
    "face_tone": 1,      # drawn as no hatching
    "eye_shape": None,
    "eyebrow": None,
    "lip": 6,            # Full, the thesis's default lip
    "nose": None,
    "special_mark": 1,   # no mark
}
NEUTRAL_LABELS: dict[str, str] = {
    "face_tone": "no shading",
    "eye_shape": "neutral almond eyes",
    "eyebrow": "neutral soft arch",
    "nose": "neutral nose",
}

# The part of the face frame a prototype picture shows, (x, y, width, height): the whole face for
# outline, tone and marks (position matters), a close-up with some context for the small features.
VIEW_BOXES: dict[str, tuple[float, float, float, float]] = {
    "face_type": (0.0, 0.0, FRAME_WIDTH, FRAME_HEIGHT),
    "face_tone": (0.0, 0.0, FRAME_WIDTH, FRAME_HEIGHT),
    "special_mark": (0.0, 0.0, FRAME_WIDTH, FRAME_HEIGHT),
    "eye_shape": (26.0, 78.0, 148.0, 74.0),
    "eyebrow": (26.0, 70.0, 148.0, 74.0),
    "nose": (56.0, 104.0, 88.0, 80.0),
    "lip": (52.0, 163.0, 96.0, 56.0),
}

DRAWING_NOTES: tuple[str, ...] = (
    "Face frame 200 x 260 units, y down, viewer's left = small x.",
    "Face tone: hatching density (1 none; 2-4 single hatching at spacing 14/9/6; 5-6 cross-hatching at 9/6),"
    " clipped to the chosen outline, leaving the feature zones clear.",
    "Special-mark quadrants as seen by the viewer: 1 upper left, 2 upper right, 3 lower left, 4 lower right.",
    "Unknown answers: oval face, no hatching, neutral eyes/brows/nose, full lips, no mark.",
)


# --------------------------------------------------------------------------------------------
# Face outlines (Figure 3.3.3). Right half described, the whole outline closed and symmetric.
# --------------------------------------------------------------------------------------------

def _mirror_ring(right: list[tuple[float, float]]) -> list[tuple[float, float]]:
    """Right-side vertices from top to bottom -> the closed symmetric ring (left side bottom to top)."""
    return list(right) + [(2 * AXIS_X - x, y) for x, y in reversed(right)]


def _outline_polygon(vertices_right: list[tuple[float, float]], radii_right: list[float]) -> Stroke:
    return rounded_polygon(_mirror_ring(vertices_right), list(radii_right) + list(reversed(radii_right)),
                           n=14)


def _outline_spline(points_right: list[tuple[float, float]]) -> Stroke:
    """Smooth closed outline through right-side points given from top centre to bottom centre."""
    ring = list(points_right) + [(2 * AXIS_X - x, y) for x, y in reversed(points_right[1:-1])]
    return catmull_rom(ring, closed=True, samples=8)


def _face_outline(code: int) -> Stroke:
    if code == 1:  # Oblong: long and narrow, straight parallel sides, well-rounded corners
        return _outline_spline(
            [(100, 18), (128, 19), (149, 26), (158, 45), (160, 80), (160, 150), (158, 195), (150, 222),
             (131, 240), (100, 246)])
    if code == 2:  # Rectangle: long, straight sides, square forehead corners and a square jaw
        return _outline_polygon([(167, 22), (168, 236)], [14, 18])
    if code == 3:  # Round: about as wide as long, full cheeks, round chin
        return _outline_spline(
            [(100, 36), (142, 42), (170, 68), (181, 110), (179, 155), (164, 198), (135, 226),
             (100, 236)])
    if code == 4:  # Oval: longer than wide, widest at the cheekbones, chin narrower than forehead
        return _outline_spline(
            [(100, 20), (136, 26), (161, 55), (170, 100), (168, 148), (157, 190), (135, 226),
             (100, 244)])
    if code == 5:  # Square: about as wide as long, straight sides, wide angular jaw, flat chin
        return _outline_polygon([(178, 38), (179, 234)], [20, 22])
    if code == 6:  # Diamond: narrow forehead and chin, widest at the cheekbones
        return _outline_polygon([(128, 24), (177, 122), (118, 242)], [22, 26, 16])
    if code == 7:  # Inverted triangle: wide forehead, tapering to a narrow pointed chin
        return _outline_polygon([(176, 30), (170, 140), (109, 242)], [28, 60, 8])
    if code == 8:  # Triangle: narrow forehead, widening to a wide jaw
        return _outline_polygon([(134, 26), (160, 110), (180, 212), (152, 240)], [20, 60, 26, 16])
    raise KeyError(code)


@lru_cache(maxsize=None)
def outline_polygon(face_type: int) -> Stroke:
    """The closed outline of a face type (first point repeated last)."""
    outline = _face_outline(face_type)
    if not np.allclose(outline[0], outline[-1]):
        outline = np.vstack([outline, outline[:1]])
    outline.setflags(write=False)
    return outline


# --------------------------------------------------------------------------------------------
# Face tone (Table 3.3.4): hatching.
# --------------------------------------------------------------------------------------------

# (spacing, directions in degrees) per tone; None = no hatching.
TONE_HATCHING: dict[int, tuple[float, tuple[float, ...]] | None] = {
    1: None,
    2: (14.0, (45.0,)),
    3: (9.0, (45.0,)),
    4: (6.0, (45.0,)),
    5: (9.0, (45.0, -45.0)),
    6: (6.0, (45.0, -45.0)),
}

# On screen a tone is a skin colour, not hatching: hatching dense enough for a dark tone reads as a net
# or a fencing mask (issue 19). The pen still draws TONE_HATCHING, the one way a line can show a tone.
# One sRGB colour per Table 3.3.4 tone, from very light to very dark skin.
TONE_COLOURS: dict[int, str] = {
    1: "#f7dcc8",  # very light or white
    2: "#ecc3a2",  # light
    3: "#d4a07a",  # light intermediate
    4: "#b07a50",  # dark intermediate or olive
    5: "#7d4f31",  # dark or brown
    6: "#4b2e20",  # very dark or black
}


# Tones this dark get a light halo under the feature lines, so eyes and lips read on the skin.
HALO_FROM_TONE = 5
HALO = "#f4e9df"


def feature_layers(features: list[Stroke], tone: int | None, *, width: float, stroke: str = "#000000",
                   name: str = "") -> list[Layer]:
    """Feature lines over a skin colour: black, with a light halo below them on the darkest tones."""
    line = Layer(features, stroke=stroke, width=width, name=name)
    if tone is None or tone < HALO_FROM_TONE or not features:
        return [line]
    halo = Layer(features, stroke=HALO, width=width * 2.6, opacity=0.8, name=f"{name}-halo" if name else "")
    return [halo, line]


def tone_fill(tone: int | None, face_type: int) -> list[Stroke]:
    """The closed outline a tone's colour fills on screen (nothing for an unknown tone)."""
    return [] if tone is None else [outline_polygon(face_type).copy()]


# Zones the hatching leaves clear: (cx, cy, rx, ry), fixed so the tone never depends on a feature.
_CLEAR_ZONES: tuple[tuple[float, float, float, float], ...] = (
    (AXIS_X - 34, 110, 30, 26), (AXIS_X + 34, 110, 30, 26),    # brows and eyes
    (AXIS_X, 145, 26, 34),                                      # nose
    (AXIS_X, MOUTH_Y, 40, 18),                                  # mouth
)
_MARK_CLEARANCE = (15.0, 12.0)  # the zone left clear round a special mark, when there is one


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]


def _polygon_intervals(p0: np.ndarray, d: np.ndarray, polygon: np.ndarray) -> list[tuple[float, float]]:
    """Where the line p0 + t d runs inside the closed polygon: [(t0, t1), ...] (even-odd rule)."""
    a, b = polygon[:-1], polygon[1:]
    edge = b - a
    den = _cross(np.broadcast_to(d, edge.shape), edge)
    ok = np.abs(den) > 1e-12
    rel = a[ok] - p0
    t = _cross(rel, edge[ok]) / den[ok]
    u = _cross(rel, np.broadcast_to(d, rel.shape)) / den[ok]
    hits = np.sort(t[(u >= 0) & (u < 1)])
    return [(float(hits[k]), float(hits[k + 1])) for k in range(0, len(hits) - 1, 2)]


def _ellipse_interval(p0: np.ndarray, d: np.ndarray, zone) -> tuple[float, float] | None:
    cx, cy, rx, ry = zone
    qx, qy = (p0[0] - cx) / rx, (p0[1] - cy) / ry
    ex, ey = d[0] / rx, d[1] / ry
    a, b, c = ex * ex + ey * ey, 2 * (qx * ex + qy * ey), qx * qx + qy * qy - 1
    disc = b * b - 4 * a * c
    if disc <= 0:
        return None
    root = np.sqrt(disc)
    return (-b - root) / (2 * a), (-b + root) / (2 * a)


def _subtract(intervals: list[tuple[float, float]], cut: tuple[float, float]) -> list[tuple[float, float]]:
    out = []
    for t0, t1 in intervals:
        if cut[1] <= t0 or cut[0] >= t1:
            out.append((t0, t1))
            continue
        if cut[0] > t0:
            out.append((t0, cut[0]))
        if cut[1] < t1:
            out.append((cut[1], t1))
    return out


def tone_strokes(tone: int, face_type: int, special_mark: int = 1) -> list[Stroke]:
    """Hatching for a face tone inside a face type's outline, clear of the features and of the mark."""
    return [s.copy() for s in _tone_strokes(tone, face_type, special_mark)]


_HATCH_INSET = 3.0       # hatch lines stop this far (along the line) before the outline
_HATCH_MIN_LENGTH = 3.0  # shorter pieces are dropped


@lru_cache(maxsize=256)
def _tone_strokes(tone: int, face_type: int, special_mark: int) -> tuple[Stroke, ...]:
    spec = TONE_HATCHING[tone]
    if spec is None:
        return ()
    spacing, angles = spec
    zones = list(_CLEAR_ZONES)
    parts = vocab.special_mark_parts(special_mark)
    if parts is not None:
        zones.append((*MARK_SPOTS[parts[0]], *_MARK_CLEARANCE))
    polygon = outline_polygon(face_type)
    centre = np.array([AXIS_X, FRAME_HEIGHT / 2])
    reach = float(np.hypot(FRAME_WIDTH, FRAME_HEIGHT))
    strokes: list[Stroke] = []
    for angle in angles:
        direction = np.array([np.cos(np.radians(angle)), np.sin(np.radians(angle))])
        normal = np.array([-direction[1], direction[0]])
        offsets = np.arange(-reach / 2, reach / 2, spacing) + spacing / 2
        for k, offset in enumerate(offsets):
            p0 = centre + normal * offset
            pieces = [(t0 + _HATCH_INSET, t1 - _HATCH_INSET)
                      for t0, t1 in _polygon_intervals(p0, direction, polygon)]
            for zone in zones:
                cut = _ellipse_interval(p0, direction, zone)
                if cut is not None:
                    pieces = _subtract(pieces, cut)
            segments = [np.vstack([p0 + direction * t0, p0 + direction * t1])
                        for t0, t1 in pieces if t1 - t0 >= _HATCH_MIN_LENGTH]
            # alternate direction line by line, as a hand hatches (shorter pen-up moves)
            strokes.extend(seg[::-1] if k % 2 else seg for seg in segments)
    for stroke in strokes:
        stroke.setflags(write=False)
    return tuple(strokes)


# --------------------------------------------------------------------------------------------
# Eyes (Figure 3.3.5): drawn for the viewer's right eye, mirrored for the left.
# --------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class _Eye:
    inner: float = 18.0        # inner corner distance from the axis
    width: float = 28.0
    upper: float = 7.0         # upper lid height above the corner line
    lower: float = 4.5         # lower lid depth below it
    tilt: float = 0.0          # outer corner offset in y (negative = up)
    iris: float = 5.6
    iris_dy: float = 0.5       # iris centre below the corner line (covered by the upper lid)
    crease: float | None = 4.0  # crease line this far above the lid, None = no crease


def _lid(p_in, p_out, height: float, peak: float) -> Stroke:
    """A lid curve from inner to outer corner bulging by `height` (negative = up), fuller at `peak`."""
    p_in, p_out = np.asarray(p_in, float), np.asarray(p_out, float)
    span = p_out - p_in
    c1 = p_in + span * (peak * 0.6) + np.array([0, height * 1.25])
    c2 = p_in + span * (peak + (1 - peak) * 0.55) + np.array([0, height * 1.25])
    return bezier(p_in, c1, c2, p_out, 28)


def _lid_y(lid: Stroke, x: np.ndarray) -> np.ndarray:
    order = np.argsort(lid[:, 0])
    return np.interp(x, lid[order, 0], lid[order, 1], left=np.nan, right=np.nan)


def _eye_right(e: _Eye, *, extras: str = "") -> list[Stroke]:
    x_in = AXIS_X + e.inner
    x_out = x_in + e.width
    p_in = np.array([x_in, EYE_Y])
    p_out = np.array([x_out, EYE_Y + e.tilt])
    upper = _lid(p_in, p_out, -e.upper, 0.42)
    lower = _lid(p_in, p_out, e.lower, 0.55)
    fold = None
    if extras == "hooded":
        # the fold of skin hangs from above the inner corner over the outer part of the lid, past the corner
        fold = bezier(p_in + [3, -6.0], p_in + [e.width * 0.45, -9.5],
                      p_out + [-3, -5.0], p_out + [3.5, 1.8], 28)
    strokes: list[Stroke] = []
    centre = np.array([x_in + e.width * 0.5, EYE_Y + e.tilt * 0.5 + e.iris_dy])
    circle = ellipse(centre[0], centre[1], e.iris, e.iris, 60)
    top = _lid_y(upper, circle[:, 0])
    if fold is not None:
        top = np.fmax(top, _lid_y(fold, circle[:, 0]) + 1.0)
    bottom = _lid_y(lower, circle[:, 0])
    visible = (circle[:, 1] > top + 0.3) & (circle[:, 1] < bottom - 0.3)
    # start the circle at a hidden point so the visible arcs come out whole
    hidden = np.flatnonzero(~visible)
    if len(hidden):
        shift = int(hidden[0])
        circle, visible = np.roll(circle[:-1], -shift, axis=0), np.roll(visible[:-1], -shift)
        strokes.extend(split_where(circle, visible))
    else:
        strokes.append(circle)
    strokes.append(spiral(centre[0], centre[1], e.iris * 0.42, 0.6))
    if fold is not None:
        # the lid shows only where the fold does not cover it
        lid_visible = upper[:, 1] > _lid_y(fold, upper[:, 0]) + 0.8
        strokes.extend(split_where(upper, np.nan_to_num(lid_visible, nan=True).astype(bool)))
        strokes.append(fold)
    else:
        strokes.append(upper)
    strokes.append(lower)
    if e.crease is not None:
        # the crease follows the upper lid, a little above it, over its middle part
        k0, k1 = int(len(upper) * 0.15), int(len(upper) * 0.92)
        crease = upper[k0:k1] + np.array([0.0, -e.crease])
        crease[:, 1] -= np.sin(np.linspace(0, np.pi, len(crease))) * 1.0
        strokes.append(crease)
    if extras == "deep":
        # heavy brow-bone shadow: a double socket arc close above the eye, and a shadowed inner corner
        strokes.append(_lid(p_in + [-3, -4], p_out + [4, -3], -e.upper - 6.0, 0.4))
        strokes.append(_lid(p_in + [-1, -6], p_out + [1, -5.5], -e.upper - 7.5, 0.4))
        for k in range(3):
            strokes.append(np.array([[x_in - 2.5 - k * 1.6, EYE_Y - 7 + k * 2.5],
                                     [x_in - 1.0 - k * 1.6, EYE_Y - 1 + k * 2.5]]))
        strokes.append(_lid(p_in + [2, 3], p_out + [-1, 3], e.lower + 2.5, 0.55))
    if extras == "protruding":
        # the bulging lid: a round crease following the eyeball, and bags under the lower lid
        strokes.append(arc(centre[0], centre[1] + 1, e.width * 0.52, e.upper + 5.5, 200, 340, 30))
        strokes.append(_lid(p_in + [3, 3.5], p_out + [-3, 3], e.lower + 3.5, 0.5))
    if extras == "upturned":
        # the kick at the outer corner
        strokes.append(np.array([p_out, p_out + [4.5, -3.2]]))
    if extras == "downturned":
        strokes.append(np.array([p_out + [-1, 0.5], p_out + [3.5, 3.0]]))
    return strokes


_EYES: dict[int | None, tuple[_Eye, str]] = {
    None: (_Eye(), ""),
    1: (_Eye(width=30, upper=7.5, lower=5.0, iris=6.0, crease=None), "deep"),          # Deep set
    2: (_Eye(width=28, upper=4.2, lower=3.6, tilt=-1.0, iris=5.4, iris_dy=1.6,
             crease=None), ""),                                                      # Monolid
    3: (_Eye(upper=6.0, lower=4.5, iris=5.6, iris_dy=1.2, crease=None), "hooded"),    # Hooded
    4: (_Eye(width=28, upper=9.0, lower=7.0, iris=5.6, iris_dy=0.0, crease=None),
        "protruding"),                                                               # Protruding
    5: (_Eye(upper=6.5, lower=4.0, tilt=-5.0, crease=3.5), "upturned"),              # Upturned
    6: (_Eye(upper=6.5, lower=4.0, tilt=5.0, crease=3.5), "downturned"),             # Downturned
    7: (_Eye(inner=10.0, width=26.0), ""),                                           # Close set
    8: (_Eye(inner=27.0, width=26.0), ""),                                           # Wide set
}


def _pair(right: list[Stroke]) -> list[Stroke]:
    return [mirror_x(s, AXIS_X) for s in right] + right


def eye_strokes(code: int | None) -> list[Stroke]:
    spec, extras = _EYES[code]
    return _pair(_eye_right(spec, extras=extras))


# --------------------------------------------------------------------------------------------
# Eyebrows (Figure 3.3.6): a centre line and a thickness profile, drawn as a closed tapered shape.
# --------------------------------------------------------------------------------------------

_BROW_INNER = 12.0
_BROW_OUTER = 52.0


def _brow_shape(centre: Stroke, thickness: np.ndarray) -> list[Stroke]:
    """A tapered closed shape round a centre line: rounded head at the inner end, pointed tail."""
    tangent = np.gradient(centre, axis=0)
    tangent /= np.maximum(np.linalg.norm(tangent, axis=1, keepdims=True), 1e-9)
    normal = np.column_stack([tangent[:, 1], -tangent[:, 0]])  # points up for a left-to-right line
    top = centre + normal * (thickness[:, None] * 0.6)
    bottom = centre - normal * (thickness[:, None] * 0.4)
    head = bezier(top[0], top[0] - tangent[0] * thickness[0] * 0.7,
                  bottom[0] - tangent[0] * thickness[0] * 0.5, bottom[0], 8)
    ring = np.vstack([bottom, top[::-1], head[1:]])
    mid = centre[2:-4] + normal[2:-4] * (thickness[2:-4, None] * 0.1)
    return [ring, mid]


def _brow_from(points_t: list[tuple[float, float]], thickness: list[tuple[float, float]],
               *, smooth: bool = True) -> list[Stroke]:
    xs = AXIS_X + _BROW_INNER + np.array([t for t, _ in points_t]) * (_BROW_OUTER - _BROW_INNER)
    ys = BROW_Y + np.array([y for _, y in points_t])
    pts = np.column_stack([xs, ys])
    if smooth:
        centre = catmull_rom(pts, samples=12)
    else:
        centre = np.vstack([np.linspace(a, b, 14, endpoint=False) for a, b in zip(pts[:-1], pts[1:])]
                           + [pts[-1:]])
    s = np.linspace(0, 1, len(centre))
    w = np.interp(s, [t for t, _ in thickness], [v for _, v in thickness])
    return _brow_shape(centre, w)


def _eyebrow_right(code: int | None) -> list[Stroke]:
    if code == 1:  # Round: a smooth arch, the tail ending above the start
        return _brow_from([(0, 0), (0.25, -5.5), (0.55, -8.5), (0.8, -7.5), (1, -4.0)],
                          [(0, 5.0), (0.5, 4.2), (1, 0.6)])
    if code == 2:  # Hard angled: straight rise to a sharp peak, straight fall, thinner after the peak
        return _brow_from([(0, 0), (0.65, -10.0), (1, -3.0)],
                          [(0, 5.5), (0.65, 5.0), (0.7, 3.2), (1, 0.6)], smooth=False)
    if code == 3:  # Soft angled: like hard angled but a rounded peak and a wider first half
        return _brow_from([(0, 0), (0.3, -4.6), (0.6, -8.8), (0.7, -8.7), (0.85, -6.0), (1, -3.0)],
                          [(0, 7.0), (0.5, 6.2), (0.75, 3.8), (1, 0.6)])
    if code == 4:  # S-shaped: a dip at the head, a rise to a high arch, a falling tail that flicks out
        return _brow_from([(0, -0.5), (0.12, 0.8), (0.3, -1.8), (0.55, -7.5), (0.75, -7.8), (0.9, -5.0),
                           (1, -4.2)],
                          [(0, 5.2), (0.55, 4.8), (1, 0.6)])
    if code == 5:  # Flat: almost straight and level
        return _brow_from([(0, 0), (0.5, -1.5), (1, -1.5)], [(0, 5.0), (0.7, 4.2), (1, 1.6)])
    if code is None:  # neutral: a gentle arch
        return _brow_from([(0, 0), (0.6, -5.0), (1, -2.5)], [(0, 4.6), (0.6, 3.8), (1, 0.6)])
    raise KeyError(code)


def eyebrow_strokes(code: int | None) -> list[Stroke]:
    return _pair(_eyebrow_right(code))


# --------------------------------------------------------------------------------------------
# Lips (Figure 3.3.7).
# --------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class _Lips:
    half_width: float
    upper: float
    lower: float
    bow: float = 1.6          # depth of the cupid's bow dip
    roundness: float = 0.0    # 0 = almond, 1 = round outline


_LIPS: dict[int, _Lips] = {
    1: _Lips(25, 9.5, 4.0, bow=2.2),            # Heavy upper
    2: _Lips(25, 3.8, 10.5, bow=1.2),           # Heavy lower
    3: _Lips(24, 2.4, 2.8, bow=0.8),            # Thin
    4: _Lips(32, 5.5, 6.5, bow=1.6),            # Wide
    5: _Lips(15, 6.5, 7.5, bow=1.4, roundness=1.0),  # Round
    6: _Lips(25, 6.5, 8.0, bow=1.8),            # Full
}


def lip_strokes(code: int | None) -> list[Stroke]:
    lips = _LIPS[DEFAULT_CODES["lip"] if code is None else code]
    w, hu, hl, y = lips.half_width, lips.upper, lips.lower, MOUTH_Y
    r = lips.roundness
    left, right = (AXIS_X - w, y), (AXIS_X + w, y)
    peak = 0.30 + 0.1 * r
    upper_pts = [left, (AXIS_X - w * (0.75 - 0.15 * r), y - hu * (0.55 + 0.3 * r)),
                 (AXIS_X - w * peak, y - hu), (AXIS_X, y - hu + lips.bow),
                 (AXIS_X + w * peak, y - hu), (AXIS_X + w * (0.75 - 0.15 * r), y - hu * (0.55 + 0.3 * r)),
                 right]
    lower_pts = [left, (AXIS_X - w * (0.7 - 0.1 * r), y + hl * (0.65 + 0.25 * r)), (AXIS_X, y + hl),
                 (AXIS_X + w * (0.7 - 0.1 * r), y + hl * (0.65 + 0.25 * r)), right]
    line_pts = [(AXIS_X - w + 1.0, y + 0.2), (AXIS_X - w * 0.45, y + 0.6), (AXIS_X - w * 0.12, y - 0.4),
                (AXIS_X, y + 0.5), (AXIS_X + w * 0.12, y - 0.4), (AXIS_X + w * 0.45, y + 0.6),
                (AXIS_X + w - 1.0, y + 0.2)]
    strokes = [catmull_rom(upper_pts, samples=8), catmull_rom(lower_pts, samples=10),
               catmull_rom(line_pts, samples=6)]
    # small corner ticks, and a shading hint under the lower lip for the fuller lips
    strokes.append(np.array([[AXIS_X - w - 2.0, y - 1.0], [AXIS_X - w + 0.5, y + 0.4]]))
    strokes.append(np.array([[AXIS_X + w + 2.0, y - 1.0], [AXIS_X + w - 0.5, y + 0.4]]))
    if hl >= 6:
        strokes.append(arc(AXIS_X, y + hl + 1.0, w * 0.35, 2.2, 20, 160, 12))
    return strokes


# --------------------------------------------------------------------------------------------
# Noses (Figure 3.3.8).
# --------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class _Nose:
    top: float = 124.0          # where the bridge line starts
    tip_y: float = 163.0        # lowest point of the tip
    tip_r: float = 5.0          # tip (lobule) radius
    wing: float = 15.0          # nostril wing (ala) distance from the axis
    wing_r: float = 5.0
    bridge: tuple[tuple[float, float], ...] = ((0.0, 0.0), (1.0, 0.0))  # (t, outward bulge)
    hook: float = 0.0           # tip dropping below the nostrils
    upturn: float = 0.0         # nostrils shown, tip lifted
    pointed: bool = False
    right_hint: float = 0.35    # length share of the faint right bridge line


def nose_strokes(code: int | None) -> list[Stroke]:
    n = _NOSES[code]
    strokes: list[Stroke] = []
    tip = np.array([AXIS_X, n.tip_y])
    # left bridge side line: from under the brow down to the top of the left wing; its sideways bulge
    # (to the viewer's left) draws the bridge's profile: a bump, a hook, a wave or a straight line
    wing_y = n.tip_y - n.wing_r * 0.9 - n.upturn * 0.5
    x0, y0 = AXIS_X - 6.5, n.top
    x1, y1 = AXIS_X - n.wing + n.wing_r * 0.45, wing_y - n.wing_r * 1.05
    profile = catmull_rom([(t * 100, b) for t, b in n.bridge], samples=12)
    t = np.linspace(0, 1, 48)
    bulge = np.interp(t * 100, profile[:, 0], profile[:, 1])
    xs = x0 + (x1 - x0) * t ** 1.6 - bulge
    ys = y0 + (y1 - y0) * t
    strokes.append(np.column_stack([xs, ys]))
    if n.right_hint > 0:
        k = int(len(t) * n.right_hint)
        straight = x0 + (x1 - x0) * t[:k] ** 1.6  # the far side shows no profile, only the bridge width
        strokes.append(np.column_stack([2 * AXIS_X - straight + 1.0, ys[:k]]))
    # tip: a round lobule, or a narrow V for a pointed tip; a hooked tip hangs below the wings
    if n.pointed:
        strokes.append(catmull_rom([(AXIS_X - n.tip_r, n.tip_y - n.tip_r * 1.2),
                                    (AXIS_X - n.tip_r * 0.3, n.tip_y - 0.6), (AXIS_X, n.tip_y + n.hook),
                                    (AXIS_X + n.tip_r * 0.3, n.tip_y - 0.6),
                                    (AXIS_X + n.tip_r, n.tip_y - n.tip_r * 1.2)], samples=8))
    elif n.hook > 0:
        strokes.append(catmull_rom([(AXIS_X - n.tip_r, n.tip_y - n.tip_r),
                                    (AXIS_X - n.tip_r * 0.55, n.tip_y + n.hook * 0.6),
                                    (AXIS_X, n.tip_y + n.hook),
                                    (AXIS_X + n.tip_r * 0.55, n.tip_y + n.hook * 0.6),
                                    (AXIS_X + n.tip_r, n.tip_y - n.tip_r)], samples=8))
    else:
        strokes.append(arc(tip[0], tip[1] - n.tip_r, n.tip_r, n.tip_r, 160, 20, 24))
    # nostril wings (alae) and nostril openings
    for side in (-1, 1):
        cx = AXIS_X + side * n.wing
        # each wing curls round its outer side, from above to below the nostril (y down: 90 deg = down)
        if side < 0:
            strokes.append(arc(cx, wing_y, n.wing_r, n.wing_r * 1.1, 260, 90, 20))
        else:
            strokes.append(arc(cx, wing_y, n.wing_r, n.wing_r * 1.1, -80, 90, 20))
        nx = AXIS_X + side * (n.tip_r + (n.wing - n.tip_r) * 0.45)
        ny = n.tip_y - 1.0 - n.upturn * 0.3
        opening = arc(nx, ny, (n.wing - n.tip_r) * 0.38 + n.upturn * 0.35, 1.6 + n.upturn * 0.6,
                      190, 350, 14)
        strokes.append(opening)
    return strokes


_NOSES: dict[int | None, _Nose] = {
    None: _Nose(bridge=((0, 0), (0.5, 0.8), (1, 0))),
    1: _Nose(top=118, tip_y=166, tip_r=5.5, wing=15.5,                         # Roman: high bridge
             bridge=((0, 0), (0.3, 3.2), (0.5, 4.6), (0.75, 2.5), (1, 0)), hook=1.5),  # with a bump
    2: _Nose(top=132, tip_y=158, tip_r=4.6, wing=12.5, wing_r=4.2, upturn=3.5,  # Monroe: small,
             bridge=((0, 0), (0.6, -1.6), (1, 0)), right_hint=0.0),              # upturned, round
    3: _Nose(top=140, tip_y=163, tip_r=7.0, wing=22.0, wing_r=6.5,              # Flat: low, broad,
             bridge=((0, 0), (1, 0)), right_hint=0.0),                           # wide nostrils
    4: _Nose(top=118, tip_y=167, tip_r=5.0, wing=15.0,                          # Hooked: convex
             bridge=((0, 0), (0.4, 2.0), (0.7, 4.6), (0.9, 3.0), (1, 0)), hook=6.5),  # bridge, tip down
    5: _Nose(top=112, tip_y=164, tip_r=4.6, wing=13.5, wing_r=4.4,              # Greek: perfectly
             bridge=((0, 0), (1, 0)), right_hint=0.6),                           # straight from brow
    6: _Nose(top=118, tip_y=172, tip_r=8.0, wing=22.0, wing_r=7.0,              # Big
             bridge=((0, 0), (0.5, 2.0), (1, 0))),
    7: _Nose(top=134, tip_y=156, tip_r=3.6, wing=10.0, wing_r=3.4,              # Small
             bridge=((0, 0), (1, 0)), right_hint=0.0),
    8: _Nose(top=116, tip_y=168, tip_r=4.6, wing=13.5, wing_r=4.6,              # Sean Penn: long,
             bridge=((0, 0), (0.15, 2.8), (0.3, 0.4), (1, 0)), hook=2.5, pointed=True),  # top bump
    9: _Nose(top=118, tip_y=165, tip_r=5.0, wing=15.0,                          # Wavy: S-wave
             bridge=((0, 0), (0.22, 3.2), (0.45, -1.4), (0.7, 3.2), (0.9, 1.0), (1, 0))),
}


# --------------------------------------------------------------------------------------------
# Special marks (Table 3.3.9, Figure 3.3.9).
# --------------------------------------------------------------------------------------------

MARK_SPOTS: dict[int, tuple[float, float]] = {
    1: (AXIS_X - 32, 68.0),   # upper left, as seen by the viewer
    2: (AXIS_X + 32, 68.0),   # upper right
    3: (AXIS_X - 35, 168.0),  # lower left
    4: (AXIS_X + 35, 168.0),  # lower right
}


def _mole(x: float, y: float) -> list[Stroke]:
    return [spiral(x, y, 3.0, 0.55)]


def _cut(x: float, y: float) -> list[Stroke]:
    direction = np.array([np.cos(np.radians(-35)), np.sin(np.radians(-35))])
    normal = np.array([-direction[1], direction[0]])
    centre = np.array([x, y])
    strokes = [np.vstack([centre - direction * 11, centre + direction * 11])]
    for s in np.linspace(-7.5, 7.5, 4):
        mid = centre + direction * s
        strokes.append(np.vstack([mid - normal * 3.2, mid + normal * 3.2]))
    return strokes


def _birthmark(x: float, y: float) -> list[Stroke]:
    a = np.linspace(0, 2 * np.pi, 73)
    r = 1 + 0.22 * np.sin(3 * a + 0.7) + 0.12 * np.sin(5 * a + 2.1) + 0.08 * np.cos(7 * a)
    blob = np.column_stack([x + 9.5 * r * np.cos(a), y + 6.5 * r * np.sin(a)])
    strokes: list[Stroke] = [blob]
    inside = np.array([[x - 7, y - 2], [x - 2, y - 6], [x - 8, y + 2], [x + 2, y - 5],
                       [x - 6, y + 5], [x + 6, y - 4], [x - 1, y + 5], [x + 7, y + 1]])
    for i in range(0, len(inside), 2):
        strokes.append(inside[i:i + 2])
    return strokes


def mark_strokes(code: int) -> list[Stroke]:
    parts = vocab.special_mark_parts(code)
    if parts is None:
        return []
    quadrant, kind = parts
    x, y = MARK_SPOTS[quadrant]
    return {"M": _mole, "C": _cut, "B": _birthmark}[kind](x, y)


# --------------------------------------------------------------------------------------------
# Public API.
# --------------------------------------------------------------------------------------------

def _check_code(attribute_key: str, code: int | None) -> int | None:
    if attribute_key not in DEFAULT_CODES:
        raise KeyError(f"{attribute_key!r} is not a facial attribute; facial attributes: "
                       f"{', '.join(DEFAULT_CODES)}")
    if code is None:
        return None
    normalized = vocab.normalize_value(attribute_key, code)
    return normalized  # type: ignore[return-value]


def feature_strokes(attribute_key: str, code: int | None, face_type: int, special_mark: int) -> list[Stroke]:
    """One feature's strokes, codes already checked; the face type and mark only matter for the tone."""
    if code is None:
        code = DEFAULT_CODES[attribute_key]
    if attribute_key == "face_type":
        return [outline_polygon(code).copy()]
    if attribute_key == "face_tone":
        return tone_strokes(code, face_type, special_mark)
    if attribute_key == "eye_shape":
        return eye_strokes(code)
    if attribute_key == "eyebrow":
        return eyebrow_strokes(code)
    if attribute_key == "lip":
        return lip_strokes(code)
    if attribute_key == "nose":
        return nose_strokes(code)
    if attribute_key == "special_mark":
        return mark_strokes(code)
    raise KeyError(attribute_key)


def prototype_strokes(attribute_key: str, code: int | None, *, face_type: int | None = None,
                      special_mark: int | None = None) -> list[Stroke]:
    """The strokes of one prototype, in the face frame. ``code=None`` is the neutral default.

    ``face_type`` and ``special_mark`` only matter for ``face_tone``: the hatching is clipped to that
    outline (default the oval) and leaves that mark's spot clear (default no mark). Raises
    ``KeyError`` for a non-facial attribute and ``VocabularyError`` for a code outside the domain.
    Empty for tone 1 and for special mark 1 (nothing to draw).
    """
    code = _check_code(attribute_key, code)
    outline = DEFAULT_CODES["face_type"] if face_type is None else _check_code("face_type", face_type)
    mark = (DEFAULT_CODES["special_mark"] if special_mark is None
            else _check_code("special_mark", special_mark))
    return [s.copy() for s in feature_strokes(attribute_key, code, outline, mark)]  # type: ignore[arg-type]


def prototype_label(attribute_key: str, code: int | None) -> str:
    """What the prototype shows, in words, from the vocabulary (or the neutral default's name)."""
    attribute = vocab.BY_KEY[attribute_key]
    if code is None:
        default = DEFAULT_CODES[attribute_key]
        if attribute_key in NEUTRAL_LABELS:
            return f"{attribute.label}: {NEUTRAL_LABELS[attribute_key]} (not given)"
        return f"{attribute.label}: {attribute.values[default]} (default, not given)"
    return f"{attribute.label} {code}: {attribute.values[code]}"


CONTEXT_GREY = "#b4b4b4"
CONTEXT_STROKE = "#3a3a3a"  # the features drawn over a skin swatch: dark enough to read on any tone


def prototype_svg(attribute_key: str, code: int | None, *, size: int = 240, context: bool = True) -> str:
    """The console's numbered picture of one prototype, as a standalone SVG ``size`` pixels wide.

    With ``context`` the other features of the neutral face are drawn faintly around it (the
    outline around a tone's hatching, the features inside an outline). The view is the whole face
    for outlines, tones and marks and a close-up for eyes, brows, noses and lips (``VIEW_BOXES``).
    """
    strokes = prototype_strokes(attribute_key, code)
    code = _check_code(attribute_key, code)
    view = VIEW_BOXES[attribute_key]
    layers = []
    if attribute_key == "face_tone":
        # A skin swatch: the neutral face filled with the tone's colour (the hatching is the pen's).
        strokes = tone_fill(code, DEFAULT_CODES["face_type"])  # type: ignore[arg-type]
        layers.append(Layer(strokes, width=1.1, fill=TONE_COLOURS.get(code or 0, "none"), name=attribute_key))
        strokes = []
    if context:
        around = [s for key in FEATURE_ORDER if key not in (attribute_key, "face_tone")
                  for s in feature_strokes(key, None, DEFAULT_CODES["face_type"],
                                           DEFAULT_CODES["special_mark"])]
        if attribute_key == "face_tone":
            layers.extend(feature_layers(around, code, width=0.7, stroke=CONTEXT_STROKE, name="context"))
        else:
            layers.append(Layer(around, stroke=CONTEXT_GREY, width=0.7, name="context"))
    # Close-ups (eyes, brows, nose, lips) are drawn with a bolder line: at 1 unit in a 90-150 unit
    # view they were thin and pale at the console's card size.
    width = 2.4 if attribute_key == "special_mark" else 1.1 if view[2] >= FRAME_WIDTH else 2.0
    if strokes:
        layers.append(Layer(strokes, width=width, name=attribute_key))
    height = int(round(size * view[3] / view[2]))
    return svg_document(layers, view_box=view, title=prototype_label(attribute_key, code),
                        width=f"{int(size)}", height=f"{height}")
