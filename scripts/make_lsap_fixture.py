#!/usr/bin/env python3
"""Writes tests/data/lsap/scipy_cases.json: random cost matrices with the pairs that
scipy.optimize.linear_sum_assignment returns for them (Debian's python3-scipy).

Run by hand when the fixture must change; the test suite only reads the JSON.
Many matrices have tied optima (small integer costs, zero rows, constant matrices), where the
returned pairs depend on SciPy's scan order.
"""
import json
import sys

import numpy as np
import scipy
from scipy.optimize import linear_sum_assignment


def main(path):
    rng = np.random.default_rng(20261213)
    cases = []
    kinds = ["uniform", "small_int", "binary", "zero_rows", "constant", "iou_like"]
    for index in range(600):
        kind = kinds[index % len(kinds)]
        rows = int(rng.integers(1, 9))
        cols = int(rng.integers(1, 9))
        if kind == "uniform":
            cost = rng.random((rows, cols))
        elif kind == "small_int":
            cost = rng.integers(0, 3, (rows, cols)).astype(float)
        elif kind == "binary":
            cost = -(rng.random((rows, cols)) < 0.3).astype(float)
        elif kind == "zero_rows":
            cost = -rng.random((rows, cols))
            cost[rng.random(rows) < 0.5, :] = 0.0
        elif kind == "constant":
            cost = np.full((rows, cols), float(rng.integers(-2, 3)))
        else:  # IoU-like: sparse overlaps in [0, 1], negated as TrackEval does
            cost = -(rng.random((rows, cols)) * (rng.random((rows, cols)) < 0.35))
        r, c = linear_sum_assignment(cost)
        cases.append({"kind": kind, "rows": rows, "cols": cols,
                      "cost": [float(v) for v in cost.ravel()],
                      "row_ind": [int(v) for v in r], "col_ind": [int(v) for v in c]})
    with open(path, "w") as f:
        json.dump({"generator": "scripts/make_lsap_fixture.py", "scipy": scipy.__version__, "cases": cases}, f)
        f.write("\n")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "tests/data/lsap/scipy_cases.json")
