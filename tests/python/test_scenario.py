"""Scenario.load with overrides, the scenario as a dict and as YAML, and bad input as ValueError
with the CLI's messages."""

import pytest

import tgrsim


def test_overrides_set_key_paths(repo):
    path = repo / "scenarios" / "tour_default.yaml"
    plain = tgrsim.Scenario.load(path).to_dict()
    changed = tgrsim.Scenario.load(
        str(path), overrides={"duration_s": 2.5, "group.seed": 77, "output.image_format": "png", "pass": ["HOTA >= 0.1"]}
    ).to_dict()
    assert changed["duration_s"] == 2.5 and plain["duration_s"] == 0
    assert changed["group"]["seed"] == 77
    assert changed["output"]["image_format"] == "png"
    assert changed["pass"] == ["HOTA >= 0.1"]
    # nothing else moved
    for key in plain:
        if key not in ("duration_s", "group", "output", "pass"):
            assert changed[key] == plain[key], key


def test_yaml_round_trip(repo):
    scenario = tgrsim.Scenario.load(repo / "scenarios" / "swap_behind_pillar.yaml")
    again = tgrsim.Scenario.from_yaml(scenario.to_yaml(), "round trip")
    assert again.to_dict() == scenario.to_dict()
    assert scenario.name == "swap_behind_pillar"
    assert scenario.to_dict()["script"]["actions"][0]["do"] == "swap"


def test_bad_input_raises_value_error_with_the_message(repo, tmp_path):
    path = repo / "scenarios" / "tour_default.yaml"
    with pytest.raises(ValueError, match=r"duration_s"):
        tgrsim.Scenario.load(path, overrides={"duration_s": -1})
    with pytest.raises(ValueError, match=r"no_such_key"):
        tgrsim.Scenario.load(path, overrides={"no_such_key": 1})
    with pytest.raises(ValueError, match=r"cannot be a YAML value"):
        tgrsim.Scenario.load(path, overrides={"duration_s": object()})
    with pytest.raises(ValueError, match=r"missing\.yaml"):
        tgrsim.Scenario.load(tmp_path / "missing.yaml")
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: bad\ngroup:\n  size: 9\n")
    with pytest.raises(ValueError, match=r"bad\.yaml:3: .*9"):  # file, line and value, as the CLI says
        tgrsim.Scenario.load(bad)
    with pytest.raises(TypeError):
        tgrsim.Scenario.load(path, overrides=["duration_s"])
    with pytest.raises(TypeError):
        tgrsim.Generator("scenarios/tour_default.yaml")
