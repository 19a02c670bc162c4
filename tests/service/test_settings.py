"""Settings: INKMESH_* variables, and every one documented with its default."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from service.settings import Settings, auto_llvmpipe_threads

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


@pytest.mark.parametrize(("cpus", "workers", "threads"), [
    (1, 1, 1), (1, 4, 1),  # one CPU: one thread
    (2, 1, 2), (2, 2, 2), (2, 8, 2),  # at least 2: a lone request still rasterizes on both CPUs
    (4, 1, 4), (4, 2, 2), (4, 3, 2), (4, 4, 2),
    (16, 1, 16), (16, 3, 6), (16, 4, 4), (16, 16, 2), (16, 64, 2),
    (64, 1, 64), (64, 8, 8),
])
def test_the_automatic_thread_count_divides_the_cpus_among_the_workers(cpus: int, workers: int, threads: int) -> None:
    assert auto_llvmpipe_threads(cpus, workers) == threads
    # busy workers together run about one thread per CPU, never fewer than the CPUs
    assert threads * workers >= cpus and threads <= cpus


def test_unset_the_workers_get_the_automatic_count_and_a_setting_overrides_it(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv("INKMESH_LLVMPIPE_THREADS", raising=False)
    cpus = os.cpu_count() or 1
    assert Settings(workers=3).llvmpipe_threads is None
    assert Settings(workers=3).worker_llvmpipe_threads == auto_llvmpipe_threads(cpus, 3)
    assert Settings(workers=3, llvmpipe_threads=5).worker_llvmpipe_threads == 5
    monkeypatch.setenv("INKMESH_LLVMPIPE_THREADS", "7")
    assert Settings(workers=3).worker_llvmpipe_threads == 7


@pytest.mark.parametrize("value", ["0", "65", "two"])
def test_a_thread_count_out_of_range_is_refused(monkeypatch: pytest.MonkeyPatch, value: str) -> None:
    monkeypatch.setenv("INKMESH_LLVMPIPE_THREADS", value)
    with pytest.raises(ValueError, match="llvmpipe_threads"):
        Settings()
