# casual_first_stops (the same people, seeds and tour) with the head in closed loop: follow_group
# keeps the tracked group in view and centred at the greeting and at E1 instead of looking forward
# or turning at random. Judged: does the robot see its whole group more often than the scripted
# head does (docs/scenarios.md, "Head controllers": the open-loop figures beside these)?
name: follow_group_first_stops
seed: 17
duration_s: 80
group: {seed: 5, size: 6, same_cloth: false}
camera: {width_px: 512, height_px: 512}
renderer: {face_size_px: 256}
tour: {greeting_s: 10, dwell_s: 22, dwell_jitter_s: 3, speed_mps: 0.6}
tracker: {type: tgrmpt}
head: {controller: follow_group}
weakened: "--head scripted"   # ctest scenario_weakened: the tour's own head must fail (REACQUIRE_S 11.3 s)
# thresholds: the measured figures (GROUP_MEMBERS_IN_VIEW 3.51, GROUP_IN_FIELD 0.382, REACQUIRE_S
# 5.0 s, HOTA 0.757; the scripted head: 3.24, 0.298, 11.3 s, 0.760) with a margin. GROUP_IN_VIEW
# (all six at visibility >= 0.5) is 0.039 here against 0.034: people hide each other in a group of
# six, which no pan mends.
pass:
  - "GROUP_MEMBERS_IN_VIEW >= 3.4"
  - "GROUP_IN_FIELD >= 0.34"
  - "REACQUIRE_S <= 8"
  - "HOTA >= 0.68"
