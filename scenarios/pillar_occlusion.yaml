# A long greeting in front of the pillar that stands 2 m ahead of the robot's start: visitors keep
# walking behind it and coming out again. Judged: do they get their ids back?
name: pillar_occlusion
seed: 21
duration_s: 40
group: {seed: 7, size: 6, same_cloth: false}
camera: {width_px: 512, height_px: 512}
renderer: {face_size_px: 256}
tour: {greeting_s: 45}
hall:
  pillars:
    - {position: [5.0, 7.5], radius_m: 0.4}
    - {position: [10.5, 10.0]}
    - {position: [11.0, 5.0]}
crowd: {greet_distance_m: 2.8, pause_min_s: 1.0, pause_max_s: 4.0}
tracker: {type: tgrmpt}
# thresholds: TGRMPT's measured figures less a margin (docs/scenarios.md, "The suite")
pass:
  - "HOTA >= 0.66"
  - "IDF1 >= 0.72"
  - "IDSW <= 5"
  - "REAPPEARANCES >= 1"
  - "REAPPEAR_SAME_ID >= 1"
