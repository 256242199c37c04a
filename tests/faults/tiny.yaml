# A 2-second same-cloth tour at 192 x 192 px for the fault tests (tests/faults/): long enough to
# render, write images and ground truth, short enough to be killed 20 times per command.
name: tiny
seed: 3
duration_s: 2
group: {seed: 5, size: 5, same_cloth: true}
camera: {width_px: 192, height_px: 192}
renderer: {face_size_px: 96}
tracker: {type: sort}
pass:
  - "HOTA >= 0.0"
