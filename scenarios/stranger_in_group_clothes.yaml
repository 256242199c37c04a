# A stranger in the group's own outfit walks through the view behind the group while one group
# member is out of view. Judged: the stranger never gets an id a group member held (a tracker
# that matches on clothes alone gives it the absent member's), and the absent member gets its id
# back when it returns.
name: stranger_in_group_clothes
seed: 34
duration_s: 30
group: {seed: 17, size: 5, same_cloth: true, outfit: blue_black}
camera: {width_px: 512, height_px: 512}
renderer: {face_size_px: 256}
hall:
  pillars: [{position: [10.5, 10.0]}, {position: [11.0, 5.0]}]   # none between the robot and the group
tour: {greeting_s: 60}
crowd: {greet_distance_m: 2.3}
script:
  strangers:
    - {start: [7.5, 13.5], outfit: group}
  actions:
    - {do: leave_view, person: 2, side: right, reenter_side: right, start_s: 4, for_s: 12, event: away_p2}
    - {do: walk_to, person: 101, point: [7.5, 1.5], start_s: 7, speed_mps: 0.9, event: stranger_walk}
tracker: {type: tgrmpt}
weakened: "--gallery 1"   # ctest scenario_weakened.stranger_in_group_clothes: this tracker must fail the event
pass:
  - "event stranger_walk: no_group_id"
  - "event away_p2: same_id_within 1.5"
