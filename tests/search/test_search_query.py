import numpy as np
import pytest

from app.search.gallery import Gallery, encode_description
from app.search.methods.query import QueryMethod, match_score

FACE = ("face_type", "face_tone", "eye_shape", "eyebrow", "lip", "nose", "special_mark")


def face(values):
    return dict(zip(FACE, values))


def test_worked_example_of_eqs_3_1_to_3_4_scores_3_of_7(make_record):
    test, train = [1, 3, 1, 4, 3, 5, 2], [1, 3, 1, 1, 4, 9, 4]
    assert sum(a != b for a, b in zip(test, train)) == 4  # the Hamming distance the thesis prints
    assert match_score(test, train) == pytest.approx(3 / 7)
    assert match_score(test, train) == pytest.approx(0.4286, abs=5e-5)  # not the printed 23.34 %
    # The same through the method (the vectors in FACIAL_KEYS order are just codes; all are in domain).
    gallery = Gallery.from_records([make_record(**face(train))])
    ranking = QueryMethod().rank(gallery, [encode_description(make_record(**face(test)))])
    assert ranking.scores[0] == pytest.approx(3 / 7)
    assert sorted(ranking.explanations[0]["agreed"]) == sorted(["face_type", "face_tone", "eye_shape"])
    assert ranking.explanations[0]["contributions"]["face_type"] == pytest.approx(1 / 7)


def test_filters_are_inclusive_at_five_years_and_five_cm(make_record):
    records = [make_record(age=35), make_record(age=36), make_record(age=25), make_record(age=24),
               make_record(height_cm=170.0), make_record(height_cm=170.01), make_record(height_cm=160.0),
               make_record(gender="M")]
    gallery = Gallery.from_records(records)
    ranking = QueryMethod().rank(gallery, [encode_description(make_record(age=30, height_cm=165.0))], limit=30)
    assert sorted(ranking.candidates.tolist()) == [0, 2, 4, 6]
    space = ranking.stats["search_space"]
    assert (space["total"], space["after_gender"], space["after_age"], space["after_height"]) == (8, 7, 5, 4)


def test_unknown_filter_answers_are_not_applied_and_unknown_records_pass(make_record):
    records = [make_record(gender="M", age=60, height_cm=190.0), make_record(age=None, height_cm=None)]
    gallery = Gallery.from_records(records)
    open_description = encode_description(make_record(gender=None, age=None, height_cm=None))
    assert QueryMethod().rank(gallery, [open_description]).candidates.tolist() == [0, 1]
    strict = encode_description(make_record(gender="F", age=30, height_cm=165.0))
    ranking = QueryMethod().rank(gallery, [strict])
    assert ranking.candidates.tolist() == [1]  # its unknown age and height cannot rule it out
    assert ranking.explanations[0]["filters"]["age"]["reason"] == "unknown in the record"


def test_unknown_facial_answers_are_not_compared(make_record):
    gallery = Gallery.from_records([make_record(nose=2, lip=None)])
    d = encode_description(make_record(face_type=None, nose=1))
    ranking = QueryMethod().rank(gallery, [d])
    e = ranking.explanations[0]
    assert e["not_compared"] == {"face_type": "unknown in the description", "lip": "unknown in the record"}
    assert e["compared"] == ["face_tone", "eye_shape", "eyebrow", "nose", "special_mark"]
    assert e["disagreed"] == ["nose"]
    assert ranking.scores[0] == pytest.approx(4 / 5)


def test_trusted_attributes_score_and_filter_only_on_those(make_record):
    gallery = Gallery.from_records([make_record(age=60, face_type=1, eye_shape=1), make_record(face_type=2)])
    d = encode_description(make_record(age=30, face_type=1, eye_shape=5))
    ranking = QueryMethod().rank(gallery, [d], trusted=["gender", "face_type"])
    assert ranking.indices.tolist() == [0, 1]  # the age filter is not trusted, so not applied
    assert ranking.scores.tolist() == [1.0, 0.0]
    assert ranking.explanations[0]["compared"] == ["face_type"]
    assert ranking.explanations[0]["not_compared"]["eye_shape"] == "not a trusted attribute"
    with pytest.raises(ValueError):
        QueryMethod().rank(gallery, [d], trusted=["hair"])


def test_unsure_answers_are_left_out_when_confidences_are_given(make_record):
    gallery = Gallery.from_records([make_record(face_type=1)])
    d = encode_description(make_record(face_type=2), {"face_type": "unsure", "lip": "sure"})
    assert QueryMethod().rank(gallery, [d]).scores[0] == 1.0
    assert QueryMethod(use_confidence=False).rank(gallery, [d]).scores[0] == pytest.approx(6 / 7)


def test_threshold_drops_low_scores(make_record):
    gallery = Gallery.from_records([make_record(), make_record(face_type=1, eye_shape=1, lip=1, nose=2)])
    d = encode_description(make_record())
    ranking = QueryMethod().rank(gallery, [d], threshold=0.6)
    assert ranking.indices.tolist() == [0]
    assert ranking.stats["search_space"]["after_threshold"] == 1
    with pytest.raises(ValueError):
        QueryMethod().rank(gallery, [d], threshold=14.28)


def test_equal_scores_are_ordered_by_age_and_height_approximation(make_record):
    records = [make_record(age=34, height_cm=165.0), make_record(age=30, height_cm=168.0),
               make_record(age=30, height_cm=165.0), make_record(age=31, height_cm=165.0)]
    gallery = Gallery.from_records(records)
    ranking = QueryMethod().rank(gallery, [encode_description(make_record(age=30, height_cm=165.0))])
    assert ranking.indices.tolist() == [2, 3, 1, 0]  # 0, 1/5, 3/7.62, 4/5 (eqs. 3.5-3.8)
    assert ranking.explanations[1]["approximation"] == pytest.approx(0.2)
    plain = QueryMethod(approximation_order=False).rank(gallery, [encode_description(make_record())])
    assert plain.indices.tolist() == [0, 1, 2, 3]


def test_two_witnesses_are_fused_into_one_ranking(make_record):
    records = [make_record(age=30, face_type=1), make_record(age=40, face_type=2), make_record(age=60)]
    gallery = Gallery.from_records(records)
    w1 = encode_description(make_record(age=30, face_type=2))
    w2 = encode_description(make_record(age=40, face_type=2))
    ranking = QueryMethod().rank(gallery, [w1, w2])
    assert sorted(ranking.candidates.tolist()) == [0, 1]  # union of the two filters
    assert ranking.indices.tolist() == [1, 0]
    # pooled score: record 1 agrees on 14 of 14 compared answers, record 0 on 12 of 14
    assert ranking.scores.tolist() == pytest.approx([1.0, 12 / 14])
    assert len(ranking.explanations[0]["witnesses"]) == 2
    assert ranking.stats["search_space"]["union"] == 2


def test_search_space_counts_narrow_monotonically_on_a_larger_gallery(small_viewed):
    ranking = QueryMethod().rank(small_viewed.gallery, small_viewed.test_descriptions[:1])
    s = ranking.stats["search_space"]
    assert s["total"] >= s["after_gender"] >= s["after_age"] >= s["after_height"] == len(ranking.candidates)
    assert np.all(np.diff(ranking.scores) <= 0)
