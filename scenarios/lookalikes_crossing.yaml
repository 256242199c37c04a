# Five look-alikes (one outfit) stand in front of the robot; one walks slowly across the view close
# to the camera, passing in front of another and hiding that person's body for a while. Judged: do
# the crossing and the covered person keep their ids?
name: lookalikes_crossing
seed: 22
duration_s: 26
group: {seed: 9, size: 5, same_cloth: true, outfit: white_black}
camera: {width_px: 512, height_px: 512}
renderer: {face_size_px: 256}
hall:
  pillars: [{position: [10.5, 10.0]}, {position: [11.0, 5.0]}]   # none between the robot and the group
tour: {greeting_s: 60}
crowd: {greet_distance_m: 2.8}
script:
  actions:
    - {do: cross, person: 5, with: 3, distance_m: 1.2, speed_mps: 0.35, side: left, start_s: 4, event: cross_p5_p3}
tracker: {type: tgrmpt}
weakened: "--embedder builtin"   # ctest scenario_weakened.lookalikes_crossing: this tracker must fail the event
pass:
  - "event cross_p5_p3: ids_kept"
