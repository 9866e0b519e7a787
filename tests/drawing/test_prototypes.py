"""The prototype library: every attribute value drawn, in the face frame, with the geometry its name says."""

from __future__ import annotations

import itertools
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from app import vocabulary as vocab
from app.drawing import prototypes as P
from app.drawing.geometry import points_in_polygon, total_length

SVG = "{http://www.w3.org/2000/svg}"
# the lightest tone and "no mark" draw nothing, and so do their defaults for an unknown answer
EMPTY_BY_DESIGN = {("face_tone", 1), ("special_mark", 1), ("face_tone", None), ("special_mark", None)}


def all_values():
    for key in P.FEATURE_ORDER:
        for code in [None, *vocab.BY_KEY[key].codes]:
            yield key, code


def points(strokes):
    return np.vstack(strokes)


def test_feature_order_covers_every_facial_attribute():
    assert set(P.FEATURE_ORDER) == set(vocab.FACIAL_KEYS)


@pytest.mark.parametrize("key,code", list(all_values()))
def test_every_value_has_strokes_inside_the_face_frame(key, code):
    strokes = P.prototype_strokes(key, code)
    if (key, code) in EMPTY_BY_DESIGN:
        assert strokes == []
        return
    assert strokes, f"{key} {code} draws nothing"
    for s in strokes:
        assert s.ndim == 2 and s.shape[1] == 2 and len(s) >= 2
        assert np.all(np.isfinite(s))
    p = points(strokes)
    assert p[:, 0].min() >= 0 and p[:, 0].max() <= P.FRAME_WIDTH
    assert p[:, 1].min() >= 0 and p[:, 1].max() <= P.FRAME_HEIGHT


@pytest.mark.parametrize("key", P.FEATURE_ORDER)
def test_values_of_one_attribute_draw_different_pictures(key):
    drawings = {}
    for code in vocab.BY_KEY[key].codes:
        strokes = P.prototype_strokes(key, code)
        drawings[code] = np.round(points(strokes), 3) if strokes else np.zeros((0, 2))
    for a, b in itertools.combinations(drawings, 2):
        same = drawings[a].shape == drawings[b].shape and np.array_equal(drawings[a], drawings[b])
        assert not same, f"{key} {a} and {b} draw the same picture"


@pytest.mark.parametrize("face_type", vocab.FACE_TYPE.codes)
@pytest.mark.parametrize("key", ["eye_shape", "eyebrow", "nose", "lip", "special_mark"])
def test_features_fit_inside_every_outline(face_type, key):
    outline = P.outline_polygon(face_type)
    for code in [None, *vocab.BY_KEY[key].codes]:
        strokes = P.prototype_strokes(key, code)
        if not strokes:
            continue
        inside = points_in_polygon(points(strokes), outline)
        assert inside.all(), f"{key} {code} pokes out of face type {face_type}"


def _half_width(face_type: int, y: float) -> float:
    """Half the outline's width at height y: where the horizontal line meets its right side."""
    ring = P.outline_polygon(face_type)
    a, b = ring[:-1], ring[1:]
    crossing = (a[:, 1] - y) * (b[:, 1] - y) <= 0
    a, b = a[crossing], b[crossing]
    t = (y - a[:, 1]) / np.where(b[:, 1] == a[:, 1], 1, b[:, 1] - a[:, 1])
    return float((a[:, 0] + t * (b[:, 0] - a[:, 0])).max() - P.AXIS_X)


def _extent(face_type: int) -> tuple[float, float]:
    ring = P.outline_polygon(face_type)
    return float(np.ptp(ring[:, 0])), float(np.ptp(ring[:, 1]))


def test_face_types_have_the_proportions_their_names_say():
    ratio = {code: _extent(code)[1] / _extent(code)[0] for code in vocab.FACE_TYPE.codes}
    oblong, rectangle, round_, oval, square, diamond, inverted, triangle = (ratio[c] for c in range(1, 9))
    # long faces are longer than oval, round and square ones are about as wide as long
    assert oblong > oval > round_ and oblong > 1.8
    assert rectangle > square and rectangle > 1.5
    assert round_ < 1.3 and square < 1.3
    # the oblong is the narrowest face
    assert _extent(1)[0] == min(_extent(c)[0] for c in vocab.FACE_TYPE.codes)
    # diamond: widest at the cheekbones, narrow forehead and chin
    cheek = _half_width(6, 122)
    assert cheek > 1.6 * _half_width(6, 40) and cheek > 1.6 * _half_width(6, 220)
    # inverted triangle: wide forehead, narrow chin; triangle: the reverse
    assert _half_width(7, 50) > 2 * _half_width(7, 225)
    assert _half_width(8, 205) > 1.4 * _half_width(8, 40)
    # square and rectangle keep straight sides: the same width at eye line and jaw
    for code in (2, 5):
        assert abs(_half_width(code, 118) - _half_width(code, 200)) < 2


def test_round_outline_has_no_corners_and_square_has_four():
    def sharp_turns(code):
        ring = P.outline_polygon(code)
        d = np.diff(ring, axis=0)
        heading = np.unwrap(np.arctan2(d[:, 1], d[:, 0]))
        # turning over any 35-unit stretch of outline
        length = np.r_[0, np.cumsum(np.hypot(*d.T))]
        turns = []
        for i in range(len(heading)):
            j = np.searchsorted(length, length[i] + 35)
            if j < len(heading):
                turns.append(abs(heading[j] - heading[i]))
        return np.array(turns)
    assert sharp_turns(3).max() < np.radians(45)        # round: gentle everywhere
    assert sharp_turns(5).max() > np.radians(75)        # square: real corners


def _eye_gap(code):
    """Distance of the pupils (the small spiral strokes) from the face's axis."""
    pupils = [s for s in P.prototype_strokes("eye_shape", code) if len(s) > 20 and np.ptp(s, axis=0).max() < 6]
    assert len(pupils) == 2
    return float(np.mean([abs(s[:, 0].mean() - P.AXIS_X) for s in pupils]))


def test_close_set_eyes_are_closer_and_wide_set_farther_than_the_others():
    others = [_eye_gap(code) for code in (None, 1, 2, 3, 4, 5, 6)]
    assert _eye_gap(7) < min(others) - 4
    assert _eye_gap(8) > max(others) + 4


def test_upturned_and_downturned_eyes_tilt_opposite_ways():
    def outer_corner_rise(code):
        right = [s for s in P.prototype_strokes("eye_shape", code) if s[:, 0].min() > P.AXIS_X]
        p = points(right)
        inner = p[np.argmin(p[:, 0])]
        outer = p[np.argmax(p[:, 0])]
        return inner[1] - outer[1]  # y down: positive = outer corner higher
    assert outer_corner_rise(5) > 2
    assert outer_corner_rise(6) < -2


def test_eyes_and_brows_are_mirror_pairs():
    for key in ("eye_shape", "eyebrow"):
        for code in [None, *vocab.BY_KEY[key].codes]:
            p = points(P.prototype_strokes(key, code))
            left = np.sort(np.round(2 * P.AXIS_X - p[p[:, 0] < P.AXIS_X][:, 0], 6))
            right = np.sort(np.round(p[p[:, 0] > P.AXIS_X][:, 0], 6))
            assert np.allclose(left, right), (key, code)


def test_wide_lips_are_widest_and_round_lips_narrowest():
    width = {code: float(np.ptp(points(P.prototype_strokes("lip", code))[:, 0])) for code in vocab.LIP.codes}
    assert max(width, key=width.get) == 4
    assert min(width, key=width.get) == 5


def test_heavy_upper_and_heavy_lower_lips():
    def heights(code):
        p = points(P.prototype_strokes("lip", code))
        return P.MOUTH_Y - p[:, 1].min(), p[:, 1].max() - P.MOUTH_Y
    up, low = heights(1)
    assert up > 1.5 * low
    up, low = heights(2)
    assert low > 1.5 * up
    thin = sum(heights(3))
    assert all(thin < sum(heights(c)) for c in (1, 2, 4, 5, 6))


def test_big_nose_is_larger_than_small_nose():
    def box(code):
        p = points(P.prototype_strokes("nose", code))
        return np.ptp(p[:, 0]) * np.ptp(p[:, 1])
    assert box(6) > 2 * box(7)
    assert box(6) == max(box(c) for c in vocab.NOSE.codes)
    assert box(7) == min(box(c) for c in vocab.NOSE.codes)


def test_hooked_nose_tip_hangs_below_its_wings():
    def drop(code):
        p = points(P.prototype_strokes("nose", code))
        near_axis = p[np.abs(p[:, 0] - P.AXIS_X) < 2]
        return near_axis[:, 1].max()
    assert drop(4) > drop(5) + 3


def test_tone_ink_grows_with_darkness():
    for face_type in vocab.FACE_TYPE.codes:
        ink = [total_length(P.prototype_strokes("face_tone", tone, face_type=face_type))
               for tone in vocab.FACE_TONE.codes]
        assert ink[0] == 0
        assert all(a < b for a, b in zip(ink, ink[1:])), (face_type, ink)


def test_tone_hatching_stays_inside_its_outline():
    for face_type in vocab.FACE_TYPE.codes:
        strokes = P.prototype_strokes("face_tone", 6, face_type=face_type)
        assert points_in_polygon(points(strokes), P.outline_polygon(face_type)).all()


@pytest.mark.parametrize("code", range(2, 14))
def test_special_marks_sit_in_their_quadrant_and_look_like_their_kind(code):
    quadrant, kind = vocab.special_mark_parts(code)
    strokes = P.prototype_strokes("special_mark", code)
    centre = points(strokes).mean(axis=0)
    assert (centre[0] < P.AXIS_X) == (quadrant in (1, 3))      # 1, 3 on the viewer's left
    assert (centre[1] < P.NOSE_SPLIT_Y) == (quadrant in (1, 2))  # 1, 2 above the nose
    extent = np.ptp(points(strokes), axis=0)
    if kind == "M":
        assert len(strokes) == 1 and extent.max() < 8            # a small dot
    elif kind == "C":
        assert len(strokes) >= 4 and extent.max() > 15           # a line with stitches
    else:
        blob = strokes[0]
        assert np.allclose(blob[0], blob[-1]) and extent.max() > 15  # a closed patch


def test_hatching_leaves_the_chosen_mark_clear():
    hatching = points(P.prototype_strokes("face_tone", 6, special_mark=4))
    spot = np.array(P.MARK_SPOTS[4])
    assert np.hypot(*(hatching - spot).T).min() > 8


def test_bad_codes_and_keys_are_refused():
    with pytest.raises(vocab.VocabularyError):
        P.prototype_strokes("nose", 10)
    with pytest.raises(vocab.VocabularyError):
        P.prototype_strokes("eye_shape", 9)
    with pytest.raises(KeyError):
        P.prototype_strokes("gender", "M")


@pytest.mark.parametrize("key,code", list(all_values()))
@pytest.mark.parametrize("context", [True, False])
def test_prototype_svg_is_a_standalone_titled_picture(key, code, context):
    text = P.prototype_svg(key, code, size=200, context=context)
    root = ET.fromstring(text)
    assert root.tag == f"{SVG}svg"
    assert len(root.get("viewBox").split()) == 4
    assert root.get("width") == "200"
    title = root.find(f"{SVG}title").text
    if code is not None:
        assert vocab.BY_KEY[key].values[code] in title and str(code) in title
    else:
        assert "not given" in title
    assert "<script" not in text.lower() and "href" not in text.lower() and "url(" not in text.lower()
    for element in root.iter():
        assert element.tag in {f"{SVG}svg", f"{SVG}title", f"{SVG}desc", f"{SVG}g", f"{SVG}path"}
        assert not any(name.lower().startswith("on") for name in element.attrib)
    paths = root.findall(f".//{SVG}path")
    if (key, code) not in EMPTY_BY_DESIGN or context:
        assert paths
