base: ../../../scenarios/lookalikes_crossing.yaml
parameters:
  - {key: "script.actions[0].side", choice: [left, up]}
objective:
  - {criterion: "event cross_p5_p3: ids_kept"}
