# The paper's evaluation (TGRMPT, Tables II-V and Fig. 4) on a synthetic TGRDB test split:
#   tgrsim experiment experiments/paper.yaml --out DIR [--scale ci|medium|paper] [--shard i/N]
# Each sequence is rendered once and embedded once per embedder; every variant below then tracks
# on those features. A key given a list is swept (one variant per value). `paper:` holds the
# paper's figures (percent) shown beside ours in tables.md. Schema: docs/experiments.md.
name: paper
scenario: ../scenarios/tour_default.yaml
seed: 1
scale: ci
embedders: [learned, builtin]
scales:
  # a few minutes in the test suite: one casual and one same-cloth round of one test group
  - {name: ci, groups: 2, rounds: [0, 1], duration_s: 45, image_px: 512}
  # two test groups, all five rounds, two-minute tours
  - {name: medium, groups: 4, duration_s: 120, image_px: 512}
  # TGRDB's protocol: 18 groups x 5 rounds, whole tours, 1024 px; the 8 test groups give 40 videos
  - {name: paper, groups: 18, duration_s: 0, image_px: 1024}
variants:
  # Table II: the age threshold alpha (max_age; 0 = never deleted, the paper's infinity) at tau 0.5, wb only
  - name: alpha_30
    table: II
    tracker: tgrmpt
    features: wb
    tau: 0.5
    max_age: 30
    paper:
      casual: {HOTA: 33.6, AssA: 15.0, MOTA: 86.2, IDF1: 27.4}
      same_cloth: {HOTA: 31.7, AssA: 13.1, MOTA: 86.9, IDF1: 24.9}
  - name: alpha_100
    table: II
    tracker: tgrmpt
    features: wb
    tau: 0.5
    max_age: 100
    paper:
      casual: {HOTA: 36.0, AssA: 17.1, MOTA: 86.3, IDF1: 29.6}
      same_cloth: {HOTA: 34.8, AssA: 15.8, MOTA: 87.0, IDF1: 28.4}
  - name: alpha_500
    table: II
    tracker: tgrmpt
    features: wb
    tau: 0.5
    max_age: 500
    paper:
      casual: {HOTA: 37.8, AssA: 18.9, MOTA: 86.0, IDF1: 31.2}
      same_cloth: {HOTA: 37.2, AssA: 18.1, MOTA: 86.9, IDF1: 30.8}
  - name: alpha_inf
    table: II
    tracker: tgrmpt
    features: wb
    tau: 0.5
    max_age: 0
    paper:
      casual: {HOTA: 41.2, AssA: 22.5, MOTA: 85.5, IDF1: 36.4}
      same_cloth: {HOTA: 42.5, AssA: 23.6, MOTA: 86.4, IDF1: 37.7}
  # Fig. 4: tau swept with the mean and the min gallery distance, alpha = inf, wb only (the paper plots same cloth)
  - name: fig4
    table: fig4
    tracker: tgrmpt
    features: wb
    max_age: 0
    tau: [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.85, 0.9]
    distance: [mean, min]
  # Tables III and IV: whole body, head-shoulder (its boxes tracked and scored against gt_hs.txt, as
  # the paper's hs-only row), both (TGRMPT's defaults otherwise: alpha = inf, mean distance and
  # the tau our Fig. 4-style sweep on train groups chose for the shipped models, 0.7; the paper's was 0.85)
  - name: parts_wb
    table: III
    tracker: tgrmpt
    features: wb
    paper:
      casual: {HOTA: 71.2, MOTA: 87.1, IDF1: 81.2, TGR_HOTA: 74.3}
      same_cloth: {HOTA: 67.2, MOTA: 87.6, IDF1: 77.2, TGR_HOTA: 70.1}
  - name: parts_hs
    table: III
    tracker: tgrmpt
    features: hs
    boxes: hs
    paper:
      casual: {HOTA: 53.0, MOTA: 54.1, IDF1: 58.8, TGR_HOTA: 55.5}
      same_cloth: {HOTA: 51.9, MOTA: 56.2, IDF1: 56.3, TGR_HOTA: 54.9}
  - name: parts_wbhs
    table: III
    tracker: tgrmpt
    features: both
    paper:
      casual: {HOTA: 72.7, MOTA: 87.2, IDF1: 84.2, TGR_HOTA: 75.2}
      same_cloth: {HOTA: 68.7, MOTA: 87.6, IDF1: 77.9, TGR_HOTA: 72.1}
  # Table V: TGRMPT against every other tracker of the project (the paper compares ByteTrack and CenterTrack)
  - name: tgrmpt
    table: V
    tracker: tgrmpt
    paper:
      casual: {MOTA: 87.2, IDF1: 84.2, HOTA: 72.7, TGR_HOTA: 75.2}
      same_cloth: {MOTA: 87.6, IDF1: 77.9, HOTA: 68.7, TGR_HOTA: 72.1}
  - name: bytetrack
    table: V
    tracker: bytetrack
    paper:
      casual: {MOTA: 87.7, IDF1: 26.8, HOTA: 33.1, TGR_HOTA: 39.7}
      same_cloth: {MOTA: 87.3, IDF1: 23.7, HOTA: 30.8, TGR_HOTA: 34.5}
  - {name: deepsort, table: V, tracker: deepsort}
  - {name: sort, table: V, tracker: sort}
  - {name: ocsort, table: V, tracker: ocsort}
  - {name: botsort, table: V, tracker: botsort}
checks:
  # Table II: no track deleted beats every finite alpha (with a re-id that can find people again: the
  # built-in colour descriptor cannot, and keeping its tracks forever costs it; docs/experiments.md)
  - {check: alpha_inf.HOTA > alpha_30.HOTA, embedder: learned}
  - {check: alpha_inf.HOTA > alpha_100.HOTA, scales: [medium, paper]}
  - {check: alpha_inf.HOTA > alpha_500.HOTA, scales: [medium, paper]}
  # Fig. 4: the mean gallery distance beats the min (at the paper's tau and ours)
  - {check: fig4_tau0.85_mean.HOTA > fig4_tau0.85_min.HOTA, scales: [medium, paper]}
  - {check: fig4_tau0.7_mean.HOTA > fig4_tau0.7_min.HOTA, scales: [medium, paper]}
  # Table III: wb+hs > wb > hs
  - {check: parts_wbhs.HOTA > parts_wb.HOTA, embedder: learned, scales: [medium, paper]}
  - {check: parts_wb.HOTA > parts_hs.HOTA, scales: [medium, paper]}
  # Table IV: TGRHOTA above HOTA for TGRMPT
  - {check: parts_wbhs.TGR_HOTA >= parts_wbhs.HOTA, embedder: learned, scales: [medium, paper]}
  # Table V: TGRMPT far above ByteTrack
  - {check: tgrmpt.HOTA > bytetrack.HOTA, embedder: learned}
  - {check: tgrmpt.IDF1 > bytetrack.IDF1, embedder: learned}
