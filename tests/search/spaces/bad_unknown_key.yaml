base: ../../../scenarios/lookalikes_crossing.yaml
parameters:
  - {key: "script.actions[0].distance_m", uniform: [1.1, 1.5]}
  - {key: "script.actions[0].sped_mps", uniform: [0.4, 0.6]}
objective:
  - {criterion: "event cross_p5_p3: ids_kept"}
