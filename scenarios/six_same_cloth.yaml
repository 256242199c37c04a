# Six people in one outfit (black_black) through the greeting, E1 and the return at E2: the hardest
# TGRDB round, where only the head-shoulder part differs.
name: six_same_cloth
seed: 27
duration_s: 80
long: true   # a seed-luck stress run: the designed suite tests the same events on purpose
group: {seed: 19, size: 6, same_cloth: true, outfit: black_black}
camera: {width_px: 512, height_px: 512}
renderer: {face_size_px: 256}
tour: {greeting_s: 10, dwell_s: 22, speed_mps: 0.6}
tracker: {type: tgrmpt}
# thresholds: TGRMPT's measured figures less a margin (docs/scenarios.md, "The suite")
pass:
  - "HOTA >= 0.64"
  - "IDF1 >= 0.78"
  - "IDSW <= 40"
  - "REAPPEAR_SAME_ID >= 0.72"
