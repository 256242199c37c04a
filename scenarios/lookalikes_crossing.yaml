# Five look-alikes (same clothes) who keep crossing in front of the robot during a long greeting:
# short pauses and wide wander goals make their paths cross and their boxes overlap.
name: lookalikes_crossing
seed: 22
duration_s: 40
group: {seed: 9, size: 5, same_cloth: true, outfit: white_black}
camera: {width_px: 512, height_px: 512}
renderer: {face_size_px: 256}
tour: {greeting_s: 45}
crowd: {greet_distance_m: 2.5, wander_min_m: 1.5, wander_max_m: 4.0, pause_min_s: 0.5, pause_max_s: 1.5, stray_share: 0.0}
tracker: {type: tgrmpt}
# thresholds: TGRMPT's measured figures less a margin (docs/scenarios.md, "The suite")
pass:
  - "HOTA >= 0.8"
  - "IDF1 >= 0.89"
  - "IDSW <= 10"
