# A long transit: the first exhibit stands at the far end of the hall, so the group walks behind
# the robot, out of the fisheye's view, for a long time before it gathers again. Judged: do the
# people get their ids from the greeting back?
name: long_absence
seed: 24
duration_s: 60
group: {seed: 13, size: 6, same_cloth: false}
camera: {width_px: 512, height_px: 512}
renderer: {face_size_px: 256}
tour: {greeting_s: 10, dwell_s: 22, speed_mps: 0.6}
hall:
  exhibits:
    - {name: E1, position: [17.0, 12.5]}
    - {name: E2, position: [15.0, 2.5]}
    - {name: E3, position: [10.0, 12.5]}
    - {name: E4, position: [7.0, 2.5]}
tracker: {type: tgrmpt}
# thresholds: TGRMPT's measured figures less a margin (docs/scenarios.md, "The suite")
pass:
  - "HOTA >= 0.68"
  - "IDF1 >= 0.83"
  - "REAPPEARANCES >= 8"
  - "REAPPEAR_SAME_ID >= 0.8"
  - "REAPPEAR_SAME_ID_1S >= 0.72"
