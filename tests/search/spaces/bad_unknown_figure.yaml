base: ../../../scenarios/lookalikes_crossing.yaml
parameters:
  - {key: "script.actions[0].distance_m", uniform: [1.1, 1.5]}
objective:
  - {criterion: "event cross_p5_p3: ids_kept"}
  - {criterion: "HOTTA >= 0.5", scale: 0.1}
