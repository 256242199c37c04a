#!/usr/bin/python3
"""Scores det-eval's detections with pycocotools' own COCOeval and compares with det-eval's figures.

  coco_ap.py --cocoapi PYTHONAPI_DIR --data DET_DATA_DIR --detections DETS.json --figures FIGS.json
             [--split test] [--min-visibility 0.5] [--tolerance 1e-3]

PYTHONAPI_DIR is the PythonAPI folder of cocodataset/cocoapi, fetched into a scratch folder (nothing
of it is in this project). Its C extension (`_mask`, Cython) is not built: a few lines of numpy
below stand in for the one function bounding-box evaluation calls, `iou` (pycocotools' bbIou:
intersection over union, or over the detection's area for a crowd box), and a do-nothing
matplotlib lets coco.py import (it draws only in showAnns). NumPy 1.24 dropped the `np.float`
alias cocoeval.py uses; it is set back to `float`.

The ground truth is det-data's annotations/<split>.json restricted to the images det-eval scored
(the images named in --figures' image list, or all), with the rule det-eval states: a person whose
part is less visible than --min-visibility becomes `iscrowd: 1` (COCO's ignore region). Then
COCOeval(iouType="bbox") runs evaluate / accumulate, and per category AP50:95, AP50, AP75 (its
precision at maxDets 100, mean over recall points with precision > -1) and AR100 are compared with
det-eval's JSON. Exits 1 when a figure differs by more than --tolerance.
"""

import argparse
import json
import os
import sys
import tempfile
import types

import numpy as np


def bb_iou(dt, gt, iscrowd):
    """pycocotools' bbIou for lists of [x, y, w, h]: an m x n array, [d, g]."""
    if len(dt) == 0 or len(gt) == 0:
        return []
    d = np.asarray(dt, dtype=np.float64).reshape(-1, 4)
    g = np.asarray(gt, dtype=np.float64).reshape(-1, 4)
    crowd = np.asarray(iscrowd, dtype=bool)
    w = np.minimum(d[:, None, 0] + d[:, None, 2], g[None, :, 0] + g[None, :, 2]) - np.maximum(d[:, None, 0], g[None, :, 0])
    h = np.minimum(d[:, None, 1] + d[:, None, 3], g[None, :, 1] + g[None, :, 3]) - np.maximum(d[:, None, 1], g[None, :, 1])
    inter = np.where((w > 0) & (h > 0), w * h, 0.0)
    d_area = (d[:, 2] * d[:, 3])[:, None]
    g_area = (g[:, 2] * g[:, 3])[None, :]
    union = np.where(crowd[None, :], d_area, d_area + g_area - inter)
    with np.errstate(invalid="ignore", divide="ignore"):
        out = np.where(inter > 0, inter / union, 0.0)
    return out


def install_stand_ins():
    mask = types.ModuleType("pycocotools._mask")
    mask.iou = bb_iou

    def unsupported(*_args, **_kwargs):
        raise NotImplementedError("segmentation masks are not needed for bbox evaluation")

    for name in ("merge", "frPyObjects", "encode", "decode", "area", "toBbox"):
        setattr(mask, name, unsupported)
    sys.modules["pycocotools._mask"] = mask
    matplotlib = types.ModuleType("matplotlib")
    pyplot = types.ModuleType("matplotlib.pyplot")
    collections = types.ModuleType("matplotlib.collections")
    patches = types.ModuleType("matplotlib.patches")
    collections.PatchCollection = object
    patches.Polygon = object
    matplotlib.pyplot, matplotlib.collections, matplotlib.patches = pyplot, collections, patches
    sys.modules.update({"matplotlib": matplotlib, "matplotlib.pyplot": pyplot,
                        "matplotlib.collections": collections, "matplotlib.patches": patches})
    if not hasattr(np, "float"):
        np.float = float  # the alias cocoeval.py uses (removed in NumPy 1.24)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--cocoapi", required=True, help="cocodataset/cocoapi's PythonAPI folder (scratch)")
    parser.add_argument("--data", required=True, help="tgrsim det-data folder")
    parser.add_argument("--detections", required=True, help="det-eval --detections file (COCO results)")
    parser.add_argument("--figures", required=True, help="det-eval --json file")
    parser.add_argument("--split", default="test")
    parser.add_argument("--min-visibility", type=float, default=0.5)
    parser.add_argument("--tolerance", type=float, default=1e-3)
    args = parser.parse_args()

    install_stand_ins()
    sys.path.insert(0, os.path.abspath(args.cocoapi))
    from pycocotools.coco import COCO  # noqa: E402 (theirs, from the scratch folder)
    from pycocotools.cocoeval import COCOeval  # noqa: E402

    with open(os.path.join(args.data, "annotations", args.split + ".json")) as f:
        gt = json.load(f)
    with open(args.detections) as f:
        dets = json.load(f)
    with open(args.figures) as f:
        ours = json.load(f)
    # the images det-eval scored: every one of the split unless it took every K-th
    scored = set(ours.get("image_ids", [image["id"] for image in gt["images"]]))
    gt["images"] = [image for image in gt["images"] if image["id"] in scored]
    gt["annotations"] = [a for a in gt["annotations"] if a["image_id"] in scored]
    for a in gt["annotations"]:
        a["iscrowd"] = 1 if (a.get("iscrowd", 0) or a["visibility"] < args.min_visibility) else 0
    with tempfile.TemporaryDirectory() as scratch:
        gt_path = os.path.join(scratch, "gt.json")
        with open(gt_path, "w") as f:
            json.dump(gt, f)
        coco_gt = COCO(gt_path)
        coco_dt = coco_gt.loadRes(args.detections) if dets else None
    worst = 0.0
    names = {1: "whole_body", 2: "head_shoulder"}
    print(f"{'class':14s} {'figure':8s} {'pycocotools':>12s} {'det-eval':>12s} {'difference':>11s}")
    for category in (1, 2):
        evaluation = COCOeval(coco_gt, coco_dt, iouType="bbox")
        evaluation.params.catIds = [category]
        evaluation.evaluate()
        evaluation.accumulate()
        precision = evaluation.eval["precision"][:, :, 0, 0, -1]  # T x R, area all, maxDets 100
        recall = evaluation.eval["recall"][:, 0, 0, -1]

        def mean_defined(values):
            values = values[values > -1]
            return float(np.mean(values)) if values.size else -1.0

        theirs = {"AP50_95": mean_defined(precision), "AP50": mean_defined(precision[0]),
                  "AP75": mean_defined(precision[5]), "AR100": mean_defined(recall)}
        mine = ours["classes"][names[category]]
        for key, value in theirs.items():
            our_value = mine.get(key, -1.0)
            difference = abs(our_value - value)
            worst = max(worst, difference)
            print(f"{names[category]:14s} {key:8s} {value:12.6f} {our_value:12.6f} {difference:11.2e}")
    print(f"largest difference {worst:.2e} (tolerance {args.tolerance:g})")
    return 0 if worst <= args.tolerance else 1


if __name__ == "__main__":
    sys.exit(main())
