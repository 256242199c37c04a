# The default tour: one casual-cloth round (everyone in their own clothes) of a 6-person group in
# the 20 x 15 m hall, start -> E1 -> E2 -> E3 -> E4 -> start, ~22 s at each exhibit, seen through
# the robot head's 180-degree fisheye at 1024 x 1024, 25 fps. Every key is optional; the schema and
# all defaults are in docs/scenarios.md.
name: tour_default
seed: 17
group:
  seed: 5
  size: 6
  same_cloth: false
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
  greeting_s: 10     # the group gathers in front of the robot (5-10 s)
  dwell_s: 22        # paper: about 22 s at each exhibit
  dwell_jitter_s: 3
  speed_mps: 0.6     # a guided group's slow walk
long: true          # the whole tour: ctest label `full`, left out of the default test run
timeout_s: 1800
tracker:
  type: tgrmpt      # the paper's tracker on the default simulated detector, learned appearance
# thresholds: TGRMPT's measured figures less a margin (HOTA 0.644, TGR_HOTA 0.659, IDF1 0.807,
# 34 of 50 re-appearances with the old id, 36 of 50 with it 1 s later; docs/scenarios.md)
pass:
  - "HOTA >= 0.67"
  - "TGR_HOTA >= 0.67"
  - "IDF1 >= 0.83"
  - "REAPPEAR_SAME_ID >= 0.85"
  - "REAPPEAR_SAME_ID_1S >= 0.83"
