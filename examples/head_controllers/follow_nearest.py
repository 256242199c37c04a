#!/usr/bin/python3
"""An external head controller for `tgrsim run` (head: {controller: command, command: ...}).

Each frame tgrsim writes one line of JSON on stdin (docs/scenarios.md, "Head controllers"); this
controller answers one line: it pans toward the largest box (the person nearest the robot) once
that box's direction has left a dead band, and holds its target when nothing is tracked. It uses
only the directions tgrsim computes for each track (azimuth_deg), so it needs no camera model.

Run it as: head: {controller: command, command: /usr/bin/python3 examples/head_controllers/follow_nearest.py}
"""
import json
import sys

DEAD_BAND_DEG = 10.0


def main():
    target_deg = 0.0
    for line in sys.stdin:
        frame = json.loads(line)
        tracks = [t for t in frame["tracks"] if t["azimuth_deg"] is not None]
        follow = 0
        if tracks:
            nearest = max(tracks, key=lambda t: t["box"][2] * t["box"][3])
            follow = nearest["id"]
            limit = frame["pan_limit_deg"]
            wanted = max(-limit, min(limit, nearest["azimuth_deg"]))
            if abs(wanted - target_deg) > DEAD_BAND_DEG:
                target_deg = wanted
        print(json.dumps({"pan_deg": target_deg, "tilt_deg": 0.0, "follow": follow}), flush=True)


if __name__ == "__main__":
    main()
