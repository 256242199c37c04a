# pillar_occlusion changed so that its event never occurs: the hide waits for the stop at E2, which
# a 12-s sequence never reaches. Its event is NOT REALISED ("never started") and no criterion on
# it passes (exit 4).
name: event_never_occurs
seed: 21
duration_s: 12
group: {seed: 7, size: 5, same_cloth: false}
camera: {width_px: 256, height_px: 256}
renderer: {face_size_px: 128}
tour: {greeting_s: 60}
hall:
  pillars:
    - {position: [6.5, 7.5], radius_m: 0.4}
    - {position: [10.5, 10.0]}
    - {position: [11.0, 5.0]}
crowd: {greet_distance_m: 2.3}
script:
  actions:
    - {do: hide_behind, person: 3, place: pillar 1, after_phase: dwell_E2, offset_s: 5, for_s: 6, event: hide_p3}
tracker: {type: tgrmpt}
pass:
  - "event hide_p3: same_id_within 1.0"
  - "event hide_p3: ids_kept"
