# One visitor leaves the group for a minute: walks off behind the robot, out of the fisheye's
# view, and comes back while the others stand in front of it. Judged: is the id from before the
# absence back within a second of the return?
name: long_absence
seed: 24
duration_s: 76
group: {seed: 13, size: 6, same_cloth: false}
camera: {width_px: 512, height_px: 512}
renderer: {face_size_px: 256}
hall:
  pillars: [{position: [10.5, 10.0]}, {position: [11.0, 5.0]}]   # none between the robot and the group
tour: {greeting_s: 120}
crowd: {greet_distance_m: 2.5}
script:
  actions:
    - {do: leave_group, person: 4, side: right, start_s: 2, for_s: 60, event: away_p4}
tracker: {type: tgrmpt}
weakened: "--tracker bytetrack"   # ctest scenario_weakened.long_absence: this tracker must fail the event
pass:
  - "event away_p4: same_id_within 1.0"
