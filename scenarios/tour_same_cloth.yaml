# A same-cloth round of the default tour's group: the same 6 people (group seed 5) all wear TGRDB's
# blue_black outfit, so only head, hair and body shape tell them apart.
name: tour_same_cloth
seed: 18
group:
  seed: 5
  size: 6
  same_cloth: true
  outfit: blue_black
camera:
  model: equidistant
  width_px: 1024
  height_px: 1024
  fov_deg: 180
output:
  image_format: jpg
  jpeg_quality: 95
  min_visibility: 0.1
tour:
  greeting_s: 10
  dwell_s: 22
  dwell_jitter_s: 3
  speed_mps: 0.6
long: true          # the whole tour: ctest label `full`, left out of the default test run
timeout_s: 1800
tracker:
  type: tgrmpt      # the paper's tracker on the default simulated detector, learned appearance
# thresholds: TGRMPT's measured figures less a margin (HOTA 0.299, TGR_HOTA 0.189, IDF1 0.326,
# 13 of 46 re-appearances with the old id; docs/scenarios.md)
pass:
  - "HOTA >= 0.66"
  - "TGR_HOTA >= 0.66"
  - "IDF1 >= 0.8"
  - "REAPPEAR_SAME_ID >= 0.76"
  - "REAPPEAR_SAME_ID_1S >= 0.68"
