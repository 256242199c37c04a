# The robot turns in place slowly at the end of the greeting and of the first stop (15 deg/s), so
# the group slides across the whole fisheye image, toward its border, before the transit.
name: robot_turning
seed: 26
duration_s: 55
long: true   # a seed-luck stress run: the designed suite tests the same events on purpose
group: {seed: 17, size: 6, same_cloth: false}
camera: {width_px: 512, height_px: 512}
renderer: {face_size_px: 256}
tour: {greeting_s: 8, dwell_s: 20, dwell_jitter_s: 0, turn_rate_dps: 15}
tracker: {type: tgrmpt}
# thresholds: TGRMPT's measured figures less a margin (docs/scenarios.md, "The suite")
pass:
  - "HOTA >= 0.65"
  - "IDF1 >= 0.8"
  - "IDSW <= 10"
  - "REAPPEAR_SAME_ID >= 0.8"
