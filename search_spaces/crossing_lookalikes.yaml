# Where does a crossing look-alike take another's id? scenarios/lookalikes_crossing.yaml with the
# crossing's distance, speed, side and the group's round varied, at small images.
name: crossing_lookalikes
base: ../scenarios/lookalikes_crossing.yaml
set:
  camera: {width_px: 320, height_px: 320}
  renderer: {face_size_px: 160}
parameters:
  - {key: "script.actions[0].distance_m", uniform: [0.8, 2.4]}
  - {key: "script.actions[0].speed_mps", uniform: [0.3, 1.0]}
  - {key: "script.actions[0].side", choice: [left, right]}
  - {key: seed, integer: [1, 60]}
objective:
  - {criterion: "event cross_p5_p3: ids_kept", scale: 2.0}
