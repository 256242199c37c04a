#!/usr/bin/python3
"""A tracker written in Python, scored by the harness through the `tgrsim` module.

The module generates a tour frame by frame (the RGB frame and its exact ground truth); this
script makes noisy detections from the ground truth, tracks them with a greedy IoU tracker (each
detection joins the track whose last box overlaps it most, above 0.3; else it starts a track), and
scores the tracks with the harness's evaluator (TrackEval's HOTA, CLEAR, Identity and TGR_HOTA).

    PYTHONPATH=$(scripts/pythonpath.sh) examples/python/iou_tracker.py scenarios/tour_default.yaml --duration 20
"""

import argparse

import numpy as np

import tgrsim


def iou(a, b):
    """IoU of boxes (left, top, width, height)."""
    ax2, ay2, bx2, by2 = a[0] + a[2], a[1] + a[3], b[0] + b[2], b[1] + b[3]
    w = max(0.0, min(ax2, bx2) - max(a[0], b[0]))
    h = max(0.0, min(ay2, by2) - max(a[1], b[1]))
    inter = w * h
    union = a[2] * a[3] + b[2] * b[3] - inter
    return inter / union if union > 0 else 0.0


class GreedyIouTracker:
    """Greedy IoU association; a track not matched for max_age frames is dropped."""

    def __init__(self, min_iou=0.3, max_age=5):
        self.min_iou = min_iou
        self.max_age = max_age
        self.tracks = {}  # id -> [box, frames since matched]
        self.next_id = 1

    def step(self, boxes):
        pairs = sorted(
            ((iou(t[0], b), tid, k) for tid, t in self.tracks.items() for k, b in enumerate(boxes)), reverse=True
        )
        taken_tracks, taken_boxes, out = set(), set(), []
        for overlap, tid, k in pairs:
            if overlap < self.min_iou:
                break
            if tid in taken_tracks or k in taken_boxes:
                continue
            taken_tracks.add(tid)
            taken_boxes.add(k)
            self.tracks[tid] = [boxes[k], 0]
            out.append((tid, boxes[k]))
        for k, box in enumerate(boxes):
            if k not in taken_boxes:
                self.tracks[self.next_id] = [box, 0]
                out.append((self.next_id, box))
                self.next_id += 1
        for tid in list(self.tracks):
            if tid not in taken_tracks and all(tid != o[0] for o in out):
                self.tracks[tid][1] += 1
                if self.tracks[tid][1] > self.max_age:
                    del self.tracks[tid]
        return out


def run(scenario_path, duration_s, seed=1, jitter_px=2.0, miss_rate=0.05):
    """Generates the scenario's tour, tracks noisy ground-truth detections, returns the scores."""
    scenario = tgrsim.Scenario.load(scenario_path, overrides={"duration_s": duration_s})
    rng = np.random.default_rng(seed)  # every draw from a seeded generator
    tracker = GreedyIouTracker()
    gt_rows, track_rows = [], []
    # images=False: this tracker needs only boxes, so the generator renders only what the ground truth needs
    for frame in tgrsim.Generator(scenario, images=False):
        rows = frame.gt["mot_wb"]  # the rows gt/gt.txt holds for this frame
        gt_rows.append(rows)
        considered = rows[rows[:, 6] == 1]  # the consider flag: visible enough to be scored
        keep = rng.random(len(considered)) >= miss_rate
        boxes = [r[2:6] + rng.normal(0.0, jitter_px, 4) * [1, 1, 0.5, 0.5] for r in considered[keep]]
        for tid, box in tracker.step(boxes):
            track_rows.append([frame.index, tid, *box, 1.0, -1, -1, -1])
    gt = np.concatenate(gt_rows) if gt_rows else np.zeros((0, 9))
    tracks = np.array(track_rows) if track_rows else np.zeros((0, 10))
    return tgrsim.evaluate(gt, tracks, seq_length=len(gt_rows))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenario")
    parser.add_argument("--duration", type=float, default=20.0, help="seconds of the tour")
    args = parser.parse_args()
    scores = run(args.scenario, args.duration)
    print(f"HOTA {np.mean(scores['HOTA']['HOTA']):.3f}  TGR_HOTA {np.mean(scores['TGR_HOTA']['TGR_HOTA']):.3f}  "
          f"MOTA {scores['CLEAR']['MOTA']:.3f}  IDF1 {scores['Identity']['IDF1']:.3f}  IDSW {scores['CLEAR']['IDSW']}")


if __name__ == "__main__":
    main()
