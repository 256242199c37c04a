"""The generator's frames and ground truth against `tgrsim generate`'s files for the same scenario
and seed: every pixel of img1/ (PNG, lossless), every row of gt/gt.txt and gt/gt_hs.txt, every
value of gt/ground_truth.csv and gt/frames.csv (both rounded as the files round)."""

import csv
import math

import numpy as np
import pytest
from PIL import Image

import tgrsim

DURATION_S = 1.2  # 30 frames of the greeting: the group in view


@pytest.fixture(scope="module")
def generated(repo, tgrsim_cli, tmp_path_factory):
    """The scenario, its frames from the module, and the folder `tgrsim generate` wrote for it."""
    scenario = tgrsim.Scenario.load(
        repo / "scenarios" / "tour_default.yaml", overrides={"duration_s": DURATION_S, "output.image_format": "png"}
    )
    work = tmp_path_factory.mktemp("generate")
    scenario_file = work / "scenario.yaml"
    scenario_file.write_text(scenario.to_yaml())  # the CLI reads the same scenario
    done = tgrsim_cli("generate", scenario_file, "--out", work / "seq")
    assert done.returncode == 0, done.stderr
    frames = list(tgrsim.Generator(scenario))
    return scenario, frames, work / "seq"


def c_round(value, per_unit):
    """std::round(value * per_unit) / per_unit: halves away from zero, as the files round."""
    x = value * per_unit
    whole = math.floor(abs(x))
    r = whole + (1.0 if abs(x) - whole >= 0.5 else 0.0)
    return math.copysign(r, x) / per_unit + 0.0  # + 0.0: no -0


def test_frames_equal_cli_images(generated):
    _, frames, seq = generated
    images = sorted((seq / "img1").glob("*.png"))
    assert len(frames) == len(images) == 30
    for frame, path in zip(frames, images):
        assert path.name == f"{frame.index:06d}.png"
        assert frame.rgb.dtype == np.uint8 and frame.rgb.shape == (1024, 1024, 3)
        np.testing.assert_array_equal(frame.rgb, np.asarray(Image.open(path).convert("RGB")))


@pytest.mark.parametrize("kind, file", [("mot_wb", "gt.txt"), ("mot_hs", "gt_hs.txt")])
def test_mot_rows_equal_cli_files(generated, kind, file):
    _, frames, seq = generated
    from_file = np.loadtxt(seq / "gt" / file, delimiter=",", ndmin=2)
    from_module = np.concatenate([f.gt[kind] for f in frames])
    assert from_module.shape[0] > 100  # five people in view for most frames
    np.testing.assert_array_equal(from_module, from_file)


def box_fields(box):
    left, top, right, bottom = box
    if not (right > left and bottom > top):
        return [None] * 4
    return [c_round(left + 1.0, 100), c_round(top + 1.0, 100), c_round(right - left, 100), c_round(bottom - top, 100)]


def test_truth_arrays_equal_ground_truth_csv(generated):
    _, frames, seq = generated
    with open(seq / "gt" / "ground_truth.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    expected = []
    for frame in frames:
        gt = frame.gt
        for k in range(len(gt["ids"])):
            values = [frame.index, int(gt["ids"][k]), int(bool(gt["in_view"][k]))]
            for part in ("wb_tight", "wb_amodal", "hs_tight", "hs_amodal"):
                values += box_fields(gt[part][k])
            values += [int(gt["wb_pixels"][k]), int(gt["hs_pixels"][k])]
            values += [c_round(gt["visibility"][k], 1e4), c_round(gt["hs_visibility"][k], 1e4)]
            for vector in ("p_W", "p_C", "head_W"):
                values += [c_round(v, 1e4) for v in gt[vector][k]]
            expected.append(values)
    assert len(rows) == len(expected)
    for row, values in zip(rows, expected):
        read = [None if text == "" else float(text) for text in row.values()]
        assert read == [None if v is None else float(v) for v in values], row


def test_camera_and_phase_equal_frames_csv(generated):
    scenario, frames, seq = generated
    with open(seq / "gt" / "frames.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == len(frames)
    for frame, row in zip(frames, rows):
        assert int(row["frame"]) == frame.index
        assert row["phase"] == frame.phase
        assert float(row["time_s"]) == c_round(frame.time_s, 1e6)
        for axis, value in zip("xyz", frame.X_WC[:3, 3]):
            assert float(row[f"camera_{axis}_W_m"]) == c_round(value, 1e6)
        assert float(row["pan_rad"]) == c_round(frame.pan_rad, 1e9)
        assert float(row["tilt_rad"]) == c_round(frame.tilt_rad, 1e9)
        assert float(row["base_x_W_m"]) == c_round(frame.base_p_W[0], 1e6)
        rotation = frame.X_WC[:3, :3]
        np.testing.assert_allclose(rotation @ rotation.T, np.eye(3), atol=1e-12)
    assert frames[0].camera == scenario.to_dict()["camera"]


def test_images_false_gives_the_same_ground_truth(generated):
    scenario, frames, _ = generated
    for with_images, without in zip(frames, tgrsim.Generator(scenario, images=False)):
        assert without.rgb is None
        for name, array in with_images.gt.items():
            np.testing.assert_array_equal(array, without.gt[name], err_msg=name)
