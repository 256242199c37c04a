# The default tour's first 80 s at CI size (512 x 512): the greeting, the stop at E1, the transit
# out of view and the group's return at E2. Casual clothes: appearance tells people apart easily.
name: casual_first_stops
seed: 17
duration_s: 80
long: true   # a whole-run stress run; the designed suite and same_cloth_first_stops cover it at CI size
group: {seed: 5, size: 6, same_cloth: false}
camera: {width_px: 512, height_px: 512}
renderer: {face_size_px: 256}
tour: {greeting_s: 10, dwell_s: 22, dwell_jitter_s: 3, speed_mps: 0.6}
tracker: {type: tgrmpt}
# thresholds: TGRMPT's measured figures less a margin (docs/scenarios.md, "The suite")
pass:
  - "HOTA >= 0.68"
  - "IDF1 >= 0.84"
  - "REAPPEAR_SAME_ID >= 0.85"
  - "REAPPEAR_SAME_ID_1S >= 0.78"
  - "SETTLED_IDSW <= 5"
