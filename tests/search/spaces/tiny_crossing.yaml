# The tiny search of tests/search/search_cli_test.sh: the look-alike crossing at 160 px, close to
# the camera and slow, where ByteTrack (the tracker the test puts under it) loses the covered
# person's id; 2 rounds of 2 runs.
name: tiny_crossing
base: ../../../scenarios/lookalikes_crossing.yaml
set:
  camera: {width_px: 160, height_px: 160}
  renderer: {face_size_px: 96}
parameters:
  - {key: "script.actions[0].distance_m", uniform: [0.8, 1.3]}
  - {key: "script.actions[0].speed_mps", uniform: [0.28, 0.34]}
objective:
  - {criterion: "event cross_p5_p3: ids_kept", scale: 2.0}
  - {criterion: "HOTA >= 0.3", scale: 0.1}
