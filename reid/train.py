#!/usr/bin/python3
"""Trains tgrsim's whole-body and head-shoulder re-identification networks on crops written by
`tgrsim reid-data` (Market-1501 layout), on CPU, seeded, and exports them as ONNX for OpenCV DNN.

  reid/train.py --data CROPS --out models [--epochs 10] [--seed 1] [--threads 2]
                [--max-identities N] [--max-crops-per-identity N] [--fixtures DIR]

One small network per part (wb crops 64 x 128, hs crops 64 x 64, W x H): a stride-2 stem, three
stages of two 3x3 convolutions (32, 64, 128 channels), a 1x1 convolution to 128, global average
pooling and a BatchNorm neck whose output is the embedding. Loss: softmax with label smoothing 0.1
on a classifier after the neck plus batch-hard triplet (margin 0.3) on the pooled feature, P x K
batches (16 identities x 4 crops), Adam with a one-cycle schedule; flips, shifts, brightness and
contrast jitter, random erasing. Writes OUT/reid_wb.onnx, OUT/reid_hs.onnx and OUT/reid_card.json
(data, command, seed, epochs, time, evaluation on the test split). With --fixtures, also writes
fixture crops (PNG) and the PyTorch embeddings of them, for the C++ parity test.
"""

import argparse
import json
import os
import random
import resource
import sys
import time

import numpy as np
import onnx
import torch
import torch.nn as nn
import torch.nn.functional as F
from onnx import numpy_helper
from PIL import Image

MEAN = np.array([0.485, 0.456, 0.406], dtype=np.float32)  # ImageNet, RGB in [0, 1]
STD = np.array([0.229, 0.224, 0.225], dtype=np.float32)
PARTS = {"wb": (128, 64), "hs": (64, 64)}  # (H, W)
EMBEDDING_DIM = 128


def parse_name(name):
    """PPPP_cCsS_FFFFFF_KK.jpg -> (identity, camera, sequence, frame); None when not such a name."""
    if not name.endswith(".jpg") or len(name) < 20 or name[4] != "_":
        return None
    try:
        identity = int(name[0:4])
        rest = name[5:-4].split("_")
        cam_seq, frame = rest[0], int(rest[1])
        camera, sequence = cam_seq[1:].split("s")
        return identity, int(camera), int(sequence), frame
    except (ValueError, IndexError):
        return None


def list_split(folder):
    if not os.path.isdir(folder):
        sys.exit(f"{folder}: no such folder (expected the Market-1501 layout that tgrsim reid-data writes)")
    items = []
    for name in sorted(os.listdir(folder)):
        key = parse_name(name)
        if key is None:
            sys.exit(f"{os.path.join(folder, name)}: not a Market-1501 crop name (PPPP_cCsS_FFFFFF_KK.jpg)")
        items.append((os.path.join(folder, name),) + key)
    return items


def load_images(items, size_hw):
    """uint8 array N x H x W x 3 (RGB) of the crops; every crop must have the part's size."""
    h, w = size_hw
    out = np.empty((len(items), h, w, 3), dtype=np.uint8)
    for i, item in enumerate(items):
        with Image.open(item[0]) as image:
            rgb = np.asarray(image.convert("RGB"))
        if rgb.shape[:2] != (h, w):
            sys.exit(f"{item[0]}: crop of {rgb.shape[1]} x {rgb.shape[0]} px, expected {w} x {h}")
        out[i] = rgb
    return out


def to_tensor(images_u8):
    x = images_u8.astype(np.float32) / 255.0
    x = (x - MEAN) / STD
    return torch.from_numpy(np.ascontiguousarray(x.transpose(0, 3, 1, 2)))


class ReidNet(nn.Module):
    def __init__(self, classes):
        super().__init__()

        def conv(cin, cout, stride):
            return [nn.Conv2d(cin, cout, 3, stride, 1, bias=False), nn.BatchNorm2d(cout), nn.ReLU(inplace=True)]

        layers = conv(3, 16, 2)
        cin = 16
        for cout in (32, 64, 128):
            layers += conv(cin, cout, 2) + conv(cout, cout, 1)
            cin = cout
        layers += [nn.Conv2d(128, EMBEDDING_DIM, 1, bias=False), nn.BatchNorm2d(EMBEDDING_DIM), nn.ReLU(inplace=True)]
        self.body = nn.Sequential(*layers)
        self.neck = nn.BatchNorm1d(EMBEDDING_DIM)
        self.neck.bias.requires_grad_(False)  # BNNeck
        self.classifier = nn.Linear(EMBEDDING_DIM, classes, bias=False)

    def forward(self, x):
        pooled = torch.flatten(F.adaptive_avg_pool2d(self.body(x), 1), 1)
        embedding = self.neck(pooled)
        if self.training:
            return pooled, self.classifier(embedding)
        return embedding


class ExportNet(nn.Module):
    """The embedding alone, for export."""

    def __init__(self, net):
        super().__init__()
        self.body, self.neck = net.body, net.neck

    def forward(self, x):
        return self.neck(torch.flatten(F.adaptive_avg_pool2d(self.body(x), 1), 1))


def batch_hard_triplet(features, labels, margin):
    d = torch.cdist(features, features)
    same = labels[:, None] == labels[None, :]
    hardest_positive = (d * same.float()).max(1).values
    hardest_negative = (d + 1e6 * same.float()).min(1).values
    return F.relu(hardest_positive - hardest_negative + margin).mean()


def augment(batch_u8, rng):
    """Flips, shifts of up to 1/16 of the size, brightness / contrast jitter, random erasing."""
    n, h, w, _ = batch_u8.shape
    x = batch_u8.astype(np.float32) / 255.0
    for i in range(n):
        if rng.random() < 0.5:
            x[i] = x[i, :, ::-1]
        dy, dx = rng.integers(-h // 16, h // 16 + 1), rng.integers(-w // 16, w // 16 + 1)
        x[i] = np.roll(x[i], (dy, dx), axis=(0, 1))
        x[i] = np.clip((x[i] - 0.5) * rng.uniform(0.8, 1.2) + 0.5 + rng.uniform(-0.1, 0.1), 0.0, 1.0)
        if rng.random() < 0.5:
            eh, ew = int(h * rng.uniform(0.1, 0.4)), int(w * rng.uniform(0.1, 0.4))
            y0, x0 = rng.integers(0, h - eh + 1), rng.integers(0, w - ew + 1)
            x[i, y0:y0 + eh, x0:x0 + ew] = rng.uniform(0.0, 1.0, size=(eh, ew, 3))
    x = (x - MEAN) / STD
    return torch.from_numpy(np.ascontiguousarray(x.transpose(0, 3, 1, 2)))


def pk_batches(labels, p, k, rng):
    """One epoch of P x K batches: every identity's crops shuffled and dealt out K at a time."""
    by_label = {}
    for i, label in enumerate(labels):
        by_label.setdefault(label, []).append(i)
    chunks = []
    for indices in by_label.values():
        indices = list(indices)
        rng.shuffle(indices)
        while len(indices) < k:
            indices = indices + indices
        for start in range(0, len(indices) - k + 1, k):
            chunks.append(indices[start:start + k])
    rng.shuffle(chunks)
    batches, current, used = [], [], set()
    for chunk in chunks:
        label = labels[chunk[0]]
        if label in used:
            continue
        current += chunk
        used.add(label)
        if len(used) == p:
            batches.append(current)
            current, used = [], set()
    return batches


def embed(net, images_u8, batch=256):
    net.eval()
    out = []
    with torch.no_grad():
        for start in range(0, len(images_u8), batch):
            out.append(net(to_tensor(images_u8[start:start + batch])))
    return torch.cat(out).numpy() if out else np.zeros((0, EMBEDDING_DIM), np.float32)


def evaluate(query_f, query_keys, gallery_f, gallery_keys):
    """fast-reid's protocol: cosine distance, same identity and camera left out of the gallery;
    rank-1, rank-5, mAP and mINP."""
    q = query_f / np.linalg.norm(query_f, axis=1, keepdims=True)
    g = gallery_f / np.linalg.norm(gallery_f, axis=1, keepdims=True)
    dist = 1.0 - q @ g.T
    g_ids = np.array([k[0] for k in gallery_keys])
    g_cams = np.array([k[1] for k in gallery_keys])
    r1 = r5 = ap_sum = inp_sum = 0.0
    valid = 0
    for i, (qid, qcam) in enumerate((k[0], k[1]) for k in query_keys):
        keep = ~((g_ids == qid) & (g_cams == qcam))
        order = np.argsort(dist[i][keep], kind="stable")
        matches = (g_ids[keep][order] == qid)
        if not matches.any():
            continue
        valid += 1
        hits = np.flatnonzero(matches)
        r1 += float(matches[0])
        r5 += float(matches[:5].any())
        precision = np.arange(1, len(hits) + 1) / (hits + 1)
        ap_sum += precision.mean()
        inp_sum += len(hits) / (hits[-1] + 1)
    if valid == 0:
        return {"queries": 0}
    return {"queries": valid, "rank1": r1 / valid, "rank5": r5 / valid, "mAP": ap_sum / valid, "mINP": inp_sum / valid}


def export_onnx(net, size_hw, path):
    """ONNX with a dynamic batch; Identity nodes fed by an initializer (torch shares equal
    initializers that way, OpenCV 4.6 cannot import them) become initializers of their own."""
    export = ExportNet(net).eval()
    dummy = torch.zeros(1, 3, *size_hw)
    tmp = path + ".tmp"
    torch.onnx.export(export, dummy, tmp, input_names=["crops"], output_names=["embedding"],
                      dynamic_axes={"crops": {0: "batch"}, "embedding": {0: "batch"}}, opset_version=11)
    model = onnx.load(tmp)
    graph = model.graph
    initializers = {init.name: init for init in graph.initializer}
    for node in list(graph.node):
        if node.op_type == "Identity" and node.input[0] in initializers:
            copy = numpy_helper.from_array(numpy_helper.to_array(initializers[node.input[0]]), node.output[0])
            graph.initializer.append(copy)
            graph.node.remove(node)
    onnx.checker.check_model(model)
    onnx.save(model, tmp)
    os.replace(tmp, path)


def train_part(part, args, rng_seed, log):
    size_hw = PARTS[part]
    train_items = list_split(os.path.join(args.data, part, "bounding_box_train"))
    if args.max_identities:
        kept = sorted({it[1] for it in train_items})[: args.max_identities]
        train_items = [it for it in train_items if it[1] in kept]
    if args.max_crops_per_identity:
        counts, limited = {}, []
        for it in train_items:
            counts[it[1]] = counts.get(it[1], 0) + 1
            if counts[it[1]] <= args.max_crops_per_identity:
                limited.append(it)
        train_items = limited
    identities = sorted({it[1] for it in train_items})
    if len(identities) < 2:
        sys.exit(f"{os.path.join(args.data, part, 'bounding_box_train')}: needs crops of at least 2 identities, found {len(identities)}")
    label_of = {identity: i for i, identity in enumerate(identities)}
    labels = [label_of[it[1]] for it in train_items]
    images = load_images(train_items, size_hw)
    log(f"{part}: {len(train_items)} training crops of {len(identities)} identities")

    torch.manual_seed(rng_seed)
    rng = np.random.default_rng(rng_seed)
    py_rng = random.Random(rng_seed)
    net = ReidNet(len(identities))
    p, k = min(16, len(identities)), 4
    steps_per_epoch = max(1, len(pk_batches(labels, p, k, random.Random(rng_seed))))
    optimizer = torch.optim.Adam(net.parameters(), lr=3e-4, weight_decay=5e-4)
    schedule = torch.optim.lr_scheduler.OneCycleLR(optimizer, max_lr=3e-3, epochs=args.epochs,
                                                   steps_per_epoch=steps_per_epoch, pct_start=0.2)
    start = time.time()
    steps_done = 0
    for epoch in range(args.epochs):
        net.train()
        batches = pk_batches(labels, p, k, py_rng)[:steps_per_epoch]
        total = 0.0
        for batch in batches:
            x = augment(images[batch], rng)
            y = torch.tensor([labels[i] for i in batch])
            pooled, logits = net(x)
            loss = F.cross_entropy(logits, y, label_smoothing=0.1) + batch_hard_triplet(pooled, y, 0.3)
            optimizer.zero_grad()
            loss.backward()
            optimizer.step()
            if steps_done < args.epochs * steps_per_epoch - 1:
                schedule.step()
            steps_done += 1
            total += loss.item()
        log(f"{part}: epoch {epoch + 1}/{args.epochs}, loss {total / max(1, len(batches)):.3f}, {time.time() - start:.0f} s")
    seconds = time.time() - start

    figures = {"train_crops": len(train_items), "train_identities": len(identities), "epochs": args.epochs,
               "train_s": round(seconds, 1), "input_hw": list(size_hw), "embedding_dim": EMBEDDING_DIM}
    query_dir = os.path.join(args.data, part, "query")
    gallery_dir = os.path.join(args.data, part, "bounding_box_test")
    test = {}  # (identity, camera, sequence, frame) -> embedding, every test crop
    if os.path.isdir(query_dir) and os.path.isdir(gallery_dir):
        query_items, gallery_items = list_split(query_dir), list_split(gallery_dir)
        if query_items and gallery_items:
            qf = embed(net, load_images(query_items, size_hw))
            gf = embed(net, load_images(gallery_items, size_hw))
            figures["test_cross_round"] = evaluate(qf, [it[1:] for it in query_items], gf, [it[1:] for it in gallery_items])
            log(f"{part}: test split, fast-reid protocol: {figures['test_cross_round']}")
            for items, features in ((query_items, qf), (gallery_items, gf)):
                for item, feature in zip(items, features):
                    test[item[1:]] = feature
    return net, figures, test


def within_round(test):
    """The protocol a tour tracker faces: per test group and round, the gallery holds each of the
    group's people once (the mean of its first 10 crops in the first half of the round), the queries
    are every crop of the second half; rank-1 over the group's people, for casual rounds (camera 1)
    and same-cloth rounds apart. `test` maps (identity, camera, sequence, frame) -> feature."""
    rounds = {}
    for (identity, camera, _sequence, frame), feature in test.items():
        rounds.setdefault((identity // 10, camera), []).append((identity, frame, feature))
    hits = {"casual": [0, 0], "same_cloth": [0, 0]}
    for (_group, camera), crops in rounds.items():
        frames = sorted(f for _, f, _ in crops)
        middle = frames[len(frames) // 2]
        gallery = {}
        for identity, frame, feature in sorted(crops, key=lambda c: c[1]):
            if frame < middle and len(gallery.setdefault(identity, [])) < 10:
                gallery[identity].append(feature / np.linalg.norm(feature))
        if len(gallery) < 2:
            continue
        ids = sorted(gallery)
        means = np.stack([np.mean(gallery[i], axis=0) for i in ids])
        means /= np.linalg.norm(means, axis=1, keepdims=True)
        kind = "casual" if camera == 1 else "same_cloth"
        for identity, frame, feature in crops:
            if frame < middle or identity not in gallery:
                continue
            best = ids[int(np.argmax(means @ (feature / np.linalg.norm(feature))))]
            hits[kind][0] += int(best == identity)
            hits[kind][1] += 1
    return {kind: {"rank1": h[0] / h[1] if h[1] else None, "queries": h[1]} for kind, h in hits.items()}


def fuse(wb, hs):
    """[f_wb, f_hs], each L2-normalised, for the crops of one person and frame that have both."""
    fused = {}
    for key, f_wb in wb.items():
        f_hs = hs.get(key)
        if f_hs is not None:
            fused[key] = np.concatenate([f_wb / np.linalg.norm(f_wb), f_hs / np.linalg.norm(f_hs)])
    return fused


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--data", required=True, help="crop folder written by tgrsim reid-data")
    parser.add_argument("--out", required=True, help="folder for reid_wb.onnx, reid_hs.onnx, reid_card.json")
    parser.add_argument("--epochs", type=int, default=10)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--parts", default="wb,hs")
    parser.add_argument("--max-identities", type=int, default=0, help="train on the first N identities only (tests)")
    parser.add_argument("--max-crops-per-identity", type=int, default=0, help="at most N crops per identity (tests)")
    parser.add_argument("--fixtures", default="", help="write fixture crops and their PyTorch embeddings here")
    args = parser.parse_args()
    if args.epochs < 1:
        sys.exit(f"--epochs must be at least 1, got {args.epochs}")
    parts = args.parts.split(",")
    for part in parts:
        if part not in PARTS:
            sys.exit(f"--parts: unknown part '{part}' (wb, hs)")
    torch.set_num_threads(args.threads)
    torch.use_deterministic_algorithms(True)
    os.makedirs(args.out, exist_ok=True)
    log = lambda text: print(text, flush=True)
    card = {"command": " ".join(["reid/train.py"] + [portable(a) for a in sys.argv[1:]]), "seed": args.seed, "threads": args.threads,
            "torch": torch.__version__, "parts": {}}
    start = time.time()
    tests = {}
    for index, part in enumerate(parts):
        net, figures, tests[part] = train_part(part, args, args.seed * 100 + index, log)
        export_onnx(net, PARTS[part], os.path.join(args.out, f"reid_{part}.onnx"))
        if tests[part]:
            figures["test_within_round"] = within_round(tests[part])
            log(f"{part}: test split, within a round: {figures['test_within_round']}")
        card["parts"][part] = figures
        if args.fixtures:
            write_fixtures(net, part, args)
    if tests.get("wb") and tests.get("hs"):
        fused = fuse(tests["wb"], tests["hs"])
        card["fused_test_within_round"] = within_round(fused)
        log(f"[wb, hs]: test split, within a round: {card['fused_test_within_round']}")
    card["total_s"] = round(time.time() - start, 1)
    card["peak_rss_mb"] = round(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0, 1)
    tmp = os.path.join(args.out, "reid_card.json.tmp")
    with open(tmp, "w") as f:
        json.dump(card, f, indent=2)
        f.write("\n")
    os.replace(tmp, os.path.join(args.out, "reid_card.json"))
    log(f"wrote {args.out}/reid_{{{','.join(parts)}}}.onnx and reid_card.json in {card['total_s']} s")


def portable(argument):
    """A command-line argument as the card records it: paths inside the working folder relative to
    it, other paths by their last component only (the card must not name folders of one machine)."""
    if os.sep not in argument:
        return argument
    relative = os.path.relpath(os.path.abspath(argument))
    return relative if not relative.startswith("..") else os.path.basename(argument.rstrip(os.sep))


def write_fixtures(net, part, args):
    """A few crops as PNG (lossless, so C++ reads the very pixels) and their embeddings (text)."""
    os.makedirs(args.fixtures, exist_ok=True)
    folder = os.path.join(args.data, part, "bounding_box_train")
    items = list_split(folder)[:: max(1, len(os.listdir(folder)) // 6)][:6]
    images = load_images(items, PARTS[part])
    features = embed(net, images)
    lines = []
    for i, item in enumerate(items):
        name = f"{part}_{i}.png"
        Image.fromarray(images[i]).save(os.path.join(args.fixtures, name))
        lines.append(name + " " + " ".join(f"{v:.9g}" for v in features[i]))
    with open(os.path.join(args.fixtures, f"{part}_embeddings.txt"), "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
