# As casual_first_stops, but the whole group wears TGRDB's blue_black outfit: only heads and hair
# differ, so re-identification after the transit rests on the head-shoulder feature.
name: same_cloth_first_stops
seed: 18
duration_s: 80
group: {seed: 5, size: 6, same_cloth: true, outfit: blue_black}
camera: {width_px: 512, height_px: 512}
renderer: {face_size_px: 256}
tour: {greeting_s: 10, dwell_s: 22, dwell_jitter_s: 3, speed_mps: 0.6}
tracker: {type: tgrmpt}
# thresholds: TGRMPT's measured figures less a margin (docs/scenarios.md, "The suite")
pass:
  - "HOTA >= 0.68"
  - "IDF1 >= 0.83"
  - "IDSW <= 20"
  - "REAPPEAR_SAME_ID >= 0.85"
  - "REAPPEAR_SAME_ID_1S >= 0.72"
