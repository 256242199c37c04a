# The group stands in front of the robot while its head sweeps fast to +90, -90 degrees and back:
# everyone races across the image and some leave the view and come back. Judged: does everyone in
# view before the sweep hold the same id after it?
name: head_sweep_standing
seed: 33
duration_s: 25
group: {seed: 15, size: 6, same_cloth: false}
camera: {width_px: 512, height_px: 512}
renderer: {face_size_px: 256}
hall:
  pillars: [{position: [10.5, 10.0]}, {position: [11.0, 5.0]}]   # none between the robot and the group
tour: {greeting_s: 60}
crowd: {greet_distance_m: 2.3}
script:
  actions:
    - {do: head_sweep, start_s: 8, amplitude_deg: 90, rate_dps: 120, event: sweep}
tracker: {type: tgrmpt}
weakened: "--tracker bytetrack"   # ctest scenario_weakened.head_sweep_standing: this tracker must fail the event
pass:
  - "event sweep: ids_kept"
