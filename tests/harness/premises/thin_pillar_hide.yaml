# A hide behind a pillar too thin to hide anyone (5 cm): the hide happens as scripted, but the
# ground truth shows the person in view all along, so its event is NOT REALISED and nothing on it
# is judged (exit 4), never a pass or a fail.
name: thin_pillar_hide
seed: 21
duration_s: 16
group: {seed: 7, size: 5, same_cloth: false}
camera: {width_px: 256, height_px: 256}
renderer: {face_size_px: 128}
tour: {greeting_s: 60}
hall:
  pillars:
    - {position: [6.5, 7.5], radius_m: 0.05}
    - {position: [10.5, 10.0]}
    - {position: [11.0, 5.0]}
crowd: {greet_distance_m: 2.3}
script:
  actions:
    - {do: hide_behind, person: 3, place: pillar 1, start_s: 2, for_s: 5, event: hide_p3}
tracker: {type: tgrmpt}
pass:
  - "event hide_p3: same_id_within 1.0"
  - "event hide_p3: ids_kept"
