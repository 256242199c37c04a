#!/usr/bin/python3
"""Writes the .npy fixtures of tests/dataset/npy_file_test.cc with NumPy itself (the independent
writer). Element (r, c) is r * 100 + c + 0.25 (exact in float32); detection tables have frame
r + 1, id -1, box (10 + r, 20, 30, 60), confidence 0.75, -1 -1 -1, then the feature values.
Run with Debian's python3-numpy: /usr/bin/python3 make_npy_fixtures.py"""
import io
import os

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))


def grid(rows, cols):
    return np.array([[r * 100 + c + 0.25 for c in range(cols)] for r in range(rows)])


def detections(rows, dim):
    out = []
    for r in range(rows):
        out.append([r + 1, -1, 10 + r, 20, 30, 60, 0.75, -1, -1, -1] + [r * 100 + c + 0.25 for c in range(dim)])
    return np.array(out)


np.save(os.path.join(here, "grid_f8_c.npy"), grid(3, 5))
np.save(os.path.join(here, "grid_f4_fortran.npy"), np.asfortranarray(grid(3, 5).astype(np.float32)))
np.save(os.path.join(here, "grid_i8.npy"), (grid(2, 3) - 0.25).astype(np.int64))
with open(os.path.join(here, "grid_f8_v2.npy"), "wb") as f:
    np.lib.format.write_array(f, grid(2, 4), version=(2, 0))
np.save(os.path.join(here, "empty_1d.npy"), np.asarray([]))  # deep_sort's output for a sequence without detections
np.save(os.path.join(here, "detections_f8.npy"), detections(4, 6))
np.save(os.path.join(here, "grid_u1.npy"), np.zeros((2, 2), dtype=np.uint8))
np.save(os.path.join(here, "grid_f8_3d.npy"), np.zeros((2, 2, 2)))
