# Six people packed around the first exhibit: short wander goals and a strong group cohesion put
# them shoulder to shoulder, so boxes overlap most of the stop.
name: dense_group_exhibit
seed: 23
duration_s: 45
long: true   # a seed-luck stress run: the designed suite tests the same events on purpose
group: {seed: 11, size: 6, same_cloth: false}
camera: {width_px: 512, height_px: 512}
renderer: {face_size_px: 256}
tour: {greeting_s: 6, dwell_s: 30, dwell_jitter_s: 0}
crowd: {wander_min_m: 0.9, wander_max_m: 1.6, pause_min_s: 4.0, pause_max_s: 10.0, stray_share: 0.0, group_attraction: 4.0}
tracker: {type: tgrmpt}
# thresholds: TGRMPT's measured figures less a margin (docs/scenarios.md, "The suite")
pass:
  - "HOTA >= 0.65"
  - "IDF1 >= 0.8"
  - "REAPPEAR_SAME_ID >= 0.6"
