"""The modern method's pieces on real faces: the embedding separates people; conditions are seen."""

from __future__ import annotations

import numpy as np
import pytest

from app.faces import embedding
from app.faces.degrade import degrade
from app.faces.locate import locate_face

pytestmark = pytest.mark.skipif(not embedding.available(), reason="dlib models not installed")


def _image(orl, person, number):
    return orl.images[int(np.flatnonzero((orl.persons == person) & (orl.numbers == number))[0])]


def test_the_same_person_is_nearer_than_another(orl) -> None:
    a, b, other = (embedding.embed(_image(orl, p, n)) for p, n in ((1, 1), (1, 2), (2, 1)))
    assert a.shape == (128,)
    assert np.linalg.norm(a - b) < 0.6 < np.linalg.norm(a - other)
    assert np.array_equal(a, embedding.embed(_image(orl, 1, 1)))  # deterministic


def test_conditions_are_estimated_from_the_probe_alone(orl) -> None:
    image = _image(orl, 3, 4)
    clean = locate_face(image)
    assert embedding.conditions_of(image, clean) == ()
    for condition in ("left_hidden", "right_hidden", "lower_hidden"):
        probe = degrade(image, condition, clean.eyes)
        assert condition in embedding.conditions_of(probe, locate_face(probe)), condition
    low = degrade(image, "lowres12", clean.eyes)
    assert any(c in ("width12", "width16") for c in embedding.conditions_of(low, locate_face(low)))


def test_one_enrolled_photo_identifies_ten_people(orl) -> None:
    gallery = [embedding.embed(_image(orl, p, 1)) for p in range(1, 11)]
    right = 0
    for p in range(1, 11):
        probe = embedding.embed(_image(orl, p, 6))
        right += int(np.argmin([np.linalg.norm(probe - g) for g in gallery])) + 1 == p
    assert right >= 9


def test_threads_may_embed_at_once(orl) -> None:
    """An upload's request thread and the thread computing its other templates embed at the same time; dlib's
    network is not safe for that (it crashed the server: "munmap_chunk(): invalid pointer"), so calls take
    turns. Without the lock this test dies with the process or gets wrong numbers."""
    from concurrent.futures import ThreadPoolExecutor

    images = [_image(orl, p, n) for p in (1, 2, 3, 4) for n in (1, 2)]
    alone = [embedding.embed(image) for image in images]
    with ThreadPoolExecutor(max_workers=4) as pool:
        together = list(pool.map(embedding.embed, images * 4))
    assert all(np.array_equal(got, alone[i % len(images)]) for i, got in enumerate(together))
