"""How the application object is assembled."""

from __future__ import annotations

from app.main import create_app


def test_fastapi_telemetry_layer_is_off():
    """FastAPI 0.163.2 took opentelemetry-api 1.46's unconfigured logs provider for a configured one and
    wrapped every request in its telemetry layer; the service exports no telemetry (FINDINGS.md B13)."""
    app = create_app()
    assert app._native_telemetry.enabled() is False  # noqa: SLF001 - FastAPI has no public query for it


def test_a_slow_garbage_collection_is_logged(monkeypatch, caplog):
    import gc
    import logging

    from app.common import gcwatch

    gcwatch.watch()
    gcwatch.watch()
    assert gc.callbacks.count(gcwatch._callback) == 1  # noqa: SLF001
    monkeypatch.setattr(gcwatch, "SLOW_SECONDS", 0.0)
    with caplog.at_level(logging.WARNING, logger="app.gc"):
        gc.collect()
    assert any("garbage collection of generation 2 took" in r.getMessage() for r in caplog.records)
    monkeypatch.setattr(gcwatch, "SLOW_SECONDS", 3600.0)
    caplog.clear()
    with caplog.at_level(logging.WARNING, logger="app.gc"):
        gc.collect()
    assert not caplog.records


def test_settle_leaves_long_lived_objects_out_and_still_frees_replaced_ones():
    import gc
    import weakref

    from app.common import gcwatch

    class Node:
        pass

    try:
        model = Node()
        model.self = model  # a cycle: only the cyclic collector can free it
        alive = weakref.ref(model)
        gcwatch.settle()
        assert gc.get_freeze_count() > 0
        del model  # replaced: now cyclic garbage, but frozen
        gc.collect()
        assert alive() is not None  # a frozen object is not collected...
        gcwatch.settle()
        assert alive() is None  # ...until the next settle unfreezes and collects
    finally:
        gc.unfreeze()
