# tour_same_cloth (the same people, seeds and tour) with the head in closed loop (follow_group).
# Open loop for comparison: tgrsim run scenarios/tour_same_cloth_follow_group.yaml --head scripted.
name: tour_same_cloth_follow_group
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
head:
  controller: follow_group
# thresholds: TGRMPT's measured figures less a margin (GROUP_MEMBERS_IN_VIEW 2.66, REACQUIRE_S 16.2 s,
# HOTA 0.696, TGR_HOTA 0.714; open loop: 2.21, 21.5 s, 0.728, 0.737; docs/scenarios.md)
pass:
  - "GROUP_MEMBERS_IN_VIEW >= 2.5"
  - "REACQUIRE_S <= 19"
  - "HOTA >= 0.65"
  - "TGR_HOTA >= 0.67"
