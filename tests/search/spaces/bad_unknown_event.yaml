base: ../../../scenarios/lookalikes_crossing.yaml
parameters:
  - {key: "script.actions[0].distance_m", uniform: [1.1, 1.5]}
objective:
  - {criterion: "event cross_p5_p4: ids_kept", scale: 2}
