"""track() against `tgrsim track` on the same sequence folder, and run() against `tgrsim run`'s
metrics.json and exit code."""

import json
import math

import numpy as np
import pytest

import tgrsim


@pytest.fixture(scope="module")
def sequence(repo, tgrsim_cli, tmp_path_factory):
    work = tmp_path_factory.mktemp("track")
    done = tgrsim_cli("generate", repo / "scenarios" / "lookalikes_crossing.yaml", "--duration", 4, "--out", work / "seq")
    assert done.returncode == 0, done.stderr
    return work


@pytest.mark.parametrize("tracker", ["bytetrack", "tgrmpt"])
def test_track_equals_cli(sequence, tgrsim_cli, tracker):
    out = sequence / f"{tracker}.txt"
    done = tgrsim_cli("track", sequence / "seq", "--tracker", tracker, "--out", out)
    assert done.returncode == 0, done.stderr
    rows = tgrsim.track(sequence / "seq", tracker=tracker)
    assert rows.shape[1] == 10 and rows.shape[0] > 50
    np.testing.assert_array_equal(rows, np.loadtxt(out, delimiter=",", ndmin=2))


def test_track_config_and_bad_input(sequence):
    rows = tgrsim.track(str(sequence / "seq"), config={"tracker": {"type": "sort"}})
    assert rows.shape[1] == 10
    with pytest.raises(ValueError, match="nope"):
        tgrsim.track(sequence / "seq", tracker="nope")
    with pytest.raises(ValueError, match="no_such_folder"):
        tgrsim.track(sequence / "no_such_folder")


def test_run_equals_cli(repo, tgrsim_cli, tmp_path):
    overrides = {"duration_s": 3, "pass": ["HOTA >= 0.2", "IDF1 >= 1.01"], "tracker": {"type": "bytetrack"}}
    scenario = tgrsim.Scenario.load(repo / "scenarios" / "tour_default.yaml", overrides=overrides)
    result = tgrsim.run(scenario)
    assert result["outcome"] == "failed" and not result["passed"]
    assert [v["status"] for v in result["verdicts"]] == ["PASS", "FAIL"]
    scenario_file = tmp_path / "scenario.yaml"
    scenario_file.write_text(scenario.to_yaml())
    done = tgrsim_cli("run", scenario_file, "--no-video", "--out", tmp_path / "report")
    assert done.returncode == 1, done.stderr  # a criterion failed
    written = json.loads((tmp_path / "report" / "metrics.json").read_text())
    for name, value in written["metrics"].items():
        if value is None:  # metrics.json writes NaN (no re-appearance to judge) as null
            assert math.isnan(result["figures"][name]), name
        else:
            assert result["figures"][name] == value, name
    assert [c["value"] for c in written["criteria"]] == [v["value"] for v in result["verdicts"]]
    with_report = tgrsim.run(scenario, out=tmp_path / "report2")
    assert (tmp_path / "report2" / "metrics.json").is_file()
    same = {k: v for k, v in result["figures"].items() if not math.isnan(v)}
    assert {k: v for k, v in with_report["figures"].items() if not math.isnan(v)} == same
    assert "IDF1 >= 1.01" in result["summary"]
