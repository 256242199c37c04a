"""evaluate() against the reference evaluators' figures (tests/data/mot: TrackEval and the TGRMPT
authors' evaluator, preprocessing off), on files and on arrays; bad arguments raise ValueError."""

import json

import numpy as np
import pytest

import tgrsim

# fixture field -> (family, field) in evaluate()'s result; per-alpha fields are reduced by their mean
FIELDS = {
    "HOTA": ("HOTA", "HOTA"), "DetA": ("HOTA", "DetA"), "AssA": ("HOTA", "AssA"), "LocA": ("HOTA", "LocA"),
    "HOTA(0)": ("HOTA", "HOTA(0)"),
    "MOTA": ("CLEAR", "MOTA"), "MOTP": ("CLEAR", "MOTP"), "IDSW": ("CLEAR", "IDSW"), "Frag": ("CLEAR", "Frag"),
    "MT": ("CLEAR", "MT"), "PT": ("CLEAR", "PT"), "ML": ("CLEAR", "ML"), "CLR_FP": ("CLEAR", "CLR_FP"),
    "CLR_FN": ("CLEAR", "CLR_FN"),
    "IDF1": ("Identity", "IDF1"), "IDP": ("Identity", "IDP"), "IDR": ("Identity", "IDR"),
    "IDTP": ("Identity", "IDTP"), "IDFP": ("Identity", "IDFP"), "IDFN": ("Identity", "IDFN"),
    "TGR_HOTA": ("TGR_HOTA", "TGR_HOTA"), "TGR_AssA": ("TGR_HOTA", "TGR_AssA"),
    "TGRP_HOTA": ("TGRP_HOTA", "TGRP_HOTA"), "TGRP_AssA": ("TGRP_HOTA", "TGRP_AssA"),
}

CASES = {"tud": ("TUD", "pymot_test"), "toy": ("TOY", "toytracker")}


def case_files(repo, case):
    benchmark, tracker = CASES[case]
    root = repo / "tests" / "data" / "mot" / case
    expected = json.loads((root / "expected.json").read_text())
    names = sorted(k for k in expected if k != "COMBINED")
    gts = [root / "gt" / f"{benchmark}-train" / n / "gt" / "gt.txt" for n in names]
    preds = [root / "trackers" / f"{benchmark}-train" / tracker / "data" / f"{n}.txt" for n in names]
    lengths = []
    for n in names:
        ini = (root / "gt" / f"{benchmark}-train" / n / "seqinfo.ini").read_text()
        lengths.append(int(next(l.split("=")[1] for l in ini.splitlines() if l.startswith("seqLength"))))
    return expected, names, gts, preds, lengths


def value(result, family, field):
    v = result[family][field]
    return float(np.mean(v)) if isinstance(v, np.ndarray) else float(v)


def check_all_fields(result, expected):
    assert set(FIELDS) == set(expected)  # every field of the fixture is checked
    for name, (family, field) in FIELDS.items():
        assert value(result, family, field) == pytest.approx(expected[name], rel=0, abs=1e-12), name


@pytest.mark.parametrize("case", sorted(CASES))
def test_files_equal_reference_figures(repo, case):
    expected, names, gts, preds, lengths = case_files(repo, case)
    result = tgrsim.evaluate(gts, preds, seq_length=lengths, names=names)
    for name in names + ["COMBINED"]:
        check_all_fields(result[name], expected[name])


@pytest.mark.parametrize("case", sorted(CASES))
def test_arrays_equal_files(repo, case):
    expected, names, gts, preds, lengths = case_files(repo, case)
    for gt, pred, length, name in zip(gts, preds, lengths, names):
        gt_rows = np.loadtxt(gt, delimiter=",", ndmin=2)
        pred_rows = np.loadtxt(pred, delimiter=",", ndmin=2)
        from_arrays = tgrsim.evaluate(gt_rows, pred_rows, seq_length=length)
        check_all_fields(from_arrays, expected[name])
        from_files = tgrsim.evaluate(str(gt), pred, seq_length=length)  # str and pathlib paths
        for family, fields in from_files.items():
            for field, v in fields.items():
                np.testing.assert_array_equal(np.asarray(from_arrays[family][field]), np.asarray(v))


def test_trackeval_layout_of_result(repo):
    _, _, gts, preds, lengths = case_files(repo, "toy")
    result = tgrsim.evaluate(gts[0], preds[0], seq_length=lengths[0])
    assert set(result) == {"HOTA", "CLEAR", "Identity", "Count", "TGR_HOTA", "TGRP_HOTA"}
    hota = result["HOTA"]["HOTA"]
    assert isinstance(hota, np.ndarray) and hota.shape == (19,)  # TrackEval's alphas 0.05 .. 0.95
    assert isinstance(result["CLEAR"]["IDSW"], int)
    assert isinstance(result["Identity"]["IDF1"], float)
    only = tgrsim.evaluate(gts[0], preds[0], metrics="HOTA")
    assert set(only) == {"HOTA", "Count"}


def test_hand_derived_perfect_tracker():
    # two people for three frames, the tracker equal to the ground truth: every figure is perfect
    gt = np.array([[f, i, 10 + 100 * i, 20, 40, 80, 1, 1, 1.0] for f in (1, 2, 3) for i in (1, 2)])
    pred = np.array([[f, 7 + i, 10 + 100 * i, 20, 40, 80, 1, -1, -1, -1] for f in (1, 2, 3) for i in (1, 2)])
    result = tgrsim.evaluate(gt, pred)
    assert np.all(result["HOTA"]["HOTA"] == 1.0)
    assert result["CLEAR"]["MOTA"] == 1.0 and result["CLEAR"]["IDSW"] == 0
    assert result["Identity"]["IDF1"] == 1.0
    assert result["Count"]["GT_Dets"] == 6 and result["Count"]["IDs"] == 2


@pytest.mark.parametrize(
    "gt, pattern",
    [
        (np.array([["a"] * 9]), "numpy array of numbers"),
        (np.zeros((2, 3, 9)), "2-D array"),
        (np.array([[1, 1, 0, 0, 10, 10, 1, 1, np.nan]]), r"gt \(array; rows counted from 1\):1"),
        (np.array([[1, 1, 0, 0, -10, 10, 1, 1, 1]]), r":1: .*-10"),
        (np.array([[1, 1, 0, 0]]), r":1: "),
        ("/nonexistent/gt.txt", "/nonexistent/gt.txt"),
        (42, "a path or a numpy array"),
    ],
)
def test_bad_arguments_raise_value_error(gt, pattern):
    pred = np.array([[1, 1, 0, 0, 10, 10, 1, -1, -1, -1]])
    with pytest.raises(ValueError, match=pattern):
        tgrsim.evaluate(gt, pred)


def test_bad_lists_and_metrics_raise(repo):
    _, _, gts, preds, _ = case_files(repo, "toy")
    with pytest.raises(ValueError, match="as many"):
        tgrsim.evaluate(gts, preds[:1])
    with pytest.raises(ValueError, match="names"):
        tgrsim.evaluate(gts, preds, names=["one"])
    with pytest.raises(ValueError, match="NOPE"):
        tgrsim.evaluate(gts[0], preds[0], metrics="HOTA,NOPE")
    with pytest.raises(ValueError, match="seq_length"):
        tgrsim.evaluate(gts[0], preds[0], seq_length=0)
