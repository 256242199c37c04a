"""examples/python/iou_tracker.py, a tracker written in Python and scored through the module."""

import importlib.util

import numpy as np


def load_example(repo):
    spec = importlib.util.spec_from_file_location("iou_tracker", repo / "examples" / "python" / "iou_tracker.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_exact_detections_score_perfect_detection(repo):
    example = load_example(repo)
    # detections equal to the considered ground truth: every box matched at IoU 1, none spare
    scores = example.run(repo / "scenarios" / "tour_default.yaml", duration_s=2.0, jitter_px=0.0, miss_rate=0.0)
    assert np.all(scores["HOTA"]["DetA"] == 1.0)
    assert scores["CLEAR"]["CLR_FP"] == 0 and scores["CLEAR"]["CLR_FN"] == 0
    assert scores["Count"]["GT_Dets"] > 100


def test_noisy_detections_score_lower_and_repeat(repo):
    example = load_example(repo)
    first = example.run(repo / "scenarios" / "tour_default.yaml", duration_s=2.0)
    again = example.run(repo / "scenarios" / "tour_default.yaml", duration_s=2.0)
    assert 0.3 < np.mean(first["HOTA"]["DetA"]) < 1.0  # misses and jitter cost detection accuracy
    np.testing.assert_array_equal(first["HOTA"]["HOTA"], again["HOTA"]["HOTA"])  # seeded: the same run
