# Two visitors walk off from the greeting round both sides of the pillar ahead and meet behind it,
# side by side and partly hidden, then go back round it to the group. Judged: do both keep their
# ids through the split and the merge?
name: split_around_pillar
seed: 35
duration_s: 30
group: {seed: 19, size: 6, same_cloth: true, outfit: gray_gray}
camera: {width_px: 512, height_px: 512}
renderer: {face_size_px: 256}
tour: {greeting_s: 60}
hall:
  pillars:
    - {position: [7.0, 7.5], radius_m: 0.45}
    - {position: [10.5, 10.0]}
    - {position: [11.0, 5.0]}
crowd: {greet_distance_m: 2.5}
script:
  actions:
    - {do: walk_to, person: 2, point: [8.4, 7.2], start_s: 5, for_s: 4, speed_mps: 0.9, event: split_p2}
    - {do: walk_to, person: 5, point: [8.4, 7.8], start_s: 5, for_s: 4, speed_mps: 0.9, event: split_p5}
tracker: {type: tgrmpt}
weakened: "--tracker bytetrack"   # ctest scenario_weakened.split_around_pillar: this tracker must fail the event
pass:
  - "event split_p2: ids_kept"
  - "event split_p5: ids_kept"
