# One visitor walks out of the fisheye's view on the robot's left, waits behind it and comes back
# into view on the right. Judged: is the id from before back within a second of the return?
name: leave_left_reenter_right
seed: 32
duration_s: 30
group: {seed: 11, size: 5, same_cloth: false}
camera: {width_px: 512, height_px: 512}
renderer: {face_size_px: 256}
hall:
  pillars: [{position: [10.5, 10.0]}, {position: [11.0, 5.0]}]   # none between the robot and the group
tour: {greeting_s: 60}
crowd: {greet_distance_m: 2.5}
script:
  actions:
    - {do: leave_view, person: 5, side: left, reenter_side: right, start_s: 5, for_s: 6, event: reenter_p5}
tracker: {type: tgrmpt}
weakened: "--tracker bytetrack"   # ctest scenario_weakened.leave_left_reenter_right: this tracker must fail the event
pass:
  - "event reenter_p5: same_id_within 1.0"
