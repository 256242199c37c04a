# Where does a crossing look-alike take another's id? scenarios/lookalikes_crossing.yaml (five
# look-alikes in one outfit, person 5 walks across in front of person 3, who stands 2.8 m from the
# camera) with the crossing's distance from the camera, speed, side and start varied, at small
# images. A crossing 2.8 m away or more passes behind person 3: its premise (in front, covering)
# cannot hold there. The sampler comparison of docs/search.md runs it with --tracker bytetrack.
name: crossing_lookalikes
base: ../scenarios/lookalikes_crossing.yaml
set:
  camera: {width_px: 192, height_px: 192}
  renderer: {face_size_px: 96}
parameters:
  - {key: "script.actions[0].distance_m", uniform: [0.8, 2.6]}
  - {key: "script.actions[0].speed_mps", uniform: [0.3, 1.4]}
  - {key: "script.actions[0].side", choice: [left, right]}
  - {key: "script.actions[0].start_s", uniform: [2, 6]}
objective:
  - {criterion: "event cross_p5_p3: ids_kept", scale: 2.0}
  # never fails (AssA >= 0 always holds), but its margin ranks the passes: the event's margin is
  # +1.5 s (its whole window) for nearly every pass, so without it the sampler would sort passes by
  # noise; association accuracy drops as the tracker comes near to confusing the two
  - {criterion: "AssA >= 0", scale: 2.0}
