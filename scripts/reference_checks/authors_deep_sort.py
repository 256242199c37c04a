#!/usr/bin/python3
"""Run the TGRMPT authors' tracking/synthetic_deep_sort on tgrsim's exported features.

Nothing of the authors' algorithm is changed or copied here; this only
  * supplies what their 2022 code expects of its environment: the aliases np.float / np.int
    (removed in NumPy 1.24) and, when python3-opencv is absent, a cv2 stand-in whose imread
    returns a blank image of seqinfo's size (their code reads one frame only for its size);
  * converts det_wb.npy / det_hs.npy to the pickles their gather_sequence_info() loads
    (pickle.load, then np.array: the same array);
  * calls their deep_sort_app.run() with the settings of their deep_sort_app.sh
    (min_confidence "0.8 0", min_detection_height 0, nn_budget 50, max_age -1, display False)
    and the tau given (their sweep includes 0.85);
  * optionally (--full-precision FILE) repeats the run through their own objects
    (create_detections, NearestNeighborDistanceMetric, Tracker) and writes the same rows
    with all digits, since their script prints boxes with %.2f;

Usage: authors_deep_sort.py AUTHORS_DIR SEQ_DIR FEAT_DIR OUT_TXT [--tau 0.85] [--full-precision FILE] [--work DIR]
"""
import argparse
import configparser
import os
import pickle
import sys
import types

import numpy as np

# NumPy >= 1.24 dropped these aliases; the authors' code still uses them.
if not hasattr(np, "float"):
    np.float = float
if not hasattr(np, "int"):
    np.int = int


def install_cv2_standin(seq_dir):
    try:
        import cv2  # noqa: F401
        return "python3-opencv"
    except ImportError:
        pass
    ini = configparser.ConfigParser()
    ini.read(os.path.join(seq_dir, "seqinfo.ini"))
    h, w = int(ini["Sequence"]["imHeight"]), int(ini["Sequence"]["imWidth"])
    cv2 = types.ModuleType("cv2")
    cv2.IMREAD_GRAYSCALE, cv2.IMREAD_COLOR = 0, 1
    cv2.imread = lambda path, flag=1: np.zeros((h, w) if flag == 0 else (h, w, 3), np.uint8)

    def unavailable(*a, **k):
        raise RuntimeError("display needs python3-opencv")
    cv2.imshow = cv2.waitKey = cv2.rectangle = cv2.namedWindow = unavailable
    sys.modules["cv2"] = cv2
    return "stand-in (imread -> blank %dx%d)" % (w, h)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("authors_dir", help="tracking/synthetic_deep_sort of the authors' repository")
    ap.add_argument("seq_dir")
    ap.add_argument("feat_dir", help="folder with det_wb.npy, det_hs.npy from tgrsim --export-features")
    ap.add_argument("out_txt", help="their MOTChallenge output (as their script writes it)")
    ap.add_argument("--tau", type=float, default=0.85)
    ap.add_argument("--full-precision", default=None)
    ap.add_argument("--work", default=None, help="where the pickles go (default: next to out_txt)")
    a = ap.parse_args()

    which_cv2 = install_cv2_standin(a.seq_dir)
    sys.path.insert(0, os.path.abspath(a.authors_dir))
    import deep_sort_app as app
    from deep_sort import nn_matching
    from deep_sort.tracker import Tracker

    work = a.work or os.path.join(os.path.dirname(os.path.abspath(a.out_txt)),
                                  os.path.splitext(os.path.basename(a.out_txt))[0] + "_pkl")
    os.makedirs(work, exist_ok=True)
    files = []
    for part in ("wb", "hs"):
        arr = np.load(os.path.join(a.feat_dir, "det_%s.npy" % part))
        n = np.linalg.norm(arr[:, 10:], axis=1)
        print("%s: %d rows, feature dim %d, norm %.6f..%.6f" % (part, len(arr), arr.shape[1] - 10,
                                                                 n.min(), n.max()))
        path = os.path.join(work, "embedding_%s.pkl" % part)
        with open(path, "wb") as f:
            pickle.dump(arr, f)
        files.append(path)

    settings = dict(min_confidence=[0.8, 0.0], nms_max_overlap=0.9, min_detection_height=0,
                    max_cosine_distance=a.tau, nn_budget=50, max_age=-1, display=False)
    print("cv2:", which_cv2, "| settings:", settings)
    # their run() makes the output folder from dirname(), so give it an absolute path
    app.run(a.seq_dir, files, os.path.abspath(a.out_txt), **settings)

    if a.full_precision:
        # The same run through their objects, rows as their run() collects them, all digits.
        info = app.gather_sequence_info(a.seq_dir, files)
        tracker = Tracker(nn_matching.NearestNeighborDistanceMetric(
            "cosine", settings["max_cosine_distance"], settings["nn_budget"]),
            max_age=settings["max_age"])
        with open(a.full_precision, "w") as out:
            for frame in range(info["min_frame_idx"], info["max_frame_idx"] + 1):
                dets = app.create_detections(info["detections"], frame,
                                             settings["min_detection_height"],
                                             settings["min_confidence"])
                tracker.predict()
                tracker.update(dets)
                for t in tracker.tracks:
                    if not t.is_confirmed() or t.time_since_update > 1:
                        continue
                    x, y, w, h = t.to_tlwh()
                    out.write("%d,%d,%.17g,%.17g,%.17g,%.17g,1,-1,-1,-1\n" % (frame, t.track_id, x, y, w, h))


if __name__ == "__main__":
    main()
