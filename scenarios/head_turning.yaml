# The head turns at random all through the greeting and the first stop: people sweep across the
# image and leave and re-enter the field of view as the camera pans.
name: head_turning
seed: 25
duration_s: 45
long: true   # a seed-luck stress run: the designed suite tests the same events on purpose
group: {seed: 15, size: 6, same_cloth: false}
camera: {width_px: 512, height_px: 512}
renderer: {face_size_px: 256}
tour: {greeting_s: 12, dwell_s: 25, head_random_share: 1.0, head_hold_min_s: 1.0, head_hold_max_s: 2.5, head_rate_dps: 90}
tracker: {type: tgrmpt}
# thresholds: TGRMPT's measured figures less a margin (docs/scenarios.md, "The suite")
pass:
  - "HOTA >= 0.68"
  - "IDF1 >= 0.83"
  - "REAPPEAR_SAME_ID >= 0.78"
