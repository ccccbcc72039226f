# Learned by `clothsep learn` (behaviors/lab/learner.py): the base statistics
# file's counts plus the grasp outcomes and observations that episode and
# calibration logs attest (ground truth), a Dirichlet posterior per table row
# (counts + the base's counts, smoothed with alpha below).  Grasp tables per
# action (so per direction), observation tables per area.  The logs (by
# sha256) and the counts added are in the provenance; samples whose truth
# could not be attributed were set apart, not counted.
format: clothsep-statistics/1
count_cap: 5
name: twin-laundry-seed13-widened-k5
provenance: |-
  twin-laundry-seed13 (twin.yaml, sha256 7c87f3ded1a4ac094045600aa972235bee486c6311cc995359f05064f1e46275), count cap 3, widened to 5 (planning.widen): an assumption for piles past 3, not a measurement. Its provenance: Measured in the twin (clothsep 0.1.0): 1317 trials used, 3 discarded, 20 per cell, seed 13; plus the 440 trials of calibration-laundry-seed12.jsonl (sha256 e77e62e0ccae25e5), world laundry, frames counted by the project's perception; actions and settings from paper.yaml.
  Learned by clothsep learn (clothsep 0.1.0) on twin-widened-k5.yaml (sha256 12986c21e9359460e59a0381baedb4d5fe0c7d3ba458bbc2f371c12ba5dc54ef) from 16 logs (14 episode, 2 calibration): 1675 grasp samples and 3416 observation samples added, 71 grasp and 76 observation samples set apart.
  - log sha256 e77e62e0ccae25e5bcd34ea75fec554ae35370b432de48ab0186f58ee0713fda calibration-laundry-seed12.jsonl (calibration): grasp +432, observe +880, set apart 8 grasp / 0 observation
  - log sha256 26925a7ef6ad3a5156b596fae932f4f23d1264658329ad5a82c45e19d47e9707 calibration-laundry-seed13.jsonl (calibration): grasp +868, observe +1754, set apart 12 grasp / 6 observation
  - log sha256 1648a71e0d361982486a5934f2470a7873471eb01b129324cd52de0ef7ffe3c1 laundry-5-partial-seed4001.jsonl (episode): grasp +8, observe +16, set apart 0 grasp / 0 observation
  - log sha256 7f5f706eb096aca6a1427d973f69db2f0b4f763a6f71a6fa9af815618ce82b9a laundry-5-partial-seed4002.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 aff4cb52b4bc1c167ecf57708dc21be9e4ed220e09788909625bf719b9fd4bc5 laundry-5-partial-seed4003.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 cefebb74acb01d2159f84f289dc802b349cba7c36534e8d14711e7219ed11c01 laundry-5-partial-seed4004.jsonl (episode): grasp +37, observe +78, set apart 4 grasp / 4 observation
  - log sha256 78196b5e984dc40691d1b3f0de75437d31ff5e4ba44048c390a3fc572f1aec92 laundry-5-partial-seed4005.jsonl (episode): grasp +19, observe +42, set apart 2 grasp / 0 observation
  - log sha256 9cf9b0cce0bc401a775cc38e13385827f846cb73b2383b374c2788cf26517070 laundry-5-partial-seed4006.jsonl (episode): grasp +36, observe +80, set apart 5 grasp / 2 observation
  - log sha256 eb500e3dfd0e7f6d34d80b12df5d87e7a0b365985326f93210ef708885629864 laundry-5-partial-seed4007.jsonl (episode): grasp +4, observe +8, set apart 0 grasp / 0 observation
  - log sha256 00accd694a58cf42dfdbe509ea516cde32c4331e7f67d4b5c6b0c91918b8dc2e laundry-5-partial-seed4008.jsonl (episode): grasp +35, observe +68, set apart 3 grasp / 8 observation
  - log sha256 ec9a071a0b59cc18ee4134814a7f3d6f35354939809ac7dca66bcd8a8704b74c laundry-5-partial-seed4009.jsonl (episode): grasp +39, observe +82, set apart 2 grasp / 0 observation
  - log sha256 93f99cb48cad7fc20568ab172029d74fe3afbe9850dca4e2cdb6c95eb984b456 laundry-5-partial-seed4010.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 4c8efa4cf5ee6e191a8b6fb9d1cb5f54ba72f68cd081bce24e84195cc5ce10e9 laundry-5-partial-seed4011.jsonl (episode): grasp +39, observe +82, set apart 2 grasp / 0 observation
  - log sha256 638b797059ca0967c4f5611e0815555e8ca9d53b791d0b829e2ba4ed6aed9d1a laundry-5-partial-seed4012.jsonl (episode): grasp +38, observe +80, set apart 3 grasp / 2 observation
  - log sha256 720adfc46e7e14eade8e43ade042472839e49ce59dbcbf1025347e9e4b58cd96 laundry-5-partial-seed4013.jsonl (episode): grasp +0, observe +0, set apart 27 grasp / 54 observation
  - log sha256 f00acb73e307fd47458dc7307179048aeb4588571fe810a64043650aeb5aa480 laundry-5-partial-seed4014.jsonl (episode): grasp +0, observe +0, set apart 0 grasp / 0 observation
  - added grasp[move L->R highest deep/config-1]: [[0, 0, 0, 0, 0, 0, 0], [0, 15, 0, 0, 0, 0, 0], [0, 1, 14, 0, 0, 0, 0], [0, 0, 0, 14, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 15, 0], [0, 0, 0, 0, 0, 0, 0]]
  - added grasp[move L->R highest deep/config-2]: [[0, 0, 0, 0, 0, 0, 0], [0, 16, 0, 0, 0, 0, 0], [0, 0, 13, 0, 0, 0, 0], [0, 0, 1, 14, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 15, 0], [0, 0, 0, 0, 0, 0, 0]]
  - added grasp[move L->R highest deep/config-4]: [[0, 0, 0, 0, 0, 0, 0], [1, 14, 0, 0, 0, 0, 0], [0, 1, 14, 0, 0, 0, 0], [0, 0, 0, 15, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 15, 0], [0, 0, 0, 0, 0, 0, 0]]
  - added grasp[move L->R highest shallow/config-1]: [[0, 0, 0, 0, 0, 0, 0], [13, 5, 0, 0, 0, 0, 0], [14, 3, 1, 0, 0, 0, 0], [12, 1, 1, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0], [10, 1, 4, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0]]
  - added grasp[move L->R highest shallow/config-3]: [[0, 0, 0, 0, 0, 0, 0], [7, 8, 0, 0, 0, 0, 0], [11, 3, 1, 0, 0, 0, 0], [13, 2, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0], [8, 2, 4, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0]]
  - added grasp[move L->R wrinkle deep/config-1]: [[0, 0, 0, 0, 0, 0, 0], [0, 15, 0, 0, 0, 0, 0], [0, 3, 26, 0, 0, 0, 0], [0, 0, 13, 29, 0, 0, 0], [2, 0, 4, 9, 36, 0, 0], [0, 3, 5, 4, 16, 25, 0], [0, 0, 0, 0, 0, 0, 0]]
  - added grasp[move L->R wrinkle deep/config-2]: [[0, 0, 0, 0, 0, 0, 0], [0, 15, 0, 0, 0, 0, 0], [0, 1, 14, 0, 0, 0, 0], [0, 0, 2, 13, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0], [0, 0, 1, 0, 2, 12, 0], [0, 0, 0, 0, 0, 0, 0]]
  - added grasp[move L->R wrinkle deep/config-4]: [[0, 0, 0, 0, 0, 0, 0], [0, 15, 0, 0, 0, 0, 0], [0, 0, 15, 0, 0, 0, 0], [0, 0, 1, 14, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 1, 1, 13, 0], [0, 0, 0, 0, 0, 0, 0]]
  - added grasp[move L->R wrinkle shallow/config-1]: [[1, 0, 0, 0, 0, 0, 0], [15, 19, 0, 0, 0, 0, 0], [9, 4, 3, 0, 0, 0, 0], [10, 4, 1, 1, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0], [11, 1, 2, 0, 0, 1, 0], [0, 0, 0, 0, 0, 0, 0]]
  - added grasp[move L->R wrinkle shallow/config-3]: [[0, 0, 0, 0, 0, 0, 0], [9, 6, 0, 0, 0, 0, 0], [12, 7, 5, 0, 0, 0, 0], [7, 1, 6, 3, 0, 0, 0], [3, 1, 0, 0, 1, 0, 0], [9, 1, 3, 0, 0, 1, 0], [0, 0, 0, 0, 0, 0, 0]]
  - added grasp[move R->L highest deep/config-1]: [[0, 0, 0, 0, 0, 0, 0], [0, 15, 0, 0, 0, 0, 0], [0, 2, 12, 0, 0, 0, 0], [0, 0, 1, 14, 0, 0, 0], [0, 0, 0, 0, 15, 0, 0], [0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0]]
  - added grasp[move R->L highest deep/config-2]: [[0, 0, 0, 0, 0, 0, 0], [0, 15, 0, 0, 0, 0, 0], [0, 5, 10, 0, 0, 0, 0], [0, 0, 1, 14, 0, 0, 0], [0, 0, 0, 0, 14, 0, 0], [0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0]]
  - added grasp[move R->L highest deep/config-4]: [[0, 0, 0, 0, 0, 0, 0], [0, 15, 0, 0, 0, 0, 0], [0, 2, 13, 0, 0, 0, 0], [0, 1, 0, 14, 0, 0, 0], [0, 0, 0, 0, 15, 0, 0], [0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0]]
  - added grasp[move R->L highest shallow/config-1]: [[0, 0, 0, 0, 0, 0, 0], [11, 7, 0, 0, 0, 0, 0], [9, 2, 5, 0, 0, 0, 0], [7, 1, 5, 0, 0, 0, 0], [9, 0, 6, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0]]
  - added grasp[move R->L highest shallow/config-3]: [[0, 0, 0, 0, 0, 0, 0], [9, 6, 0, 0, 0, 0, 0], [9, 3, 3, 0, 0, 0, 0], [5, 2, 8, 0, 0, 0, 0], [6, 1, 7, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0]]
  - added grasp[move R->L wrinkle deep/config-1]: [[0, 0, 0, 0, 0, 0, 0], [0, 15, 0, 0, 0, 0, 0], [0, 4, 22, 0, 0, 0, 0], [0, 0, 7, 33, 0, 0, 0], [1, 0, 8, 20, 39, 0, 0], [0, 1, 3, 8, 6, 26, 0], [0, 0, 0, 0, 0, 0, 0]]
  - added grasp[move R->L wrinkle deep/config-2]: [[0, 0, 0, 0, 0, 0, 0], [0, 15, 0, 0, 0, 0, 0], [0, 3, 12, 0, 0, 0, 0], [0, 0, 4, 11, 0, 0, 0], [0, 0, 0, 3, 11, 0, 0], [0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0]]
  - added grasp[move R->L wrinkle deep/config-4]: [[0, 0, 0, 0, 0, 0, 0], [0, 15, 0, 0, 0, 0, 0], [0, 0, 15, 0, 0, 0, 0], [0, 0, 1, 14, 0, 0, 0], [0, 0, 0, 2, 13, 0, 0], [0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0]]
  - added grasp[move R->L wrinkle shallow/config-1]: [[0, 0, 0, 0, 0, 0, 0], [6, 28, 0, 0, 0, 0, 0], [3, 6, 9, 0, 0, 0, 0], [9, 3, 3, 0, 0, 0, 0], [8, 4, 1, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0]]
  - added grasp[move R->L wrinkle shallow/config-3]: [[0, 0, 0, 0, 0, 0, 0], [0, 15, 0, 0, 0, 0, 0], [3, 8, 11, 0, 0, 0, 0], [7, 5, 5, 2, 0, 0, 0], [5, 2, 3, 4, 1, 0, 0], [2, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0]]
  - added grasp[remove L]: [[0, 0, 0, 0, 0, 0, 0], [0, 32, 0, 0, 0, 0, 0], [0, 13, 3, 0, 0, 0, 0], [0, 5, 10, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0], [0, 4, 10, 0, 0, 1, 0], [0, 0, 0, 0, 0, 0, 0]]
  - added grasp[remove R]: [[0, 0, 0, 0, 0, 0, 0], [0, 20, 0, 0, 0, 0, 0], [0, 6, 8, 0, 0, 0, 0], [0, 0, 15, 0, 0, 0, 0], [0, 1, 14, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0]]
  - added observe[left]: [[804, 2, 0, 0, 0, 0, 0], [0, 209, 0, 0, 0, 0, 0], [0, 87, 109, 4, 3, 0, 0], [0, 47, 72, 81, 13, 3, 0], [0, 1, 14, 31, 22, 1, 0], [0, 26, 34, 55, 61, 29, 0], [0, 0, 0, 0, 0, 0, 0]]
  - added observe[right]: [[793, 4, 0, 0, 0, 0, 0], [0, 197, 2, 0, 0, 0, 0], [0, 88, 108, 12, 2, 0, 0], [0, 35, 71, 98, 7, 2, 0], [0, 19, 60, 77, 82, 2, 0], [0, 0, 1, 20, 21, 7, 0], [0, 0, 0, 0, 0, 0, 0]]
discount: 0.95
rewards:
  remove_several: -100.0
  remove_one: 1.0
  remove_last: 5.0
  otherwise: -1.0
more_than_cap:
  6: 0.5
  7: 0.5
smoothing:
  alpha: 1.0
actions: paper
grasp:
  move R->L highest deep/config-1:
    units: counts
    source: 'widened from twin.yaml (sha256 7c87f3ded1a4ac09) by planning.widen: rows 0..3 are its rows,
      rows 4..>5 its >3 row, >3 read as all'
    trials: 125
    table:
    - [10, 0, 0, 0, 0, 0, 0]
    - [0, 25, 0, 0, 0, 0, 0]
    - [0, 3, 20, 0, 0, 0, 0]
    - [0, 0, 2, 23, 0, 0, 0]
    - [0, 0, 0, 0, 24, 0, 0]
    - [0, 0, 0, 0, 0, 9, 0]
    - [0, 0, 0, 0, 0, 0, 9]
    notes: probability counted as 10 trials per row (--prior-weight); clothsep learn added 59 samples
      (the provenance lists them)
  move R->L highest deep/config-2:
    units: counts
    source: 'widened from twin.yaml (sha256 7c87f3ded1a4ac09) by planning.widen: rows 0..3 are its rows,
      rows 4..>5 its >3 row, >3 read as all'
    trials: 126
    table:
    - [10, 0, 0, 0, 0, 0, 0]
    - [0, 25, 0, 0, 0, 0, 0]
    - [0, 7, 18, 0, 0, 0, 0]
    - [0, 0, 2, 23, 0, 0, 0]
    - [0, 0, 0, 0, 23, 0, 0]
    - [0, 0, 0, 0, 0, 9, 0]
    - [0, 0, 0, 0, 0, 0, 9]
    notes: probability counted as 10 trials per row (--prior-weight); clothsep learn added 59 samples
      (the provenance lists them)
  move R->L highest deep/config-4:
    units: counts
    source: 'widened from twin.yaml (sha256 7c87f3ded1a4ac09) by planning.widen: rows 0..3 are its rows,
      rows 4..>5 its >3 row, >3 read as all'
    trials: 126
    table:
    - [10, 0, 0, 0, 0, 0, 0]
    - [1, 24, 0, 0, 0, 0, 0]
    - [0, 3, 21, 0, 0, 0, 0]
    - [0, 2, 0, 23, 0, 0, 0]
    - [0, 0, 0, 0, 24, 0, 0]
    - [0, 0, 0, 0, 0, 9, 0]
    - [0, 0, 0, 0, 0, 0, 9]
    notes: probability counted as 10 trials per row (--prior-weight); clothsep learn added 60 samples
      (the provenance lists them)
  move R->L highest shallow/config-1:
    units: counts
    source: 'widened from twin.yaml (sha256 7c87f3ded1a4ac09) by planning.widen: rows 0..3 are its rows,
      rows 4..>5 its >3 row, >3 read as all'
    trials: 132
    table:
    - [10, 0, 0, 0, 0, 0, 0]
    - [18, 10, 0, 0, 0, 0, 0]
    - [16, 3, 7, 0, 0, 0, 0]
    - [13, 2, 8, 0, 0, 0, 0]
    - [15, 1, 9, 0, 0, 0, 0]
    - [6, 1, 3, 0, 0, 0, 0]
    - [6, 1, 3, 0, 0, 0, 0]
    notes: probability counted as 10 trials per row (--prior-weight); clothsep learn added 62 samples
      (the provenance lists them)
  move R->L highest shallow/config-3:
    units: counts
    source: 'widened from twin.yaml (sha256 7c87f3ded1a4ac09) by planning.widen: rows 0..3 are its rows,
      rows 4..>5 its >3 row, >3 read as all'
    trials: 126
    table:
    - [10, 0, 0, 0, 0, 0, 0]
    - [14, 11, 0, 0, 0, 0, 0]
    - [15, 5, 5, 0, 0, 0, 0]
    - [11, 3, 11, 0, 0, 0, 0]
    - [10, 2, 11, 0, 0, 0, 0]
    - [4, 1, 4, 0, 0, 0, 0]
    - [4, 1, 4, 0, 0, 0, 0]
    notes: probability counted as 10 trials per row (--prior-weight); clothsep learn added 59 samples
      (the provenance lists them)
  move R->L wrinkle deep/config-1:
    units: counts
    source: 'widened from twin.yaml (sha256 7c87f3ded1a4ac09) by planning.widen: rows 0..3 are its rows,
      rows 4..>5 its >3 row, >3 read as all'
    trials: 263
    table:
    - [10, 0, 0, 0, 0, 0, 0]
    - [0, 25, 0, 0, 0, 0, 0]
    - [0, 6, 30, 0, 0, 0, 0]
    - [0, 0, 11, 39, 0, 0, 0]
    - [1, 0, 9, 23, 45, 0, 0]
    - [0, 1, 4, 11, 6, 32, 0]
    - [0, 0, 1, 3, 0, 0, 6]
    notes: probability counted as 10 trials per row (--prior-weight); clothsep learn added 193 samples
      (the provenance lists them)
  move R->L wrinkle deep/config-2:
    units: counts
    source: 'widened from twin.yaml (sha256 7c87f3ded1a4ac09) by planning.widen: rows 0..3 are its rows,
      rows 4..>5 its >3 row, >3 read as all'
    trials: 128
    table:
    - [10, 0, 0, 0, 0, 0, 0]
    - [0, 25, 0, 0, 0, 0, 0]
    - [0, 5, 20, 0, 0, 0, 0]
    - [0, 0, 6, 18, 0, 0, 0]
    - [0, 0, 1, 4, 19, 0, 0]
    - [0, 0, 1, 1, 0, 8, 0]
    - [0, 0, 1, 1, 0, 0, 8]
    notes: probability counted as 10 trials per row (--prior-weight); clothsep learn added 59 samples
      (the provenance lists them)
  move R->L wrinkle deep/config-4:
    units: counts
    source: 'widened from twin.yaml (sha256 7c87f3ded1a4ac09) by planning.widen: rows 0..3 are its rows,
      rows 4..>5 its >3 row, >3 read as all'
    trials: 126
    table:
    - [10, 0, 0, 0, 0, 0, 0]
    - [0, 25, 0, 0, 0, 0, 0]
    - [0, 0, 24, 0, 0, 0, 0]
    - [0, 0, 2, 23, 0, 0, 0]
    - [0, 0, 0, 3, 21, 0, 0]
    - [0, 0, 0, 1, 0, 8, 0]
    - [0, 0, 0, 1, 0, 0, 8]
    notes: probability counted as 10 trials per row (--prior-weight); clothsep learn added 60 samples
      (the provenance lists them)
  move R->L wrinkle shallow/config-1:
    units: counts
    source: 'widened from twin.yaml (sha256 7c87f3ded1a4ac09) by planning.widen: rows 0..3 are its rows,
      rows 4..>5 its >3 row, >3 read as all'
    trials: 152
    table:
    - [10, 0, 0, 0, 0, 0, 0]
    - [11, 33, 0, 0, 0, 0, 0]
    - [6, 9, 12, 0, 0, 0, 0]
    - [15, 5, 4, 1, 0, 0, 0]
    - [14, 6, 2, 1, 1, 0, 0]
    - [6, 2, 1, 1, 0, 1, 0]
    - [6, 2, 1, 1, 0, 0, 1]
    notes: probability counted as 10 trials per row (--prior-weight); clothsep learn added 80 samples
      (the provenance lists them)
  move R->L wrinkle shallow/config-3:
    units: counts
    source: 'widened from twin.yaml (sha256 7c87f3ded1a4ac09) by planning.widen: rows 0..3 are its rows,
      rows 4..>5 its >3 row, >3 read as all'
    trials: 140
    table:
    - [10, 0, 0, 0, 0, 0, 0]
    - [3, 22, 0, 0, 0, 0, 0]
    - [6, 12, 13, 0, 0, 0, 0]
    - [11, 7, 9, 3, 0, 0, 0]
    - [9, 3, 5, 5, 2, 0, 0]
    - [6, 1, 2, 1, 0, 1, 0]
    - [4, 1, 2, 1, 0, 0, 1]
    notes: probability counted as 10 trials per row (--prior-weight); clothsep learn added 73 samples
      (the provenance lists them)
  move L->R highest deep/config-1:
    units: counts
    source: 'widened from twin.yaml (sha256 7c87f3ded1a4ac09) by planning.widen: rows 0..3 are its rows,
      rows 4..>5 its >3 row, >3 read as all'
    trials: 125
    table:
    - [10, 0, 0, 0, 0, 0, 0]
    - [0, 25, 0, 0, 0, 0, 0]
    - [0, 2, 22, 0, 0, 0, 0]
    - [0, 0, 1, 23, 0, 0, 0]
    - [0, 0, 0, 0, 9, 0, 0]
    - [0, 0, 0, 0, 0, 24, 0]
    - [0, 0, 0, 0, 0, 0, 9]
    notes: probability counted as 10 trials per row (--prior-weight); clothsep learn added 59 samples
      (the provenance lists them)
  move L->R highest deep/config-2:
    units: counts
    source: 'widened from twin.yaml (sha256 7c87f3ded1a4ac09) by planning.widen: rows 0..3 are its rows,
      rows 4..>5 its >3 row, >3 read as all'
    trials: 126
    table:
    - [10, 0, 0, 0, 0, 0, 0]
    - [0, 26, 0, 0, 0, 0, 0]
    - [0, 2, 21, 0, 0, 0, 0]
    - [0, 0, 2, 23, 0, 0, 0]
    - [0, 0, 0, 0, 9, 0, 0]
    - [0, 0, 0, 0, 0, 24, 0]
    - [0, 0, 0, 0, 0, 0, 9]
    notes: probability counted as 10 trials per row (--prior-weight); clothsep learn added 59 samples
      (the provenance lists them)
  move L->R highest deep/config-4:
    units: counts
    source: 'widened from twin.yaml (sha256 7c87f3ded1a4ac09) by planning.widen: rows 0..3 are its rows,
      rows 4..>5 its >3 row, >3 read as all'
    trials: 126
    table:
    - [10, 0, 0, 0, 0, 0, 0]
    - [2, 23, 0, 0, 0, 0, 0]
    - [0, 2, 22, 0, 0, 0, 0]
    - [0, 1, 0, 24, 0, 0, 0]
    - [0, 0, 0, 0, 9, 0, 0]
    - [0, 0, 0, 0, 0, 24, 0]
    - [0, 0, 0, 0, 0, 0, 9]
    notes: probability counted as 10 trials per row (--prior-weight); clothsep learn added 60 samples
      (the provenance lists them)
  move L->R highest shallow/config-1:
    units: counts
    source: 'widened from twin.yaml (sha256 7c87f3ded1a4ac09) by planning.widen: rows 0..3 are its rows,
      rows 4..>5 its >3 row, >3 read as all'
    trials: 135
    table:
    - [10, 0, 0, 0, 0, 0, 0]
    - [20, 8, 0, 0, 0, 0, 0]
    - [21, 4, 3, 0, 0, 0, 0]
    - [18, 2, 4, 0, 0, 0, 0]
    - [6, 1, 3, 0, 0, 0, 0]
    - [16, 2, 7, 0, 0, 0, 0]
    - [6, 1, 3, 0, 0, 0, 0]
    notes: probability counted as 10 trials per row (--prior-weight); clothsep learn added 65 samples
      (the provenance lists them)
  move L->R highest shallow/config-3:
    units: counts
    source: 'widened from twin.yaml (sha256 7c87f3ded1a4ac09) by planning.widen: rows 0..3 are its rows,
      rows 4..>5 its >3 row, >3 read as all'
    trials: 126
    table:
    - [10, 0, 0, 0, 0, 0, 0]
    - [12, 13, 0, 0, 0, 0, 0]
    - [17, 5, 3, 0, 0, 0, 0]
    - [19, 3, 3, 0, 0, 0, 0]
    - [4, 1, 4, 0, 0, 0, 0]
    - [12, 3, 8, 0, 0, 0, 0]
    - [4, 1, 4, 0, 0, 0, 0]
    notes: probability counted as 10 trials per row (--prior-weight); clothsep learn added 59 samples
      (the provenance lists them)
  move L->R wrinkle deep/config-1:
    units: counts
    source: 'widened from twin.yaml (sha256 7c87f3ded1a4ac09) by planning.widen: rows 0..3 are its rows,
      rows 4..>5 its >3 row, >3 read as all'
    trials: 260
    table:
    - [10, 0, 0, 0, 0, 0, 0]
    - [0, 25, 0, 0, 0, 0, 0]
    - [0, 5, 34, 0, 0, 0, 0]
    - [0, 0, 17, 35, 0, 0, 0]
    - [2, 0, 5, 12, 42, 0, 0]
    - [0, 3, 6, 7, 16, 31, 0]
    - [0, 0, 1, 3, 0, 0, 6]
    notes: probability counted as 10 trials per row (--prior-weight); clothsep learn added 190 samples
      (the provenance lists them)
  move L->R wrinkle deep/config-2:
    units: counts
    source: 'widened from twin.yaml (sha256 7c87f3ded1a4ac09) by planning.widen: rows 0..3 are its rows,
      rows 4..>5 its >3 row, >3 read as all'
    trials: 129
    table:
    - [10, 0, 0, 0, 0, 0, 0]
    - [0, 25, 0, 0, 0, 0, 0]
    - [0, 3, 22, 0, 0, 0, 0]
    - [0, 0, 4, 20, 0, 0, 0]
    - [0, 0, 1, 1, 8, 0, 0]
    - [0, 0, 2, 1, 2, 20, 0]
    - [0, 0, 1, 1, 0, 0, 8]
    notes: probability counted as 10 trials per row (--prior-weight); clothsep learn added 60 samples
      (the provenance lists them)
  move L->R wrinkle deep/config-4:
    units: counts
    source: 'widened from twin.yaml (sha256 7c87f3ded1a4ac09) by planning.widen: rows 0..3 are its rows,
      rows 4..>5 its >3 row, >3 read as all'
    trials: 126
    table:
    - [10, 0, 0, 0, 0, 0, 0]
    - [0, 25, 0, 0, 0, 0, 0]
    - [0, 0, 24, 0, 0, 0, 0]
    - [0, 0, 2, 23, 0, 0, 0]
    - [0, 0, 0, 1, 8, 0, 0]
    - [0, 0, 0, 2, 1, 21, 0]
    - [0, 0, 0, 1, 0, 0, 8]
    notes: probability counted as 10 trials per row (--prior-weight); clothsep learn added 60 samples
      (the provenance lists them)
  move L->R wrinkle shallow/config-1:
    units: counts
    source: 'widened from twin.yaml (sha256 7c87f3ded1a4ac09) by planning.widen: rows 0..3 are its rows,
      rows 4..>5 its >3 row, >3 read as all'
    trials: 154
    table:
    - [11, 0, 0, 0, 0, 0, 0]
    - [20, 24, 0, 0, 0, 0, 0]
    - [12, 7, 6, 0, 0, 0, 0]
    - [16, 6, 2, 2, 0, 0, 0]
    - [6, 2, 1, 1, 1, 0, 0]
    - [17, 3, 3, 1, 0, 2, 0]
    - [6, 2, 1, 1, 0, 0, 1]
    notes: probability counted as 10 trials per row (--prior-weight); clothsep learn added 82 samples
      (the provenance lists them)
  move L->R wrinkle shallow/config-3:
    units: counts
    source: 'widened from twin.yaml (sha256 7c87f3ded1a4ac09) by planning.widen: rows 0..3 are its rows,
      rows 4..>5 its >3 row, >3 read as all'
    trials: 142
    table:
    - [10, 0, 0, 0, 0, 0, 0]
    - [12, 13, 0, 0, 0, 0, 0]
    - [15, 11, 7, 0, 0, 0, 0]
    - [11, 3, 10, 4, 0, 0, 0]
    - [7, 2, 2, 1, 2, 0, 0]
    - [13, 2, 5, 1, 0, 2, 0]
    - [4, 1, 2, 1, 0, 0, 1]
    notes: probability counted as 10 trials per row (--prior-weight); clothsep learn added 75 samples
      (the provenance lists them)
  remove L:
    units: counts
    source: 'widened from twin.yaml (sha256 7c87f3ded1a4ac09) by planning.widen: rows 0..3 are its rows,
      rows 4..>5 its >3 row, >3 read as all'
    trials: 147
    table:
    - [10, 0, 0, 0, 0, 0, 0]
    - [0, 42, 0, 0, 0, 0, 0]
    - [0, 19, 6, 0, 0, 0, 0]
    - [0, 7, 18, 0, 0, 0, 0]
    - [0, 2, 7, 0, 1, 0, 0]
    - [0, 6, 17, 0, 0, 2, 0]
    - [0, 2, 7, 0, 0, 0, 1]
    notes: probability counted as 10 trials per row (--prior-weight); clothsep learn added 78 samples
      (the provenance lists them)
  remove R:
    units: counts
    source: 'widened from twin.yaml (sha256 7c87f3ded1a4ac09) by planning.widen: rows 0..3 are its rows,
      rows 4..>5 its >3 row, >3 read as all'
    trials: 133
    table:
    - [10, 0, 0, 0, 0, 0, 0]
    - [0, 30, 0, 0, 0, 0, 0]
    - [0, 12, 11, 0, 0, 0, 0]
    - [0, 2, 23, 0, 0, 0, 0]
    - [0, 3, 21, 0, 1, 0, 0]
    - [0, 2, 7, 0, 0, 1, 0]
    - [0, 2, 7, 0, 0, 0, 1]
    notes: probability counted as 10 trials per row (--prior-weight); clothsep learn added 64 samples
      (the provenance lists them)
observe:
  left:
    units: counts
    source: 'widened from twin.yaml (sha256 7c87f3ded1a4ac09) by planning.widen: rows 0..3 are its rows,
      rows 4..>5 its >3 row, >3 read as all'
    trials: 1774
    table:
    - [814, 2, 0, 0, 0, 0, 0]
    - [0, 219, 0, 0, 0, 0, 0]
    - [0, 92, 114, 4, 3, 0, 0]
    - [0, 49, 75, 85, 13, 3, 0]
    - [0, 2, 16, 33, 26, 1, 0]
    - [0, 27, 36, 57, 61, 33, 0]
    - [0, 1, 2, 2, 0, 0, 4]
    notes: probability counted as 10 trials per row (--prior-weight); clothsep learn added 1708 samples
      (the provenance lists them)
  right:
    units: counts
    source: 'widened from twin.yaml (sha256 7c87f3ded1a4ac09) by planning.widen: rows 0..3 are its rows,
      rows 4..>5 its >3 row, >3 read as all'
    trials: 1774
    table:
    - [803, 4, 0, 0, 0, 0, 0]
    - [0, 207, 2, 0, 0, 0, 0]
    - [0, 93, 113, 12, 2, 0, 0]
    - [0, 37, 74, 102, 7, 2, 0]
    - [0, 20, 62, 79, 86, 2, 0]
    - [0, 1, 3, 22, 21, 11, 0]
    - [0, 1, 2, 2, 0, 0, 4]
    notes: probability counted as 10 trials per row (--prior-weight); clothsep learn added 1708 samples
      (the provenance lists them)
