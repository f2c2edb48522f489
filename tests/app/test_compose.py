"""docker-compose.yml cannot run here (no Docker engine): check it agrees with the code."""

from __future__ import annotations

from pathlib import Path

import yaml

from app.settings import Settings

ROOT = Path(__file__).resolve().parents[2]


SAMPLE_KEYS = "acme:" + "ab" * 32


def _substituted(value: object) -> object:
    """A ``${NAME:?message}`` value as compose would fill it from a valid environment."""
    text = str(value)
    return SAMPLE_KEYS if text.startswith("${PROBEPATH_API_KEYS") else value


def test_compose_is_valid_and_names_only_known_settings() -> None:
    """The file parses; it has api, worker, postgres, redis and a one-shot migration; every
    PROBEPATH_ variable it sets is a field of Settings, with a value Settings accepts."""
    doc = yaml.safe_load((ROOT / "docker-compose.yml").read_text())
    services = doc["services"]
    assert {"api", "worker", "postgres", "redis", "migrate"} <= set(services)
    known = {f"PROBEPATH_{name.upper()}" for name in Settings.model_fields}
    for name in ("api", "worker", "migrate"):
        env = services[name]["environment"]
        assert set(env) <= known, set(env) - known
        values = {k.removeprefix("PROBEPATH_").lower(): _substituted(v) for k, v in env.items()}
        Settings(**values)
        assert str(env["PROBEPATH_API_KEYS"]).startswith("${PROBEPATH_API_KEYS:?"), \
            "the API must not start without keys: it would listen on loopback only"
    assert services["api"]["command"] == ["probepath", "serve"]
    assert services["worker"]["command"] == ["probepath", "worker"]
    assert services["migrate"]["command"] == ["probepath", "migrate"]
    for name in ("api", "postgres", "redis"):
        assert "healthcheck" in services[name]


def test_the_image_installs_from_the_lock_without_build_isolation() -> None:
    """Every pip step of the Dockerfile applies requirements.lock, the lock is copied where the
    service stage reads it, and the wheel is built with the locked setuptools (an isolated build
    would take the newest of the day)."""
    text = (ROOT / "Dockerfile").read_text().replace("\\\n", " ")
    steps = [part.strip() for line in text.splitlines() if line.startswith("RUN ")
             for part in line.removeprefix("RUN ").split("&&") if part.strip().startswith("pip ")]
    assert len(steps) == 3, steps
    for step in steps:
        assert "-c requirements.lock" in step or "-c /wheels/requirements.lock" in step, step
    assert "--no-build-isolation" in next(step for step in steps if step.startswith("pip wheel"))
    assert "COPY requirements.lock /wheels/" in text
