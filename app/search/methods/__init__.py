"""The ranking methods, one module each, behind the common interface of ``base``.

``create_method(name)`` builds a fresh, unfitted method; ``available_methods()`` is what
``GET /api/search/methods`` lists.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from app.search.methods.base import Method, Ranking
from app.search.methods.lineup import lineup_fillers
from app.search.methods.query import QueryMethod, match_score
from app.search.methods.roughset import RoughSetMethod
from app.search.methods.witness_model import WitnessModel

METHODS: dict[str, Callable[..., Method]] = {
    QueryMethod.name: QueryMethod,
    RoughSetMethod.name: RoughSetMethod,
    WitnessModel.name: WitnessModel,
}


def create_method(name: str, **options: Any) -> Method:
    """A new instance of method ``name``; ValueError naming the known methods otherwise."""
    try:
        factory = METHODS[name]
    except KeyError:
        raise ValueError(f"unknown method {name!r}; known methods: {', '.join(METHODS)}") from None
    return factory(**options)


def available_methods() -> list[dict[str, Any]]:
    return [{"name": name, "description": factory.description, "learned": factory.learned}  # type: ignore[attr-defined]
            for name, factory in METHODS.items()]


__all__ = ["METHODS", "Method", "QueryMethod", "Ranking", "RoughSetMethod", "WitnessModel", "available_methods",
           "create_method", "lineup_fillers", "match_score"]
