"""The composite of a description: the chosen prototypes, nothing else; unknown answers named."""

from __future__ import annotations

import xml.etree.ElementTree as ET

import numpy as np
import pytest

from app import vocabulary as vocab
from app.drawing import prototypes as P
from app.drawing.composite import composite, composite_strokes, composite_svg

SVG = "{http://www.w3.org/2000/svg}"
FULL = {"gender": "M", "age": 34, "height_cm": 172, "face_type": 6, "face_tone": 3, "eye_shape": 5,
        "eyebrow": 2, "lip": 4, "nose": 9, "special_mark": 11}


def same(a, b) -> bool:
    return len(a) == len(b) and all(x.shape == y.shape and np.allclose(x, y) for x, y in zip(a, b))


def test_composite_contains_the_chosen_outline_and_features():
    result = composite(FULL)
    assert same(result.features["face_type"], [P.outline_polygon(6)])
    assert same(result.features["nose"], P.prototype_strokes("nose", 9))
    assert same(result.features["eye_shape"], P.prototype_strokes("eye_shape", 5))
    assert same(result.features["face_tone"], P.prototype_strokes("face_tone", 3, face_type=6, special_mark=11))
    strokes, defaults = composite_strokes(FULL)
    assert defaults == {}
    assert len(strokes) == sum(len(v) for v in result.features.values())
    assert result.codes == {k: FULL[k] for k in P.FEATURE_ORDER}


@pytest.mark.parametrize("key", ["eye_shape", "eyebrow", "lip", "nose"])
def test_changing_one_answer_changes_only_that_feature(key):
    base = composite(FULL)
    for code in vocab.BY_KEY[key].codes:
        if code == FULL[key]:
            continue
        other = composite(FULL | {key: code})
        for feature in P.FEATURE_ORDER:
            assert same(base.features[feature], other.features[feature]) == (feature != key), (key, code, feature)


def test_face_type_changes_the_outline_and_the_hatching_clipped_to_it_only():
    base = composite(FULL)
    other = composite(FULL | {"face_type": 3})
    changed = {f for f in P.FEATURE_ORDER if not same(base.features[f], other.features[f])}
    assert changed == {"face_type", "face_tone"}
    # with no hatching the outline alone changes
    light = composite(FULL | {"face_tone": 1})
    light_other = composite(FULL | {"face_tone": 1, "face_type": 3})
    assert {f for f in P.FEATURE_ORDER if not same(light.features[f], light_other.features[f])} == {"face_type"}


def test_mark_changes_the_mark_and_the_clearing_in_the_hatching_only():
    base = composite(FULL)
    other = composite(FULL | {"special_mark": 3})
    changed = {f for f in P.FEATURE_ORDER if not same(base.features[f], other.features[f])}
    assert changed == {"special_mark", "face_tone"}


def test_gender_age_and_height_do_not_change_the_drawing():
    a = composite(FULL)
    b = composite(FULL | {"gender": "F", "age": 70, "height_cm": 150})
    assert all(same(a.features[f], b.features[f]) for f in P.FEATURE_ORDER)


def test_unknown_answers_use_named_defaults():
    result = composite({"face_type": 2, "nose": None, "lip": ""})
    assert set(result.used_defaults) == set(P.FEATURE_ORDER) - {"face_type"}
    assert "not given" in result.used_defaults["nose"]
    assert "Full" in result.used_defaults["lip"]           # the thesis's default lip
    assert same(result.features["lip"], P.prototype_strokes("lip", 6))
    assert same(result.features["nose"], P.prototype_strokes("nose", None))
    assert result.features["special_mark"] == [] and result.features["face_tone"] == []
    empty = composite({})
    assert set(empty.used_defaults) == set(P.FEATURE_ORDER)
    assert same(empty.features["face_type"], [P.outline_polygon(P.DEFAULT_CODES["face_type"])])


def test_von_luschan_answer_is_mapped_to_a_tone():
    assert composite({"von_luschan": 30}).codes["face_tone"] == 6


def test_out_of_domain_answers_are_refused_naming_each():
    with pytest.raises(vocab.VocabularyGroupError) as error:
        composite({"nose": 12, "eye_shape": 0})
    assert {e.key for e in error.value.errors} == {"nose", "eye_shape"}


def test_composite_svg_is_standalone_with_one_layer_per_feature():
    text = composite_svg(FULL, width_mm=150)
    root = ET.fromstring(text)
    assert root.get("viewBox") == "0 0 200 260"
    assert root.get("width") == "150mm" and root.get("height") == "195mm"
    assert "Diamond" in root.find(f"{SVG}title").text
    ids = [g.get("id") for g in root.findall(f"{SVG}g")]
    assert ids == list(P.FEATURE_ORDER)
    assert "<script" not in text and "href" not in text
