"""The optional dlib models: the HOG face detector, the 5-point landmark predictor, the ResNet embedder.

dlib (PyPI ``dlib-bin``) and the model files (PyPI ``face_recognition_models``, CC0) are pinned in
pyproject.toml; without them ``available()`` is False and the callers fall back (whole image as the
face, canonical eye positions) or refuse (the embedding method). Models load once per process.

dlib's models are not safe to call from two threads at once: an upload's request thread and the thread
computing its remaining templates (or two liveness analyses) crashed the server with a segfault in the
ResNet ("munmap_chunk(): invalid pointer"). So every model is handed out wrapped by `locked`, and all
calls into dlib in a process take turns on one lock (on this 2-core kind that costs little: a call is CPU
work either way).
"""

from __future__ import annotations

import importlib.util
import threading
from functools import lru_cache
from pathlib import Path
from typing import Any

_DLIB = threading.RLock()


class locked:  # noqa: N801 - used like a function: locked(model)
    """A dlib model whose calls (``model(...)``, ``model.compute_face_descriptor(...)``) hold the lock."""

    def __init__(self, model: Any) -> None:
        self._model = model

    def __call__(self, *args: Any, **kwargs: Any) -> Any:
        with _DLIB:
            return self._model(*args, **kwargs)

    def compute_face_descriptor(self, *args: Any, **kwargs: Any) -> Any:
        with _DLIB:
            return self._model.compute_face_descriptor(*args, **kwargs)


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

    return locked(dlib.get_frontal_face_detector())


@lru_cache(maxsize=1)
def landmarks5() -> object:
    import dlib

    return locked(dlib.shape_predictor(str(_model_dir() / "shape_predictor_5_face_landmarks.dat")))


@lru_cache(maxsize=1)
def embedder() -> object:
    import dlib

    return locked(dlib.face_recognition_model_v1(str(_model_dir() / "dlib_face_recognition_resnet_model_v1.dat")))
