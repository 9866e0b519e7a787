import numpy as np
import pytest

from app import vocabulary as vocab
from app.search.gallery import (
    CONFIDENCE_SURE,
    CONFIDENCE_UNSURE,
    FACIAL_KEYS,
    Gallery,
    TrainingViews,
    age_bands_of,
    encode_description,
    height_bands_of,
)


def test_round_trip_of_records_with_unknowns(make_record):
    records = [make_record(id=7), make_record(id=3, gender=None, age=None, height_cm=None, nose=None)]
    gallery = Gallery.from_records(records)
    assert gallery.ids.tolist() == [7, 3]
    assert gallery.gender.tolist() == [1, -1]
    assert gallery.age.tolist() == [30, -1]
    assert np.isnan(gallery.height[1])
    assert gallery.codes[1, FACIAL_KEYS.index("nose")] == 0
    assert gallery.record(0) == {k: v for k, v in records[0].items() if k != "id"}
    assert gallery.record(1)["nose"] is None and gallery.record(1)["gender"] is None
    assert gallery.codes.flags.f_contiguous  # one attribute's column is contiguous


def test_index_of_maps_ids_and_marks_missing(make_record):
    gallery = Gallery.from_records([make_record() for _ in range(4)], ids=[40, 10, 30, 20])
    assert gallery.index_of([10, 20, 99, 40]).tolist() == [1, 3, -1, 0]


def test_out_of_domain_code_is_refused(make_record):
    with pytest.raises(vocab.VocabularyError) as info:
        Gallery.from_records([make_record(eye_shape=9)])
    assert info.value.key == "eye_shape"


def test_encode_description_with_confidence_and_condition():
    d = encode_description({"gender": "M", "age": 40, "face_type": 2, "lip": None},
                           {"age": "sure", "face_type": "unsure", "lip": "unknown"}, "forensic")
    assert d.gender == 0 and d.age == 40 and np.isnan(d.height)
    assert d.codes[FACIAL_KEYS.index("face_type")] == 2 and d.codes[FACIAL_KEYS.index("lip")] == 0
    assert d.confidence[vocab.ATTRIBUTE_KEYS.index("age")] == CONFIDENCE_SURE
    assert d.confidence[vocab.ATTRIBUTE_KEYS.index("face_type")] == CONFIDENCE_UNSURE
    assert d.confidence_of("lip") is None and d.condition == 1
    with pytest.raises(ValueError):
        encode_description({"gender": "M"}, {"gender": "certain"})
    with pytest.raises(ValueError):
        encode_description({"shoe_size": 9})


def test_vectorised_bands_agree_with_the_vocabulary():
    ages = np.array([10, 14, 15, 20, 21, 25, 26, 60, 61, 70, 100, -1])
    assert age_bands_of(ages).tolist() == [vocab.age_band(a) for a in ages[:-1]] + [-1]
    heights = np.array([120.0, 137.16, 137.17, 150.0, 170.18, 201.16, 201.2, 230.0, np.nan])
    assert height_bands_of(heights).tolist() == [vocab.height_band(h) for h in heights[:-1]] + [-1]


def test_training_views_from_descriptions(make_record):
    views = TrainingViews.from_descriptions([0, 0, 1], [make_record(), make_record(age=None), make_record()],
                                            ["viewed", "forensic", None], [{"age": "sure"}, None, None])
    assert views.condition.tolist() == [0, 1, -1]
    assert views.age.tolist() == [30, -1, 30]
    assert views.confidence[0, vocab.ATTRIBUTE_KEYS.index("age")] == CONFIDENCE_SURE
    assert views.description(1).age == -1


def test_records_of_many_rows_equal_each_record(make_record):
    records = [make_record(), make_record(gender=None, age=None, height_cm=None, nose=None),
               make_record(gender="M", age=61, height_cm=180.456, special_mark=13)]
    gallery = Gallery.from_records(records)
    rows = [2, 0, 1, 2]
    assert gallery.records(rows) == [gallery.record(r) for r in rows]
    assert gallery.records(rows)[0]["height_cm"] == 180.46 and gallery.records([1])[0]["age"] is None
