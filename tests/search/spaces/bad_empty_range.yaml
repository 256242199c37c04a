base: ../../../scenarios/lookalikes_crossing.yaml
parameters:
  - {key: "script.actions[0].distance_m", uniform: [1.5, 1.5]}
objective:
  - {criterion: "event cross_p5_p3: ids_kept"}
