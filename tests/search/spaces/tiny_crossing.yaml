# The tiny search of tests/search/search_cli_test.sh: the look-alike crossing at 160 px, close to
# the camera, where ByteTrack (the tracker the test puts under it) loses the covered
# person's id; 2 rounds (2 runs, then 1).
name: tiny_crossing
base: ../../../scenarios/lookalikes_crossing.yaml
set:
  camera: {width_px: 160, height_px: 160}
  renderer: {face_size_px: 96}
parameters:
  - {key: "script.actions[0].distance_m", uniform: [0.8, 1.2]}
  - {key: "script.actions[0].speed_mps", uniform: [0.3, 0.6]}
objective:
  - {criterion: "event cross_p5_p3: ids_kept", scale: 2.0}
  - {criterion: "HOTA >= 0.3", scale: 0.1}
