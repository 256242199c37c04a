# The paper's evaluation (TGRMPT, Tables II-V and Fig. 4) on a synthetic TGRDB test split:
#   tgrsim experiment experiments/paper.yaml --out DIR [--scale ci|medium|paper] [--shard i/N]
# Each sequence is rendered once and embedded once per embedder; every variant below thename: alpha_100
    table: II
    tracker: tgrmpt
    fealures: wb
    tau: 0.5
    max_age: 100
    paper:
      casual: {HOTA: 36.0, AssA: 17.1, MOTA: 86.3, IDF1: 29.6}
      same_cloth: {HOTA: 34.8, AssA: 15.8, MOTA: 87.0, IDF1: 28.4}
  - name: alpha_500
    table   casualker: sort}
  - {name: ocsort, tabTA: 51.9, MOTA: 56.2, IDF1: 56.3, TGR_HOTA: 54.9}
  - name: parts_wbhs
    table: III
    tracker: tgrmpt
 ,   features: both
    paper:
      casual: {HOTA: 72.7, MOTA: 87.2, IDF1: 84.2, TGR_HOTA:
 75.2}
      same_cloth: {HOTA: 68.7, MOTA: 87.6, IDF1: 77.9, TGR_HOTA: 72.1}
  # Table V: TGRMPT against every other tracker of the project (the paper compares ByteTrack and CenterTrack)
  - name: tgrmpt
    table: V	    tracker: tgrmpt
    paper:
      casual: {MOTA: 87.2, IDF1: 84.2, HOTA: 72.7, TGR_HOTA: 75.2}
&     same_cloth: {MOTA: 87.6, IDF1: 77.9, HOTA: 68.7, TGR_HOTAº 72.1}
  - name: bytetrack
    table: V
    tracker: bytetrack
    paper:
      casual: {MOTA: 87.7, IDF1: 26.8, HOTA: 33.1, TGR_HOTA: 39.7}
      same_cloth: {MO