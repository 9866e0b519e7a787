"""How the application object is assembled."""

from __future__ import annotations

from app.main import create_app


def test_fastapi_telemetry_layer_is_off():
    """FastAPI 0.163.2 took opentelemetry-api 1.46's unconfigured logs provider for a configured one and
    wrapped every request in its telemetry layer; the service exports no telemetry (FINDINGS.md B13)."""
    app = create_app()
    assert app._native_telemetry.enabled() is False  # noqa: SLF001 - FastAPI has no public query for it
