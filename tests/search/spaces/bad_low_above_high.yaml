base: ../../../scenarios/lookalikes_crossing.yaml
parameters:
  - {key: group.seed, integer: [1, 40]}
  - {key: "script.actions[0].speed_mps", uniform: [0.6, 0.4]}
objective:
  - {criterion: "event cross_p5_p3: ids_kept"}
