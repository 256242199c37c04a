#!/usr/bin/env python3
"""Writes tests/data/numpy/row_sums.json: random rows and numpy's sum of each (as exact hex floats).

numpy sums a contiguous axis pairwise, which differs from a plain loop in the last bits for 8 or
more values; HOTA's alignment divides by such row sums. Run by hand (Debian's python3-numpy).
"""
import json
import sys

import numpy as np


def main(path):
    rng = np.random.default_rng(20261213)
    cases = []
    for n in list(range(1, 40)) + [63, 64, 65, 127, 128, 129, 200, 255, 256, 257, 300, 1000]:
        row = rng.random(n) * (rng.random(n) < 0.7)
        total = float(np.sum(row))  # what TrackEval's similarity.sum(1) gives for that row
        cases.append({"values": [float(v).hex() for v in row], "sum": total.hex()})
    with open(path, "w") as f:
        json.dump({"generator": "scripts/make_numpy_sum_fixture.py", "numpy": np.__version__, "cases": cases}, f)
        f.write("\n")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "tests/data/numpy/row_sums.json")
