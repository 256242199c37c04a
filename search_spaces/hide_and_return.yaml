# How long may a visitor hide behind a pillar before the tracker gives them a new id when they come
# back? scenarios/pillar_occlusion.yaml (six visitors, person 3 hides behind pillar 1 and returns)
# with the hide's length, its start, who hides and where the pillar stands varied, at small
# images. ByteTrack (--tracker bytetrack) fails it once the hide outlasts its track buffer.
name: hide_and_return
base: ../scenarios/pillar_occlusion.yaml
set:
  camera: {width_px: 192, height_px: 192}
  renderer: {face_size_px: 96}
parameters:
  - {key: "script.actions[0].for_s", uniform: [0.5, 8]}
  - {key: "script.actions[0].start_s", uniform: [3, 8]}
  - {key: "script.actions[0].person", integer: [1, 6]}
  - {key: "hall.pillars[0].position[0]", uniform: [5.5, 7.5]}
objective:
  - {criterion: "event hide_p3: same_id_within 1.0", scale: 1.0}
  - {criterion: "event hide_p3: ids_kept", scale: 2.0}
