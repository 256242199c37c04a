# A same-cloth group (one outfit: only heads and hair differ) stands in front of the robot, whose
# head follows one visitor, the VIP (person 3). A look-alike walks slowly across the view close to
# the camera, in front of the VIP, hiding the VIP's body for a while. A tracker that hands the VIP's
# id to the look-alike turns the head to the wrong person, and the VIP drifts out of view.
name: vip_same_cloth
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
    - {do: cross, person: 5, with: 3, distance_m: 1.2, speed_mps: 0.35, side: left, start_s: 4, event: cross_p5_vip}
tracker: {type: tgrmpt}
head: {controller: follow_person, vip: 3}
weakened: "--embedder builtin"   # ctest scenario_weakened: this tracker must lose the VIP
pass:
  - "VIP_ID_KEPT >= 0.9"
