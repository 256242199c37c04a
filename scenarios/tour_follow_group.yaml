# tour_default (the same people, seeds and tour) with the head in closed loop: follow_group keeps the
# tracked group in view and centred at the greeting and at every stop. Open loop for comparison:
# tgrsim run scenarios/tour_follow_group.yaml --head scripted (docs/scenarios.md, "Head controllers").
name: tour_follow_group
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
head:
  controller: follow_group
# thresholds: TGRMPT's measured figures less a margin (GROUP_MEMBERS_IN_VIEW 3.17, GROUP_IN_FIELD
# 0.248, REACQUIRE_S 16.5 s, HOTA 0.754; open loop: 2.39, 0.139, 19.7 s, 0.746; docs/scenarios.md)
pass:
  - "GROUP_MEMBERS_IN_VIEW >= 2.9"
  - "GROUP_IN_FIELD >= 0.2"
  - "REACQUIRE_S <= 19"
  - "HOTA >= 0.72"
