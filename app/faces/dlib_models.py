"""The optional dlib models: the HOG face detector, the 5-point landmark predictor, the ResNet embedder.

dlib (PyPI ``dlib-bin``) and the model files (PyPI ``face_recognition_models``, CC0) are pinned in
pyproject.toml; without them ``available()`` is False and the callers fall back (whole image as the
face, canonical eye positions) or refuse (the embedding method). Models load once per process.
"""

from __future__ import annotations

import importlib.util
from functools import lru_cache
from pathlib import Path


def _model_dir() -> Path | None:
    # Located without importing the package: its __init__ imports pkg_resources.
    spec = importlib.util.find_spec("face_recognition_models")
    if spec is None or not spec.submodule_search_locations:
        return None
    folder = Path(next(iter(spec.submodule_search_locations))) / "models"
    return folder if folder.is_dir() else None


@lru_cache(maxsize=1)
def available() -> bool:
    return importlib.util.find_spec("dlib") is not None and _model_dir() is not None


@lru_cache(maxsize=1)
def detector() -> object:
    import dlib

    return dlib.get_frontal_face_detector()


@lru_cache(maxsize=1)
def landmarks5() -> object:
    import dlib

    return dlib.shape_predictor(str(_model_dir() / "shape_predictor_5_face_landmarks.dat"))


@lru_cache(maxsize=1)
def embedder() -> object:
    import dlib

    return dlib.face_recognition_model_v1(str(_model_dir() / "dlib_face_recognition_resnet_model_v1.dat"))
