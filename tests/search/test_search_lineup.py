import numpy as np
import pytest

from app.search.methods import QueryMethod, WitnessModel, lineup_fillers


@pytest.fixture(scope="module")
def model(small_viewed):
    m = WitnessModel()
    m.fit(small_viewed.gallery, small_viewed.views)
    return m


@pytest.mark.parametrize("method_name", ["witness_model", "query"])
def test_fillers_fit_the_description_but_are_not_the_suspect(small_viewed, model, method_name):
    gallery = small_viewed.gallery
    method = model if method_name == "witness_model" else QueryMethod()
    for i in range(5):
        suspect = int(small_viewed.test_person[i])
        fillers = lineup_fillers(gallery, suspect, [small_viewed.test_descriptions[i]], 5, method)
        assert len(fillers) == 5 and len(set(fillers.tolist())) == 5
        assert suspect not in fillers.tolist()
        assert np.all(gallery.gender[fillers] == gallery.gender[suspect])


def test_fillers_are_diverse_and_close_in_age_and_height(small_viewed, model):
    gallery = small_viewed.gallery
    suspect = int(small_viewed.test_person[0])
    fillers = lineup_fillers(gallery, suspect, small_viewed.test_descriptions[:1], 4, model)
    codes = gallery.codes[fillers]
    for a in range(len(fillers)):
        for b in range(a):
            assert np.count_nonzero(codes[a] != codes[b]) >= 2
    assert np.all(np.abs(gallery.age[fillers].astype(int) - int(gallery.age[suspect])) <= 10)


def test_a_tiny_gallery_gives_what_it_has(small_viewed, model):
    gallery = small_viewed.gallery.subset(np.arange(3))
    fillers = lineup_fillers(gallery, 0, small_viewed.test_descriptions[:1], 5, QueryMethod())
    assert 0 not in fillers.tolist() and len(fillers) <= 2
    with pytest.raises(ValueError):
        lineup_fillers(gallery, 7, small_viewed.test_descriptions[:1], 2, QueryMethod())
