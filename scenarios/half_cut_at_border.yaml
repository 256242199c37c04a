# A visitor stands for 10 s right at the edge of the fisheye's 180-degree view, half of the body
# cut off by it, then walks back to the group. Judged: does the visitor keep the id?
name: half_cut_at_border
seed: 36
duration_s: 26
group: {seed: 21, size: 5, same_cloth: false}
camera: {width_px: 512, height_px: 512}
renderer: {face_size_px: 256}
hall:
  pillars: [{position: [10.5, 10.0]}, {position: [11.0, 5.0]}]   # none between the robot and the group
tour: {greeting_s: 60}
crowd: {greet_distance_m: 2.3}
script:
  actions:
    - {do: at_view_border, person: 1, side: right, start_s: 4, for_s: 10, event: border_p1}
tracker: {type: tgrmpt}
weakened: "--tracker bytetrack"   # ctest scenario_weakened.half_cut_at_border: this tracker must fail the event
pass:
  - "event border_p1: ids_kept"
