"""Settings: INKMESH_* variables, and every one documented with its default."""

from __future__ import annotations

from pathlib import Path

import pytest

from service.settings import Settings

DOC = Path(__file__).resolve().parents[2] / "README.md"


def test_variables_with_the_prefix_set_the_fields(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("INKMESH_WORKERS", "3")
    monkeypatch.setenv("INKMESH_CORS_ORIGINS", '["https://app.example"]')
    monkeypatch.setenv("INKMESH_EGL_DEVICE", "1")
    settings = Settings()
    assert settings.workers == 3 and settings.cors_origins == ["https://app.example"]
    assert settings.egl_device == 1


def test_the_embedded_defaults_serve_on_loopback_port_8000(monkeypatch: pytest.MonkeyPatch) -> None:
    for name in Settings.model_fields:
        monkeypatch.delenv(f"INKMESH_{name.upper()}", raising=False)
    settings = Settings()
    assert (settings.host, settings.port, settings.fault_injection) == ("127.0.0.1", 8000, False)
    assert settings.workers >= 1


def test_an_unknown_field_is_refused() -> None:
    with pytest.raises(ValueError, match="wokers"):
        Settings(wokers=2)  # type: ignore[call-arg]


@pytest.mark.parametrize("name", list(Settings.model_fields))
def test_every_setting_is_documented(name: str) -> None:
    assert f"| `INKMESH_{name.upper()}` |" in DOC.read_text(encoding="utf-8")
