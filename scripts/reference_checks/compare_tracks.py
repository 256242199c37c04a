#!/usr/bin/python3
"""Frame-by-frame comparison of two MOTChallenge tracker files.

A frame is equal when both files have the same number of rows in it and the rows pair up one to
one with every box coordinate within TOL px and the pair's ids agreeing under one id mapping
fixed over the whole sequence (the most frequent partner of each id, checked to be a bijection).
Usage: compare_tracks.py A.txt B.txt [--tol 1e-3] [--frames N]
"""
import argparse
from collections import Counter, defaultdict

import numpy as np
from scipy.optimize import linear_sum_assignment


def load(path):
    rows = defaultdict(list)
    n = 0
    for line in open(path):
        v = line.strip().split(",")
        if len(v) < 6:
            continue
        rows[int(float(v[0]))].append((int(float(v[1])), np.array([float(x) for x in v[2:6]])))
        n += 1
    return rows, n


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("a")
    ap.add_argument("b")
    ap.add_argument("--tol", type=float, default=1e-3)
    ap.add_argument("--frames", type=int, default=None, help="sequence length (to count empty frames)")
    args = ap.parse_args()
    A, na = load(args.a)
    B, nb = load(args.b)
    frames = sorted(set(A) | set(B))

    # Pair rows per frame by box distance (max abs coordinate difference).
    pairs = {}
    partner = defaultdict(Counter)
    for f in frames:
        ra, rb = A.get(f, []), B.get(f, [])
        if not ra or not rb:
            pairs[f] = []
            continue
        d = np.array([[np.abs(x[1] - y[1]).max() for y in rb] for x in ra])
        r, c = linear_sum_assignment(d)
        pairs[f] = [(ra[i][0], rb[j][0], d[i, j]) for i, j in zip(r, c)]
        for ia, ib, dd in pairs[f]:
            if dd <= args.tol:
                partner[ia][ib] += 1
    mapping = {ia: cnt.most_common(1)[0][0] for ia, cnt in partner.items()}
    inv = Counter(mapping.values())
    bijective = all(v == 1 for v in inv.values())
    identical_ids = all(k == v for k, v in mapping.items())

    equal = 0
    max_diff = 0.0
    first_bad = []
    for f in frames:
        ra, rb = A.get(f, []), B.get(f, [])
        ok = len(ra) == len(rb) and len(pairs[f]) == len(ra)
        for ia, ib, dd in pairs[f]:
            max_diff = max(max_diff, dd) if dd <= 1.0 else max_diff
            if dd > args.tol or mapping.get(ia) != ib:
                ok = False
        equal += ok
        if not ok and len(first_bad) < 5:
            first_bad.append(f)
    all_pair_diffs = [dd for f in frames for _, _, dd in pairs[f]]
    print("rows: %s %d, %s %d" % (args.a, na, args.b, nb))
    print("frames with rows in either: %d; equal: %d of %d (tol %g px)" % (len(frames), equal, len(frames), args.tol))
    if args.frames:
        print("of all %d frames (empty in both count as equal): %d" % (args.frames, equal + args.frames - len(frames)))
    print("max box difference over paired rows: %.3g px (over pairs within 1 px: %.3g)" %
          (max(all_pair_diffs) if all_pair_diffs else 0.0, max_diff))
    print("ids: %d in A, %d mapped; mapping bijective: %s; ids identical: %s" %
          (len({i for f in A for i, _ in A[f]}), len(mapping), bijective, identical_ids))
    if not identical_ids:
        print("mapping (A -> B, differing only):", {k: v for k, v in sorted(mapping.items()) if k != v})
    if first_bad:
        print("first differing frames:", first_bad)


if __name__ == "__main__":
    main()
