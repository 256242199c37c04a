# A visitor walks behind the pillar that stands ahead of the robot during the greeting and stays
# there, hidden, for 6 s. Judged: is the id from before back within a second of coming out, and
# held?
name: pillar_occlusion
seed: 21
duration_s: 28
group: {seed: 7, size: 6, same_cloth: false}
camera: {width_px: 512, height_px: 512}
renderer: {face_size_px: 256}
tour: {greeting_s: 60}
hall:
  pillars:
    - {position: [6.5, 7.5], radius_m: 0.4}
    - {position: [10.5, 10.0]}
    - {position: [11.0, 5.0]}
crowd: {greet_distance_m: 2.3}
script:
  actions:
    - {do: hide_behind, person: 3, place: pillar 1, start_s: 5, for_s: 6, event: hide_p3}
tracker: {type: tgrmpt}
weakened: "--tracker bytetrack"   # ctest scenario_weakened.pillar_occlusion: this tracker must fail the event
pass:
  - "event hide_p3: same_id_within 1.0"
  - "event hide_p3: ids_kept"
