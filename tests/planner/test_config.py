"""Plan configuration: the paper's defaults and validation."""

from __future__ import annotations

import json

import pytest

from planner.config import CollisionMode, PlanConfig
from planner.errors import InputError


def test_defaults_are_the_papers_table_1() -> None:
    """l, D0, d, h, k0, omega, t_s, v and the cap default to the paper's values."""
    c = PlanConfig()
    assert (c.node_spacing, c.clearance, c.safety_distance, c.dummy_step) == (4, 4, 5, 10)
    assert (c.max_steps, c.angular_speed, c.rotation_pause, c.speed) == (10, 1, 0.3, 85)
    assert c.max_local_time == 200
    assert c.collision_mode is CollisionMode.BOTH
    assert (c.probe.a_min, c.probe.a_max, c.probe.index_step) == (0, 105, 7.5)


@pytest.mark.parametrize("data, field", [
    ({"speed": 0}, "config.speed"),
    ({"dummy_step": -1}, "config.dummy_step"),
    ({"max_steps": 0}, "config.max_steps"),
    ({"probe": {"index_step": 0}}, "config.probe.index_step"),
    ({"probe": {"a_min": 50, "a_max": 10}}, "config.probe"),
    ({"collision_mode": "ray"}, "config.collision_mode"),
    ({"sped": 85}, "config.sped"),
])
def test_bad_values_name_the_field(data, field: str) -> None:
    """Zero or negative speeds and steps, bad ranges and unknown keys name the field."""
    with pytest.raises(InputError) as err:
        PlanConfig.from_dict(data)
    assert err.value.field == field


def test_margin_below_clearance_is_refused() -> None:
    """epsilon below D0 would hide nodes within D0 of a segment, so it is refused."""
    with pytest.raises(InputError, match="search_margin"):
        PlanConfig.from_dict({"clearance": 6, "search_margin": 5})


def test_config_loads_from_json_and_toml(tmp_path) -> None:
    """A file with some fields keeps the defaults for the others."""
    (tmp_path / "c.json").write_text(json.dumps({"speed": 100, "probe": {"stylus_length": 80}}))
    (tmp_path / "c.toml").write_text('speed = 100\n[probe]\nstylus_length = 80\n')
    for name in ("c.json", "c.toml"):
        c = PlanConfig.from_file(tmp_path / name)
        assert c.speed == 100 and c.probe.stylus_length == 80 and c.clearance == 4


@pytest.mark.parametrize(("name", "text", "reason"), [
    ("missing.toml", None, "cannot read"),
    ("broken.toml", "speed = = 1\n", "cannot read"),
    ("broken.json", '{"speed": ', "cannot read"),
    ("list.json", "[1, 2]", "must hold one table of settings, not list"),
])
def test_unreadable_config_files_are_input_errors_at_config(tmp_path, name: str,
                                                            text: str | None,
                                                            reason: str) -> None:
    """A missing file, a syntax error or a JSON list are refused at ``config`` with the file's
    name, not raised as bare OSError or decode errors."""
    path = tmp_path / name
    if text is not None:
        path.write_text(text)
    with pytest.raises(InputError) as err:
        PlanConfig.from_file(path)
    assert err.value.field == "config" and reason in err.value.reason and name in err.value.reason
