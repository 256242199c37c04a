#!/usr/bin/python3
"""Trains tgrsim's learned person detector (whole body and head-shoulder in one network, anchor-free,
CenterNet-style) on frames written by `tgrsim det-data` (COCO json), on CPU, seeded, and exports it
as ONNX for OpenCV DNN.

  detector/train.py --data DIR --out models [--epochs 30] [--seed 1] [--threads 2] [--max-minutes 60]
                    [--max-images N] [--max-steps N] [--batch 16] [--crop 384] [--fixtures DIR]

Data: DIR/annotations/train.json (and test.json, evaluated at the end when present), COCO with
categories 1 whole_body and 2 head_shoulder, bbox = the amodal box [x, y, w, h] in the frame's
pixels, visibility per annotation. Frames are resized once to 512 x 512 (bilinear, half-pixel
centres, no anti-aliasing: OpenCV's INTER_LINEAR) and cached as uint8. Training sees random square
crops of --crop px (scale jitter 0.8-1.25, horizontal flips, brightness / contrast jitter); people
with visibility >= 0.3 are positives, the others (and people cut to under half by the crop, and
boxes under 2 px) are "ignore": no heatmap penalty around their centre. Loss: penalty-reduced focal
loss on Gaussian heatmaps (CenterNet's radius at IoU 0.7), L1 on the centre offsets and on the
log box sizes at the centres; AdamW with a one-cycle schedule; seeded and deterministic (same seed,
data and threads give the same weights; --max-minutes, a safety stop, is the one exception).

Network (see NET_DOC): a stride-2 stem, depthwise-separable stages to stride 32, a light FPN back to
stride 4, one heatmap head and one box head (depthwise 3x3 + 1x1 + 1x1 outputs).

ONNX contract (the C++ decoder relies on exactly this):
  input  `image`   float32 [N, 3, 512, 512], RGB, pixel / 255 in [0, 1] (the whole frame resized to
                   512 x 512, bilinear); the ImageNet normalisation is inside the graph. Dynamic batch.
  output `heatmap` float32 [N, 2, 128, 128], sigmoid applied; class 0 whole body, 1 head-shoulder.
                   Stride 4.
  output `boxes`   float32 [N, 8, 128, 128]; for class c: channels 4c+0, 4c+1 the box centre's offset
                   (x, y) inside the cell, centre_x_px = (col + ch[4c+0]) * 4, centre_y_px = (row +
                   ch[4c+1]) * 4 in input pixels; channels 4c+2, 4c+3 the box width and height in
                   input pixels (exp applied in the graph, positive).
  opset 11; ops Conv, BatchNormalization (the input normalisation), Relu, Add, Resize (nearest),
  Sigmoid, Exp, Concat only; Identity nodes fed by initializers are rewritten (OpenCV 4.6).

Writes OUT/detector.onnx and OUT/detector_card.json (command, seed, data, counts, steps, time,
threads, peak memory, MACs, the contract, AP50 on the test split by a numpy decoder: 3x3 max-pool
peaks, score >= 0.05, top 100 per class; positives visibility >= 0.5, detections matching a less
visible person ignored). With --fixtures DIR: frame_K.png (the exact 512 x 512 network input),
heatmap_K.npy (2, 16384) and boxes_K.npy (8, 16384) (PyTorch's eval-mode outputs), K = 0, 1, 2, and
fixtures.json, for the C++ parity test. Bad input exits with code 2 and one message naming the file.
"""

import argparse
import json
import math
import os
import random
import resource
import shutil
import sys
import tempfile
import time

import numpy as np
import onnx
import torch
import torch.nn as nn
import torch.nn.functional as F
from onnx import numpy_helper
from PIL import Image

INPUT = 512
STRIDE = 4
OUT = INPUT // STRIDE
CLASSES = ("whole_body", "head_shoulder")  # class c <-> COCO category_id c + 1
MEAN = np.array([0.485, 0.456, 0.406], dtype=np.float32)  # ImageNet, RGB in [0, 1]
STD = np.array([0.229, 0.224, 0.225], dtype=np.float32)
TRAIN_MIN_VISIBILITY = 0.3
CALIBRATION_MIN_VISIBILITY = 0.3  # a detection of a person at least this visible is a true one
EVAL_MIN_VISIBILITY = 0.5
SCORE_THRESHOLD = 0.05
TOP_K = 100
NET_DOC = ("stem 3x3/2 3->16, 3x3/2 16->32, dw-separable blocks (dw 3x3 + 1x1, residual when the shape "
           "holds): stride 4 32 x1, stride 8 64 x3, stride 16 128 x4, stride 32 256 x3; FPN: 1x1 laterals "
           "to 96 (strides 32, 16, 8) and 32 (stride 4), nearest 2x upsampling + Add, a dw-separable block "
           "after each merge; heads at stride 4 on 32 channels: heatmap dw 3x3 + 1x1 32->48 + 1x1 48->2 "
           "(+ sigmoid), boxes dw 3x3 + 1x1 32->48 + four 1x1 48->2 (offsets; exp on sizes); ReLU, BatchNorm "
           "folded into the convolutions at export")
CONTRACT = {
    "input": {"name": "image", "shape": ["N", 3, INPUT, INPUT], "type": "float32",
              "values": "RGB, pixel / 255 in [0, 1]; the whole frame resized to 512 x 512, bilinear; normalisation inside the graph"},
    "heatmap": {"name": "heatmap", "shape": ["N", 2, OUT, OUT], "type": "float32",
                "values": "sigmoid applied; class 0 whole_body (COCO category 1), class 1 head_shoulder (category 2); stride 4"},
    "boxes": {"name": "boxes", "shape": ["N", 8, OUT, OUT], "type": "float32",
              "values": "class c: ch 4c+0, 4c+1 centre offset in the cell, centre_x_px = (col + ch[4c+0]) * 4, "
                        "centre_y_px = (row + ch[4c+1]) * 4 (input pixels); ch 4c+2, 4c+3 box width, height in input pixels (exp applied)"},
    "opset": 11,
    "decoder": "3x3 max-pool peaks, score >= 0.05, top 100 per class, boxes scaled by frame_size / 512",
}


class BadInput(Exception):
    pass


def fail(message):
    print(message, file=sys.stderr)
    sys.exit(2)


# ----------------------------------------------------------------------------------------- data


def resize_bilinear(rgb, out_h, out_w):
    """uint8 H x W x 3 -> out_h x out_w x 3, bilinear with half-pixel centres and no anti-aliasing
    (OpenCV's INTER_LINEAR; at exactly half size the mean of each 2 x 2 block, as OpenCV's fast path)."""
    h, w = rgb.shape[:2]
    if (h, w) == (out_h, out_w):
        return rgb
    src = rgb.astype(np.float32)
    if h == 2 * out_h and w == 2 * out_w:
        out = 0.25 * (src[0::2, 0::2] + src[1::2, 0::2] + src[0::2, 1::2] + src[1::2, 1::2])
        return np.clip(np.floor(out + 0.5), 0, 255).astype(np.uint8)

    def axis(n_in, n_out):
        pos = np.clip((np.arange(n_out, dtype=np.float64) + 0.5) * (n_in / n_out) - 0.5, 0, n_in - 1)
        lo = np.floor(pos).astype(np.int64)
        hi = np.minimum(lo + 1, n_in - 1)
        return lo, hi, (pos - lo).astype(np.float32)

    y0, y1, fy = axis(h, out_h)
    x0, x1, fx = axis(w, out_w)
    rows = src[y0] * (1 - fy)[:, None, None] + src[y1] * fy[:, None, None]
    out = rows[:, x0] * (1 - fx)[None, :, None] + rows[:, x1] * fx[None, :, None]
    return np.clip(np.floor(out + 0.5), 0, 255).astype(np.uint8)


def load_coco(data, split, required):
    """Parsed and checked COCO of one split: list of images, each a dict with `file`, `width`,
    `height`, `boxes` (K x 4 float, x y w h in the frame's pixels), `classes` (K), `visibility` (K).
    None when the split is optional and absent."""
    path = os.path.join(data, "annotations", f"{split}.json")
    if not os.path.isfile(path):
        if required:
            raise BadInput(f"{path}: no such file (expected the COCO layout that tgrsim det-data writes: DIR/annotations/{split}.json)")
        return None
    try:
        with open(path) as f:
            coco = json.load(f)
    except (OSError, ValueError) as error:
        raise BadInput(f"{path}: not readable as JSON ({error})")
    if not isinstance(coco, dict):
        raise BadInput(f"{path}: not a COCO file (the top level is not an object)")
    for key in ("images", "annotations", "categories"):
        if not isinstance(coco.get(key), list):
            raise BadInput(f"{path}: not a COCO file (no '{key}' list)")
    names = {}
    for i, category in enumerate(coco["categories"]):
        if not isinstance(category, dict) or "id" not in category:
            raise BadInput(f"{path}: categories[{i}]: not a category with an 'id'")
        names[category["id"]] = category.get("name")
    if sorted(names) != [1, 2]:
        raise BadInput(f"{path}: categories: ids {sorted(names)}, expected exactly 1 (whole_body) and 2 (head_shoulder)")
    images, by_id = [], {}
    for i, record in enumerate(coco["images"]):
        if not isinstance(record, dict):
            raise BadInput(f"{path}: images[{i}]: not an object")
        for key in ("id", "file_name", "width", "height"):
            if key not in record:
                raise BadInput(f"{path}: images[{i}]: no '{key}'")
        if not isinstance(record["file_name"], str) or not record["file_name"]:
            raise BadInput(f"{path}: images[{i}].file_name: not a file name")
        try:
            width, height = int(record["width"]), int(record["height"])
        except (TypeError, ValueError):
            raise BadInput(f"{path}: images[{i}]: width / height not integers")
        if width <= 0 or height <= 0:
            raise BadInput(f"{path}: images[{i}]: size {width} x {height}")
        if record["id"] in by_id:
            raise BadInput(f"{path}: images[{i}].id: {record['id']} appears twice")
        image = {"id": record["id"], "file": os.path.join(data, record["file_name"]), "file_name": record["file_name"],
                 "width": width, "height": height, "index": i, "anns": []}
        by_id[record["id"]] = image
        images.append(image)
    for i, ann in enumerate(coco["annotations"]):
        if not isinstance(ann, dict):
            raise BadInput(f"{path}: annotations[{i}]: not an object")
        for key in ("image_id", "category_id", "bbox"):
            if key not in ann:
                raise BadInput(f"{path}: annotations[{i}]: no '{key}'")
        if ann["image_id"] not in by_id:
            raise BadInput(f"{path}: annotations[{i}].image_id: {ann['image_id']} is no image of the file")
        if ann["category_id"] not in (1, 2):
            raise BadInput(f"{path}: annotations[{i}].category_id: {ann['category_id']}, expected 1 (whole_body) or 2 (head_shoulder)")
        box = ann["bbox"]
        try:
            box = [float(v) for v in box]
            visibility = float(ann.get("visibility", 1.0))
        except (TypeError, ValueError):
            raise BadInput(f"{path}: annotations[{i}]: bbox / visibility not numbers")
        if len(box) != 4 or not all(math.isfinite(v) for v in box) or box[2] < 0 or box[3] < 0:
            raise BadInput(f"{path}: annotations[{i}].bbox: {ann['bbox']}, expected [x, y, w, h] with w, h >= 0")
        by_id[ann["image_id"]]["anns"].append((box, ann["category_id"] - 1, visibility))
    for image in images:
        anns = image.pop("anns")
        image["boxes"] = np.array([a[0] for a in anns], dtype=np.float32).reshape(-1, 4)
        image["classes"] = np.array([a[1] for a in anns], dtype=np.int64)
        image["visibility"] = np.array([a[2] for a in anns], dtype=np.float32)
    return images, path


def load_frames(images, json_path, log):
    """uint8 N x 512 x 512 x 3 (RGB), every frame resized once; boxes rescaled to 512 alongside."""
    frames = np.empty((len(images), INPUT, INPUT, 3), dtype=np.uint8)
    start = time.time()
    for n, image in enumerate(images):
        if not os.path.isfile(image["file"]):
            raise BadInput(f"{image['file']}: no such file (images[{image['index']}].file_name of {json_path})")
        try:
            with Image.open(image["file"]) as pil:
                rgb = np.asarray(pil.convert("RGB"))
        except (OSError, ValueError) as error:
            raise BadInput(f"{image['file']}: not a readable image ({error}; images[{image['index']}] of {json_path})")
        if rgb.shape[:2] != (image["height"], image["width"]):
            raise BadInput(f"{image['file']}: {rgb.shape[1]} x {rgb.shape[0]} px, but images[{image['index']}] of "
                           f"{json_path} says {image['width']} x {image['height']}")
        frames[n] = resize_bilinear(rgb, INPUT, INPUT)
        sx, sy = INPUT / image["width"], INPUT / image["height"]
        image["boxes512"] = image["boxes"] * np.array([sx, sy, sx, sy], dtype=np.float32)
        if (n + 1) % 500 == 0:
            log(f"  {n + 1}/{len(images)} frames loaded, {time.time() - start:.0f} s")
    return frames


# ------------------------------------------------------------------------------------- targets


def gaussian_radius(h, w, min_overlap=0.7):
    """CenterNet's radius (in output cells) for a box of h x w cells."""
    a1, b1, c1 = 1, h + w, w * h * (1 - min_overlap) / (1 + min_overlap)
    r1 = (b1 + math.sqrt(b1 ** 2 - 4 * a1 * c1)) / 2
    a2, b2, c2 = 4, 2 * (h + w), (1 - min_overlap) * w * h
    r2 = (b2 + math.sqrt(b2 ** 2 - 4 * a2 * c2)) / 2
    a3, b3, c3 = 4 * min_overlap, -2 * min_overlap * (h + w), (min_overlap - 1) * w * h
    r3 = (b3 + math.sqrt(b3 ** 2 - 4 * a3 * c3)) / 2
    return min(r1, r2, r3)


def draw_gaussian(plane, cx, cy, radius):
    """plane = max(plane, Gaussian of sigma (2r + 1) / 6 centred on cell (cx, cy), radius r cells)."""
    h, w = plane.shape
    sigma = (2 * radius + 1) / 6.0
    x0, x1 = max(0, cx - radius), min(w, cx + radius + 1)
    y0, y1 = max(0, cy - radius), min(h, cy + radius + 1)
    if x0 >= x1 or y0 >= y1:
        return
    ys = np.arange(y0, y1, dtype=np.float32)[:, None] - cy
    xs = np.arange(x0, x1, dtype=np.float32)[None, :] - cx
    g = np.exp(-(xs * xs + ys * ys) / (2 * sigma * sigma))
    np.maximum(plane[y0:y1, x0:x1], g, out=plane[y0:y1, x0:x1])


def make_targets(boxes, classes, positive, size):
    """Targets of one crop of size x size px: heatmap (2, S, S), ignore mask (2, S, S, 1 = no loss),
    and the positives' (class, cell index, offset x, y, log w, log h)."""
    s = size // STRIDE
    heat = np.zeros((2, s, s), dtype=np.float32)
    ignore = np.zeros((2, s, s), dtype=np.float32)
    centres = []
    for box, c, pos in zip(boxes, classes, positive):
        x, y, w, h = box
        cx, cy = (x + w / 2) / STRIDE, (y + h / 2) / STRIDE
        ix, iy = min(s - 1, max(0, int(cx))), min(s - 1, max(0, int(cy)))
        radius = max(0, int(gaussian_radius(h / STRIDE, w / STRIDE)))
        if pos:
            draw_gaussian(heat[c], ix, iy, radius)
            centres.append((c, iy * s + ix, cx - ix, cy - iy, math.log(w), math.log(h)))
        else:
            draw_gaussian(ignore[c], ix, iy, max(1, radius))
    ignore = ((ignore > 0.05) & (heat < 1.0)).astype(np.float32)
    return heat, ignore, centres


def sample_batch(frames, images, order, rng, crop, augment=True):
    """A training batch: one random crop of each frame in `order` (uint8 -> float in [0, 1])."""
    n = len(order)
    x = np.empty((n, crop, crop, 3), dtype=np.float32)
    heats, ignores, centres = [], [], []
    for b, index in enumerate(order):
        image = images[index]
        scale = math.exp(rng.uniform(math.log(0.8), math.log(1.25))) if augment else 1.0
        side = min(INPUT, int(round(crop / scale)))
        x0 = int(rng.integers(0, INPUT - side + 1))
        y0 = int(rng.integers(0, INPUT - side + 1))
        patch = frames[index, y0:y0 + side, x0:x0 + side]
        if side != crop:
            patch = np.asarray(Image.fromarray(patch).resize((crop, crop), Image.BILINEAR))
        k = crop / side
        boxes = image["boxes512"].copy()
        full = boxes.copy()
        boxes[:, 0] -= x0
        boxes[:, 1] -= y0
        # clip to the crop: the share left inside decides whether the person still counts
        bx0 = np.clip(boxes[:, 0], 0, side)
        by0 = np.clip(boxes[:, 1], 0, side)
        bx1 = np.clip(boxes[:, 0] + boxes[:, 2], 0, side)
        by1 = np.clip(boxes[:, 1] + boxes[:, 3], 0, side)
        inside = (bx1 - bx0) * (by1 - by0) / np.maximum(full[:, 2] * full[:, 3], 1e-6)
        clipped = np.stack([bx0, by0, bx1 - bx0, by1 - by0], axis=1) * k
        flip = augment and rng.random() < 0.5
        if flip:
            patch = patch[:, ::-1]
            clipped[:, 0] = crop - clipped[:, 0] - clipped[:, 2]
        keep = (clipped[:, 2] > 0) & (clipped[:, 3] > 0)
        positive = (image["visibility"] >= TRAIN_MIN_VISIBILITY) & (inside >= 0.5) & \
                   (clipped[:, 2] >= 2) & (clipped[:, 3] >= 2)
        heat, ignore, cen = make_targets(clipped[keep], image["classes"][keep], positive[keep], crop)
        img = patch.astype(np.float32) / 255.0
        if augment:
            contrast = rng.uniform(0.75, 1.25)
            brightness = rng.uniform(-0.1, 0.1)
            img = np.clip((img - 0.5) * contrast + 0.5 + brightness, 0.0, 1.0)
        x[b] = img
        heats.append(heat)
        ignores.append(ignore)
        centres.append(cen)
    return (torch.from_numpy(np.ascontiguousarray(x.transpose(0, 3, 1, 2))), torch.from_numpy(np.stack(heats)),
            torch.from_numpy(np.stack(ignores)), centres)


# ------------------------------------------------------------------------------------- network


def cbr(cin, cout, k=3, stride=1, groups=1):
    return [nn.Conv2d(cin, cout, k, stride, k // 2, groups=groups, bias=False), nn.BatchNorm2d(cout), nn.ReLU(inplace=True)]


class DWBlock(nn.Module):
    """Depthwise 3x3 (stride s) + BN + ReLU, 1x1 + BN, residual Add when the shape holds, ReLU."""

    def __init__(self, cin, cout, stride=1):
        super().__init__()
        self.dw = nn.Sequential(*cbr(cin, cin, 3, stride, groups=cin))
        self.pw = nn.Sequential(nn.Conv2d(cin, cout, 1, bias=False), nn.BatchNorm2d(cout))
        self.residual = stride == 1 and cin == cout

    def forward(self, x):
        y = self.pw(self.dw(x))
        return F.relu(x + y if self.residual else y)


class Normalise(nn.Module):
    """(x - mean) / std as an inference-mode BatchNormalization (OpenCV imports it; no Sub / Div)."""

    def __init__(self):
        super().__init__()
        self.eps = 1e-5
        self.register_buffer("mean", torch.from_numpy(MEAN.copy()))
        self.register_buffer("var", torch.from_numpy(STD.astype(np.float64) ** 2 - self.eps).float())

    def forward(self, x):
        return F.batch_norm(x, self.mean, self.var, None, None, False, 0.0, self.eps)


class Detector(nn.Module):
    def __init__(self):
        super().__init__()
        self.normalise = Normalise()
        self.stem = nn.Sequential(*cbr(3, 16, 3, 2), *cbr(16, 32, 3, 2))             # stride 4
        self.c4 = nn.Sequential(DWBlock(32, 32))
        self.c8 = nn.Sequential(DWBlock(32, 64, 2), DWBlock(64, 64), DWBlock(64, 64))
        self.c16 = nn.Sequential(DWBlock(64, 128, 2), *[DWBlock(128, 128) for _ in range(3)])
        self.c32 = nn.Sequential(DWBlock(128, 256, 2), DWBlock(256, 256), DWBlock(256, 256))
        f, f4 = 96, 32
        self.lat32 = nn.Sequential(*cbr(256, f, 1))
        self.lat16 = nn.Sequential(*cbr(128, f, 1))
        self.lat8 = nn.Sequential(*cbr(64, f, 1))
        self.lat4 = nn.Sequential(*cbr(32, f4, 1))
        self.smooth16 = DWBlock(f, f)
        self.smooth8 = DWBlock(f, f)
        self.reduce8 = nn.Sequential(*cbr(f, f4, 1))
        self.smooth4 = DWBlock(f4, f4)
        hidden = 48
        self.heat_body = nn.Sequential(*cbr(f4, f4, 3, groups=f4), *cbr(f4, hidden, 1))
        self.heat_out = nn.Conv2d(hidden, 2, 1)
        self.box_body = nn.Sequential(*cbr(f4, f4, 3, groups=f4), *cbr(f4, hidden, 1))
        self.offset_out = nn.ModuleList([nn.Conv2d(hidden, 2, 1) for _ in CLASSES])
        self.size_out = nn.ModuleList([nn.Conv2d(hidden, 2, 1) for _ in CLASSES])
        nn.init.constant_(self.heat_out.bias, -2.19)
        for conv in self.offset_out:
            nn.init.normal_(conv.weight, std=0.01)
            nn.init.constant_(conv.bias, 0.5)
        for conv, size in zip(self.size_out, (48.0, 12.0)):
            nn.init.normal_(conv.weight, std=0.01)
            nn.init.constant_(conv.bias, math.log(size))

    def features(self, x):
        x = self.stem(self.normalise(x))
        c4 = self.c4(x)
        c8 = self.c8(c4)
        c16 = self.c16(c8)
        c32 = self.c32(c16)
        p16 = self.smooth16(self.lat16(c16) + F.interpolate(self.lat32(c32), scale_factor=2.0, mode="nearest"))
        p8 = self.smooth8(self.lat8(c8) + F.interpolate(p16, scale_factor=2.0, mode="nearest"))
        p4 = self.smooth4(self.lat4(c4) + F.interpolate(self.reduce8(p8), scale_factor=2.0, mode="nearest"))
        return p4

    def forward(self, x):
        """Training outputs: heatmap logits (N, 2, S, S), offsets and log sizes (N, 2 classes, 2, S, S)."""
        p4 = self.features(x)
        heat = self.heat_out(self.heat_body(p4))
        box = self.box_body(p4)
        offsets = torch.stack([conv(box) for conv in self.offset_out], 1)
        log_sizes = torch.stack([conv(box) for conv in self.size_out], 1)
        return heat, offsets, log_sizes


class ExportNet(nn.Module):
    """The contract's outputs: sigmoid heatmap, boxes [off0, size0, off1, size1] with exp on sizes."""

    def __init__(self, net):
        super().__init__()
        self.net = net

    def forward(self, x):
        p4 = self.net.features(x)
        heat = torch.sigmoid(self.net.heat_out(self.net.heat_body(p4)))
        box = self.net.box_body(p4)
        parts = []
        for offset, size in zip(self.net.offset_out, self.net.size_out):
            parts += [offset(box), torch.exp(size(box))]
        return heat, torch.cat(parts, 1)


def count_macs(net, size=INPUT):
    """Multiply-accumulates of the convolutions for one size x size frame (forward hooks)."""
    total = [0]

    def hook(module, _inputs, output):
        total[0] += output.numel() * (module.in_channels // module.groups) * module.kernel_size[0] * module.kernel_size[1]

    handles = [m.register_forward_hook(hook) for m in net.modules() if isinstance(m, nn.Conv2d)]
    was_training = net.training
    net.eval()
    with torch.no_grad():
        ExportNet(net)(torch.zeros(1, 3, size, size))
    net.train(was_training)
    for h in handles:
        h.remove()
    return total[0]


# ---------------------------------------------------------------------------------------- loss


def focal_loss(logits, target, ignore):
    """CenterNet's penalty-reduced focal loss (alpha 2, beta 4), summed and divided by the positives."""
    p = torch.sigmoid(logits).clamp(1e-4, 1 - 1e-4)
    log_p, log_1p = F.logsigmoid(logits).clamp(min=math.log(1e-4)), F.logsigmoid(-logits).clamp(min=math.log(1e-4))
    pos = (target >= 1.0).float()
    keep = 1.0 - ignore
    pos_loss = -(log_p * (1 - p) ** 2 * pos).sum()
    neg_loss = -(log_1p * p ** 2 * (1 - target) ** 4 * (1 - pos) * keep).sum()
    return (pos_loss + neg_loss) / pos.sum().clamp(min=1.0)


def box_losses(offsets, log_sizes, centres):
    """L1 on offsets and log sizes at the positives' centre cells."""
    n, _, _, s, _ = offsets.shape
    rows = [(b, c, idx, ox, oy, lw, lh) for b, cen in enumerate(centres) for (c, idx, ox, oy, lw, lh) in cen]
    if not rows:
        zero = offsets.sum() * 0.0
        return zero, zero
    t = torch.tensor(rows, dtype=torch.float64)
    b, c, idx = t[:, 0].long(), t[:, 1].long(), t[:, 2].long()
    off = offsets.reshape(n, 2, 2, s * s)[b, c, :, idx]
    size = log_sizes.reshape(n, 2, 2, s * s)[b, c, :, idx]
    return F.l1_loss(off, t[:, 3:5].float()), F.l1_loss(size, t[:, 5:7].float())


# ---------------------------------------------------------------------------------- evaluation


def infer(net, frames, batch=8):
    """Eval-mode contract outputs (numpy) of uint8 N x 512 x 512 x 3 frames."""
    export = ExportNet(net).eval()
    heats, boxes = [], []
    with torch.no_grad():
        for start in range(0, len(frames), batch):
            x = torch.from_numpy(frames[start:start + batch].astype(np.float32).transpose(0, 3, 1, 2) / 255.0)
            h, b = export(x)
            heats.append(h.numpy())
            boxes.append(b.numpy())
    return np.concatenate(heats), np.concatenate(boxes)


def decode(heat, boxes, width, height):
    """Detections of one frame: per class an array K x 5 (x0, y0, x1, y1, score) in the frame's pixels."""
    padded = np.pad(heat, ((0, 0), (1, 1), (1, 1)), constant_values=-np.inf)
    peak = np.max([padded[:, dy:dy + OUT, dx:dx + OUT] for dy in range(3) for dx in range(3)], axis=0)
    out = []
    sx, sy = width / INPUT, height / INPUT
    for c in range(2):
        rows, cols = np.nonzero((heat[c] == peak[c]) & (heat[c] >= SCORE_THRESHOLD))
        scores = heat[c, rows, cols]
        order = np.argsort(-scores, kind="stable")[:TOP_K]
        rows, cols, scores = rows[order], cols[order], scores[order]
        cx = (cols + boxes[4 * c + 0, rows, cols]) * STRIDE
        cy = (rows + boxes[4 * c + 1, rows, cols]) * STRIDE
        w, h = boxes[4 * c + 2, rows, cols], boxes[4 * c + 3, rows, cols]
        out.append(np.stack([(cx - w / 2) * sx, (cy - h / 2) * sy, (cx + w / 2) * sx, (cy + h / 2) * sy, scores], 1))
    return out


def iou_matrix(dets, gts):
    """IoU of K x 4 (x0 y0 x1 y1) against M x 4 (x y w h)."""
    gx0, gy0 = gts[:, 0], gts[:, 1]
    gx1, gy1 = gts[:, 0] + gts[:, 2], gts[:, 1] + gts[:, 3]
    iw = np.clip(np.minimum(dets[:, None, 2], gx1) - np.maximum(dets[:, None, 0], gx0), 0, None)
    ih = np.clip(np.minimum(dets[:, None, 3], gy1) - np.maximum(dets[:, None, 1], gy0), 0, None)
    inter = iw * ih
    area_d = (dets[:, 2] - dets[:, 0]) * (dets[:, 3] - dets[:, 1])
    union = area_d[:, None] + (gts[:, 2] * gts[:, 3])[None, :] - inter
    return inter / np.maximum(union, 1e-9)


def average_precision(images, detections, c):
    """AP at IoU 0.5 for class c, COCO's 101-point interpolation; positives visibility >= 0.5,
    detections whose best match is a less visible (or fully hidden) person ignored."""
    scored, positives = [], 0
    for i, image in enumerate(images):
        mask = image["classes"] == c
        gts, vis = image["boxes"][mask], image["visibility"][mask]
        good = (vis >= EVAL_MIN_VISIBILITY) & (gts[:, 2] > 0) & (gts[:, 3] > 0)
        positives += int(good.sum())
        dets = detections[i][c]
        order = np.argsort(-dets[:, 4], kind="stable")
        dets = dets[order]
        if len(dets) == 0:
            continue
        iou = iou_matrix(dets[:, :4], gts) if len(gts) else np.zeros((len(dets), 0))
        matched = np.zeros(len(gts), dtype=bool)
        for k in range(len(dets)):
            best, best_iou = -1, 0.5
            for g in np.flatnonzero(good & ~matched):
                if iou[k, g] >= best_iou:
                    best, best_iou = g, iou[k, g]
            if best >= 0:
                matched[best] = True
                scored.append((dets[k, 4], 1))
            elif np.any(iou[k, ~good] >= 0.5):
                continue  # a less visible person: neither hit nor false positive
            else:
                scored.append((dets[k, 4], 0))
    if positives == 0:
        return {"ap50": None, "positives": 0, "detections": len(scored)}
    scored.sort(key=lambda t: -t[0])
    hits = np.array([t[1] for t in scored], dtype=np.float64)
    tp, fp = np.cumsum(hits), np.cumsum(1 - hits)
    recall = tp / positives
    precision = tp / np.maximum(tp + fp, 1e-9)
    for k in range(len(precision) - 2, -1, -1):
        precision[k] = max(precision[k], precision[k + 1])
    ap = 0.0
    for r in np.linspace(0, 1, 101):
        k = np.searchsorted(recall, r, side="left")
        ap += precision[k] if k < len(precision) else 0.0
    return {"ap50": round(ap / 101, 4), "positives": positives, "detections": len(scored),
            "max_recall": round(float(recall[-1]), 4) if len(recall) else 0.0}


def evaluate(net, images, frames, batch=8):
    """AP50 per class on full frames, decoded batch by batch (the raw outputs are not kept)."""
    detections = []
    for start in range(0, len(frames), batch):
        heat, boxes = infer(net, frames[start:start + batch], batch)
        detections += [decode(heat[k], boxes[k], images[start + k]["width"], images[start + k]["height"])
                       for k in range(len(heat))]
    return {name: average_precision(images, detections, c) for c, name in enumerate(CLASSES)}


# --------------------------------------------------------------------------------- calibration


def calibration_samples(net, images, frames, batch=8):
    """Per class, (peak score, 1 or 0) of every decoded detection of the frames, matched greedily by
    score at IoU >= 0.5 to the people at least CALIBRATION_MIN_VISIBILITY visible (1: a true
    detection); a detection that matches only a less visible person is left out."""
    samples = [[], []]
    for start in range(0, len(frames), batch):
        heat, boxes = infer(net, frames[start:start + batch], batch)
        for k in range(len(heat)):
            image = images[start + k]
            detections = decode(heat[k], boxes[k], image["width"], image["height"])
            for c in range(2):
                mask = image["classes"] == c
                gts, vis = image["boxes"][mask], image["visibility"][mask]
                good = (vis >= CALIBRATION_MIN_VISIBILITY) & (gts[:, 2] > 0) & (gts[:, 3] > 0)
                dets = detections[c][np.argsort(-detections[c][:, 4], kind="stable")]
                iou = iou_matrix(dets[:, :4], gts) if len(gts) and len(dets) else np.zeros((len(dets), len(gts)))
                matched = np.zeros(len(gts), dtype=bool)
                for d in range(len(dets)):
                    candidates = np.flatnonzero(good & ~matched)
                    best = candidates[np.argmax(iou[d, candidates])] if len(candidates) else -1
                    if best >= 0 and iou[d, best] >= 0.5:
                        matched[best] = True
                        samples[c].append((float(dets[d, 4]), 1))
                    elif not np.any(iou[d, ~good] >= 0.5):
                        samples[c].append((float(dets[d, 4]), 0))
    return [np.array(s, dtype=np.float64).reshape(-1, 2) for s in samples]


def fit_platt(scores, hits, ridge=1.0):
    """Platt scaling: a, b minimising the logistic loss of sigmoid(a * logit(score) + b) against the
    hits plus ridge * ((a - 1)^2 + b^2) (negligible against thousands of detections; it keeps a fit
    on separable scores finite), by Newton's method; a stays in [0.05, 50] (positive: the map must
    not reorder the peaks)."""
    z = np.log(np.clip(scores, 1e-6, 1 - 1e-6) / (1 - np.clip(scores, 1e-6, 1 - 1e-6)))
    a, b = 1.0, 0.0
    for _ in range(100):
        p = 1.0 / (1.0 + np.exp(-np.clip(a * z + b, -50, 50)))
        w = np.maximum(p * (1 - p), 1e-12)
        g = np.array([np.sum((p - hits) * z) + 2 * ridge * (a - 1), np.sum(p - hits) + 2 * ridge * b])
        h = np.array([[np.sum(w * z * z) + 2 * ridge, np.sum(w * z)], [np.sum(w * z), np.sum(w) + 2 * ridge]])
        step = np.linalg.solve(h, g)
        a, b = float(np.clip(a - step[0], 0.05, 50.0)), b - step[1]
        if np.max(np.abs(step)) < 1e-10:
            break
    return float(a), float(b)


def reliability(scores, hits):
    """Share of true detections per confidence bin: [lo, hi) -> (detections, share true)."""
    edges = (0.05, 0.3, 0.5, 0.7, 0.8, 0.9, 1.0001)
    table = {}
    for lo, hi in zip(edges[:-1], edges[1:]):
        inside = (scores >= lo) & (scores < hi)
        table[f"[{lo:g}, {min(hi, 1.0):g})"] = [int(inside.sum()), round(float(hits[inside].mean()), 4) if inside.any() else None]
    return table


def calibrate(net, images, frames, log):
    """Fits Platt scaling per class on train frames and folds it into the heatmap's last
    convolution (sigmoid(a * z + b): weights times a, bias a * bias + b), so the exported heatmap
    is the probability that a peak is a person, as a YOLO detector's confidence reads; the peaks
    and their order do not change. Returns the card's record."""
    record = {}
    before = calibration_samples(net, images, frames)
    fitted = [fit_platt(s[:, 0], s[:, 1]) if len(s) and 0 < s[:, 1].sum() < len(s) else (1.0, 0.0) for s in before]
    with torch.no_grad():
        for c, (a, b) in enumerate(fitted):
            net.heat_out.weight[c] *= a
            net.heat_out.bias[c] = a * net.heat_out.bias[c] + b
    after = calibration_samples(net, images, frames)
    for c, name in enumerate(CLASSES):
        record[name] = {"a": round(fitted[c][0], 6), "b": round(fitted[c][1], 6), "detections": int(len(before[c])),
                        "true": int(before[c][:, 1].sum()) if len(before[c]) else 0,
                        "share_true_by_confidence_before": reliability(before[c][:, 0], before[c][:, 1]),
                        "share_true_by_confidence_after": reliability(after[c][:, 0], after[c][:, 1])}
        log(f"calibration {name}: a {fitted[c][0]:.4f}, b {fitted[c][1]:.4f} on {len(before[c])} detections; share true by "
            f"confidence after: {record[name]['share_true_by_confidence_after']}")
    return record


# -------------------------------------------------------------------------------------- export


def export_onnx(net, path):
    """ONNX, opset 11, dynamic batch; Identity nodes fed by an initializer (torch shares equal
    initializers that way, OpenCV 4.6 cannot import them) become initializers of their own."""
    export = ExportNet(net).eval()
    dummy = torch.zeros(1, 3, INPUT, INPUT)
    tmp = path + ".raw"
    torch.onnx.export(export, dummy, tmp, input_names=["image"], output_names=["heatmap", "boxes"],
                      dynamic_axes={"image": {0: "batch"}, "heatmap": {0: "batch"}, "boxes": {0: "batch"}},
                      opset_version=11)
    model = onnx.load(tmp)
    os.remove(tmp)
    graph = model.graph
    initializers = {init.name: init for init in graph.initializer}
    for node in list(graph.node):
        if node.op_type == "Identity" and node.input[0] in initializers:
            copy = numpy_helper.from_array(numpy_helper.to_array(initializers[node.input[0]]), node.output[0])
            graph.initializer.append(copy)
            graph.node.remove(node)
    onnx.checker.check_model(model)
    allowed = {"Conv", "BatchNormalization", "Relu", "Add", "Resize", "Sigmoid", "Exp", "Concat", "Constant", "MaxPool"}
    ops = sorted({node.op_type for node in graph.node})
    unexpected = [op for op in ops if op not in allowed]
    if unexpected:
        raise RuntimeError(f"the exported graph has ops OpenCV 4.6 may not import: {unexpected}")
    onnx.save(model, path)
    return ops


def write_fixtures(net, images, frames, folder):
    """Three frames as PNG (the exact network input) and PyTorch's eval-mode outputs of them;
    also the largest float32-against-float64 difference, a measure of what the parity test may see."""
    os.makedirs(folder, exist_ok=True)
    picks = sorted({int(round(k * (len(images) - 1) / 2)) for k in range(3)})
    while len(picks) < 3:
        picks.append(picks[-1])
    heat, boxes = infer(net, frames[picks])
    export64 = ExportNet(net).eval().double()
    with torch.no_grad():
        h64, b64 = export64(torch.from_numpy(frames[picks].astype(np.float64).transpose(0, 3, 1, 2) / 255.0))
    net.float()
    h64, b64 = h64.numpy(), b64.numpy()
    offsets, sizes = [0, 1, 4, 5], [2, 3, 6, 7]
    spread = {"heatmap_abs": float(np.abs(heat - h64).max()),
              "offsets_abs": float(np.abs(boxes[:, offsets] - b64[:, offsets]).max()),
              "sizes_abs": float(np.abs(boxes[:, sizes] - b64[:, sizes]).max()),
              "sizes_relative": float((np.abs(boxes[:, sizes] - b64[:, sizes]) / np.abs(b64[:, sizes])).max())}
    entries = []
    for k, index in enumerate(picks):
        names = {"image": f"frame_{k}.png", "heatmap": f"heatmap_{k}.npy", "boxes": f"boxes_{k}.npy"}
        Image.fromarray(frames[index]).save(os.path.join(folder, names["image"]))
        np.save(os.path.join(folder, names["heatmap"]), np.ascontiguousarray(heat[k].reshape(2, OUT * OUT), dtype=np.float32))
        np.save(os.path.join(folder, names["boxes"]), np.ascontiguousarray(boxes[k].reshape(8, OUT * OUT), dtype=np.float32))
        entries.append(dict(names, source=images[index]["file_name"]))
    with open(os.path.join(folder, "fixtures.json"), "w") as f:
        json.dump({"frames": entries, "input": [1, 3, INPUT, INPUT], "heatmap": [2, OUT * OUT], "boxes": [8, OUT * OUT],
                   "float32_vs_float64_max": spread}, f, indent=2)
        f.write("\n")
    return spread


# ---------------------------------------------------------------------------------------- main


def portable(argument):
    """A command-line argument as the card records it: paths inside the working folder relative to
    it, other paths by their last component only (the card must not name folders of one machine)."""
    if os.sep not in argument:
        return argument
    relative = os.path.relpath(os.path.abspath(argument))
    return relative if not relative.startswith("..") else os.path.basename(argument.rstrip(os.sep))


def class_counts(images):
    counts = {}
    for c, name in enumerate(CLASSES):
        vis = np.concatenate([im["visibility"][im["classes"] == c] for im in images]) if images else np.zeros(0)
        counts[name] = {"annotations": int(len(vis)), "visibility_ge_0.3": int((vis >= 0.3).sum()),
                        "visibility_ge_0.5": int((vis >= 0.5).sum())}
    return counts


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--data", required=True, help="folder written by tgrsim det-data (annotations/train.json, images/)")
    parser.add_argument("--out", required=True, help="folder for detector.onnx and detector_card.json")
    parser.add_argument("--epochs", type=int, default=30, help="passes over the train frames, one crop each")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--max-minutes", type=float, default=60.0, help="stop training in time to evaluate and export within this wall time")
    parser.add_argument("--max-images", type=int, default=0, help="use the first N frames of each split only")
    parser.add_argument("--max-steps", type=int, default=0, help="at most N optimiser steps (the schedule spans them)")
    parser.add_argument("--test-every", type=int, default=1, help="evaluate the card's figures on every K-th test frame")
    parser.add_argument("--calibration-every", type=int, default=10,
                        help="fit the confidence calibration on every K-th train frame (0: none)")
    parser.add_argument("--batch", type=int, default=16)
    parser.add_argument("--crop", type=int, default=384, help="training crop side, px (a multiple of 32)")
    parser.add_argument("--lr", type=float, default=2e-3, help="peak learning rate of the one-cycle schedule")
    parser.add_argument("--fixtures", default="", help="write fixture frames and PyTorch's outputs here")
    args = parser.parse_args()
    for name in ("epochs", "batch", "threads", "test_every"):
        if getattr(args, name) < 1:
            fail(f"--{name.replace('_', '-')} must be at least 1, got {getattr(args, name)}")
    if args.calibration_every < 0:
        fail(f"--calibration-every must be >= 0, got {args.calibration_every}")
    if args.crop % 32 or not 64 <= args.crop <= INPUT:
        fail(f"--crop must be a multiple of 32 between 64 and {INPUT}, got {args.crop}")
    wall_start = time.time()
    log = lambda text: print(text, flush=True)
    torch.set_num_threads(args.threads)
    torch.use_deterministic_algorithms(True)
    torch.set_flush_denormal(True)

    try:
        if not os.path.isdir(args.data):
            raise BadInput(f"{args.data}: no such folder (expected the layout that tgrsim det-data writes)")
        train_images, train_json = load_coco(args.data, "train", True)
        test = load_coco(args.data, "test", False)
        test_images, test_json = test if test else ([], None)
        if args.max_images:
            train_images, test_images = train_images[:args.max_images], test_images[:args.max_images]
        test_images = test_images[::args.test_every]  # the card's figures on every K-th test frame
        if not train_images:
            raise BadInput(f"{train_json}: no images")
        train_frames = load_frames(train_images, train_json, log)
        test_frames = load_frames(test_images, test_json, log) if test_images else np.zeros((0, INPUT, INPUT, 3), np.uint8)
    except BadInput as error:
        fail(str(error))
    load_s = time.time() - wall_start
    log(f"{len(train_images)} train frames, {len(test_images)} test frames loaded in {load_s:.0f} s")

    torch.manual_seed(args.seed)
    rng = np.random.default_rng(args.seed)
    py_rng = random.Random(args.seed)
    net = Detector()
    macs = count_macs(net)
    params = sum(p.numel() for p in net.parameters())
    log(f"network: {macs / 1e9:.3f} GMAC per {INPUT} x {INPUT} frame, {params} parameters")

    steps_per_epoch = math.ceil(len(train_images) / args.batch)
    total_steps = args.epochs * steps_per_epoch
    if args.max_steps:
        total_steps = min(total_steps, args.max_steps)
    optimizer = torch.optim.AdamW(net.parameters(), lr=args.lr / 25, weight_decay=1e-4)
    schedule = torch.optim.lr_scheduler.OneCycleLR(optimizer, max_lr=args.lr, total_steps=max(2, total_steps), pct_start=0.1)

    # time left for evaluation and export: one test batch timed now, scaled to the test split
    probe = time.time()
    if len(test_frames):
        infer(net, test_frames[:4], batch=4)
    calibration_frames = len(range(0, len(train_images), args.calibration_every)) if args.calibration_every else 0
    reserve = 30.0 + (time.time() - probe) / 4 * (len(test_frames) + 2 * calibration_frames + 3) * 1.2
    deadline = wall_start + args.max_minutes * 60.0 - reserve

    net.train()
    step, stopped_by, train_start = 0, "steps", time.time()
    sums, logged = np.zeros(4), 0
    for epoch in range(args.epochs):
        order = list(range(len(train_images)))
        py_rng.shuffle(order)
        for start in range(0, len(order), args.batch):
            if step >= total_steps:
                break
            if time.time() > deadline:
                stopped_by = "time"
                break
            x, heat_t, ignore_t, centres = sample_batch(train_frames, train_images, order[start:start + args.batch], rng, args.crop)
            heat, offsets, log_sizes = net(x)
            l_heat = focal_loss(heat, heat_t, ignore_t)
            l_off, l_size = box_losses(offsets, log_sizes, centres)
            loss = l_heat + l_off + l_size
            optimizer.zero_grad()
            loss.backward()
            torch.nn.utils.clip_grad_norm_(net.parameters(), 10.0)
            optimizer.step()
            if step < total_steps - 1:
                schedule.step()
            step += 1
            sums += [loss.item(), l_heat.item(), l_off.item(), l_size.item()]
            logged += 1
            if step % 50 == 0 or step == total_steps or step <= 2:
                m = sums / logged
                log(f"step {step}/{total_steps} (epoch {epoch + 1}): loss {m[0]:.3f} (heatmap {m[1]:.3f}, offset {m[2]:.3f}, "
                    f"log size {m[3]:.3f}), lr {optimizer.param_groups[0]['lr']:.2e}, "
                    f"{(time.time() - train_start) / step:.2f} s/step, {time.time() - train_start:.0f} s")
                sums, logged = np.zeros(4), 0
        if step >= total_steps or stopped_by == "time":
            break
    train_s = time.time() - train_start
    if stopped_by == "time":
        log(f"stopped by --max-minutes after {step} of {total_steps} steps")

    net.eval()
    calibration = None
    if args.calibration_every:
        calibration_start = time.time()
        chosen = list(range(0, len(train_images), args.calibration_every))
        calibration = calibrate(net, [train_images[k] for k in chosen], train_frames[chosen], log)
        calibration["frames"] = len(chosen)
        calibration["seconds"] = round(time.time() - calibration_start, 1)
    figures = {}
    if test_images:
        eval_start = time.time()
        figures = evaluate(net, test_images, test_frames)
        log(f"test split ({len(test_images)} frames, {time.time() - eval_start:.0f} s): "
            + ", ".join(f"{k} AP50 {v['ap50']} ({v['positives']} positives)" for k, v in figures.items()))

    # everything written into temporaries first, renamed into --out at the end
    os.makedirs(args.out, exist_ok=True)
    tmp_dir = tempfile.mkdtemp(prefix=".detector-", dir=args.out)
    try:
        ops = export_onnx(net, os.path.join(tmp_dir, "detector.onnx"))
        spread = write_fixtures(net, test_images or train_images, test_frames if test_images else train_frames,
                                args.fixtures) if args.fixtures else None
        card = {
            "command": " ".join(["detector/train.py"] + [portable(a) for a in sys.argv[1:]]),
            "seed": args.seed, "threads": args.threads, "torch": torch.__version__,
            "data": os.path.basename(os.path.abspath(args.data)),
            "train": {"frames": len(train_images), "classes": class_counts(train_images)},
            "test": {"frames": len(test_images), "classes": class_counts(test_images)},
            "network": {"description": NET_DOC, "macs_512": macs, "parameters": params, "onnx_ops": ops},
            "training": {"epochs_requested": args.epochs, "steps": step, "steps_planned": total_steps,
                         "steps_per_epoch": steps_per_epoch, "epochs_done": round(step / steps_per_epoch, 2),
                         "batch": args.batch, "crop": args.crop, "peak_lr": args.lr, "stopped_by": stopped_by,
                         "train_s": round(train_s, 1), "s_per_step": round(train_s / max(1, step), 3),
                         "load_s": round(load_s, 1),
                         "positives": f"visibility >= {TRAIN_MIN_VISIBILITY}, others ignored"},
            "contract": CONTRACT,
            "calibration": calibration,
            "test_ap50": figures,
            "evaluation": f"numpy decoder on the test split's full frames; positives visibility >= {EVAL_MIN_VISIBILITY}, "
                          "detections matching a less visible person ignored; AP at IoU 0.5, 101-point interpolation",
        }
        if spread:
            card["fixtures_float32_vs_float64_max"] = spread
        card["total_s"] = round(time.time() - wall_start, 1)
        card["peak_rss_mb"] = round(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0, 1)
        with open(os.path.join(tmp_dir, "detector_card.json"), "w") as f:
            json.dump(card, f, indent=2)
            f.write("\n")
        for name in ("detector.onnx", "detector_card.json"):
            os.replace(os.path.join(tmp_dir, name), os.path.join(args.out, name))
    finally:
        shutil.rmtree(tmp_dir, ignore_errors=True)
    log(f"wrote {args.out}/detector.onnx and detector_card.json in {card['total_s']} s "
        f"(peak memory {card['peak_rss_mb']} MB)")


if __name__ == "__main__":
    main()
