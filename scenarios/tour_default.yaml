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
  greeting_s: 7
  dwell_s: 22
  dwell_jitter_s: 3
