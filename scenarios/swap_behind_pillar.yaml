# Two look-alikes (everyone in one outfit) walk behind the pillar ahead of the robot, stand there
# hidden one behind the other, and come out each where the other went in. Judged: do both keep
# their ids, or does the tracker hand each the other's?
name: swap_behind_pillar
seed: 31
duration_s: 30
group: {seed: 9, size: 5, same_cloth: true, outfit: white_black}
camera: {width_px: 512, height_px: 512}
renderer: {face_size_px: 256}
tour: {greeting_s: 60}
hall:
  pillars:
    - {position: [7.0, 7.5], radius_m: 0.4}
    - {position: [10.5, 10.0]}
    - {position: [11.0, 5.0]}
crowd: {greet_distance_m: 2.5}
script:
  actions:
    - {do: swap, person: 2, with: 4, place: pillar 1, start_s: 6, for_s: 4, speed_mps: 0.9, event: swap_p2_p4}
tracker: {type: tgrmpt}
weakened: "--tracker bytetrack"   # ctest scenario_weakened.swap_behind_pillar: this tracker must fail the event
pass:
  - "event swap_p2_p4: ids_kept"
