#!/usr/bin/python3
"""Writes a tiny synthetic data folder in the layout of `tgrsim det-data` (COCO json, JPEG frames):
coloured "people" (a body rectangle with a lighter head-shoulder block on top) on noise, some of them
half hidden behind a grey occluder, for developing and testing detector/train.py without the simulator.

  tests/detector/make_fake_coco.py OUT [--frames 8] [--size 512] [--seed 1]
"""

import argparse
import json
import os

import numpy as np
from PIL import Image


def person_boxes(rng, size):
    h = float(rng.uniform(0.05, 0.45)) * size
    w = h * float(rng.uniform(0.3, 0.45))
    x = float(rng.uniform(-0.2 * w, size - 0.8 * w))
    y = float(rng.uniform(0, size - h))
    return [x, y, w, h], [x + 0.1 * w, y, 0.8 * w, 0.3 * h]


def clip(box, size):
    x0, y0 = max(0.0, box[0]), max(0.0, box[1])
    x1, y1 = min(float(size), box[0] + box[2]), min(float(size), box[1] + box[3])
    return [x0, y0, max(0.0, x1 - x0), max(0.0, y1 - y0)]


def write_split(out, split, sequences, frames, size, rng, start_ids):
    image_id, ann_id = start_ids
    coco = {"images": [], "annotations": [], "categories": [{"id": 1, "name": "whole_body"}, {"id": 2, "name": "head_shoulder"}]}
    for s in range(sequences):
        sequence = f"{split[:2].upper()}{s:02d}_original"
        os.makedirs(os.path.join(out, "images", sequence), exist_ok=True)
        seq = {"images": [], "annotations": [], "categories": coco["categories"]}
        for f in range(frames):
            pixels = rng.integers(0, 256, size=(size, size, 3), dtype=np.uint8)
            pixels = (pixels // 2 + 64).astype(np.uint8)
            name = f"images/{sequence}/{f + 1:06d}.jpg"
            image = {"id": image_id, "file_name": name, "width": size, "height": size, "sequence": sequence,
                     "frame": f + 1, "split": split, "group": s + 1, "round": 0}
            anns = []
            for track in range(int(rng.integers(1, 6))):
                wb, hs = person_boxes(rng, size)
                colour = rng.integers(0, 160, size=3)
                xi, yi = int(round(wb[0])), int(round(wb[1]))
                pixels[max(0, yi):int(round(wb[1] + wb[3])), max(0, xi):int(round(wb[0] + wb[2]))] = colour
                pixels[max(0, int(round(hs[1]))):int(round(hs[1] + hs[3])), max(0, int(round(hs[0]))):int(round(hs[0] + hs[2]))] = colour + 90
                hidden = 0.0
                if rng.random() < 0.3:  # an occluder over the lower part (hs stays visible)
                    cut = wb[1] + wb[3] * float(rng.uniform(0.35, 1.0))
                    pixels[int(cut):int(round(wb[1] + wb[3])), max(0, xi - 3):int(round(wb[0] + wb[2])) + 3] = 128
                    hidden = (wb[1] + wb[3] - cut) / wb[3]
                for cat, box, vis in ((1, wb, 1.0 - hidden), (2, hs, 1.0)):
                    full = box[2] * box[3]
                    c = clip(box, size)
                    inside = c[2] * c[3] / full
                    anns.append({"id": ann_id, "image_id": image_id, "category_id": cat, "bbox": c, "area": c[2] * c[3],
                                 "iscrowd": 0, "track_id": track + 1, "visibility": vis * inside, "truncation": 1.0 - inside,
                                 "tight_bbox": c})
                    ann_id += 1
            Image.fromarray(pixels).save(os.path.join(out, name), quality=95)
            for target in (coco, seq):
                target["images"].append(image)
                target["annotations"].extend(anns)
            image_id += 1
        with open(os.path.join(out, "annotations", "sequences", sequence + ".json"), "w") as fp:
            json.dump(seq, fp)
    with open(os.path.join(out, "annotations", split + ".json"), "w") as fp:
        json.dump(coco, fp)
    return image_id, ann_id


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("out")
    parser.add_argument("--frames", type=int, default=8, help="frames per sequence (2 train, 1 test sequences)")
    parser.add_argument("--size", type=int, default=512)
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    rng = np.random.default_rng(args.seed)
    os.makedirs(os.path.join(args.out, "annotations", "sequences"), exist_ok=True)
    ids = write_split(args.out, "train", 2, args.frames, args.size, rng, (1, 1))
    write_split(args.out, "test", 1, args.frames, args.size, rng, ids)


if __name__ == "__main__":
    main()
