# Learned by `clothsep learn` (behaviors/lab/learner.py): the base statistics
# file's counts plus the grasp outcomes and observations that episode and
# calibration logs attest (ground truth), a Dirichlet posterior per table row
# (counts + the base's counts, smoothed with alpha below).  Grasp tables per
# action (so per direction), observation tables per area.  The logs (by
# sha256) and the counts added are in the provenance; samples whose truth
# could not be attributed were set apart, not counted.
format: clothsep-statistics/1
count_cap: 8
name: twin-seed5-widened-k8
provenance: |-
  twin-seed5 (twin.yaml, sha256 5ce1c5c6f96e4b9f4b097d8515ca955cfd161b92192433332a7428c193773924), count cap 3, widened to 8 (planning.widen): an assumption for piles past 3, not a measurement. Its provenance: Measured in the twin (clothsep 0.1.0): 1319 trials used, 1 discarded, 30 per cell, seed 5, garments from paper-5-partial.yaml; actions and settings from paper.yaml.
  Learned by clothsep learn (clothsep 0.1.0) on twin-widened-k8.yaml (sha256 509c15632e9ea711e2e43e0d5c1b007a68706bec5e5fb19b48ca8683e326f056) from 12 logs (10 episode, 2 calibration): 1437 grasp samples and 2944 observation samples added, 36 grasp and 2 observation samples set apart.
  - log sha256 3fe2c87266689f9e9bfeb4461da0c4c8a579715feda1b7428e21406f636ea80c results/calibration/calibration-seed5.jsonl (calibration): grasp +1301, observe +2638, set apart 19 grasp / 2 observation
  - log sha256 55f4d305be62b0490dca541bfa52c01ca621a3b6555edc4f5150eddd11bc7287 results/calibration/calibration-k8-seed8.jsonl (calibration): grasp +14, observe +46, set apart 9 grasp / 0 observation
  - log sha256 cfbd5cca6f71ca7a5b2de08894c00f5ba8a85d93d1df7e7c3d2590ea66683b1d twin-8-partial-seed1001.jsonl (episode): grasp +14, observe +30, set apart 1 grasp / 0 observation
  - log sha256 f1f4e25a46a13cd73e5f910d34c0bc30a00c6a731ee6ee26829800b349357db5 twin-8-partial-seed1002.jsonl (episode): grasp +13, observe +28, set apart 1 grasp / 0 observation
  - log sha256 46974a21a03d7f2515bbf1cd63d2d14e7d327fbb2f327840d961a1a9bc7737c1 twin-8-partial-seed1003.jsonl (episode): grasp +15, observe +32, set apart 1 grasp / 0 observation
  - log sha256 22a2bfc6ce4be5726b737ad98e79234514128ade2bdf4460ceac3140ced083a7 twin-8-partial-seed1004.jsonl (episode): grasp +20, observe +42, set apart 1 grasp / 0 observation
  - log sha256 91371a05493d6981680705d46b816bd0606a331e9fba63f9a72c1b03958a281f twin-8-partial-seed1005.jsonl (episode): grasp +4, observe +8, set apart 0 grasp / 0 observation
  - log sha256 9099e88f364e9a1e06711e5f350eeef8969d9254b7991c85461b4368336ac8cd twin-8-partial-seed1006.jsonl (episode): grasp +15, observe +32, set apart 1 grasp / 0 observation
  - log sha256 0af5bfa76757ed028295bae12cafbc24fb0cfa957a11dc154b96a3af416b21e3 twin-8-partial-seed1007.jsonl (episode): grasp +15, observe +32, set apart 1 grasp / 0 observation
  - log sha256 e933bcd71dd67a66655acecd956081c8fe7b02cb349cd2b3d35e9a9a4af513bd twin-8-partial-seed1008.jsonl (episode): grasp +15, observe +32, set apart 1 grasp / 0 observation
  - log sha256 2b78dee3254d4be9a41f56d0bf34e3ea36abba8482084491b0b89ae7ebfb9637 twin-8-partial-seed1009.jsonl (episode): grasp +5, observe +12, set apart 1 grasp / 0 observation
  - log sha256 985ecb91e229f3f4e020ef60d6e5a48fe352d558764593425d519e4381a3ca44 twin-8-partial-seed1010.jsonl (episode): grasp +6, observe +12, set apart 0 grasp / 0 observation
  - added grasp[move L->R highest deep/config-1]: [[0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [3, 12, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 15, 0, 0, 0, 0, 0, 0, 0], [0, 0, 1, 14, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 12, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 3, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 3, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0]]
  - added grasp[move L->R highest deep/config-2]: [[0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 15, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 15, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 15, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 1, 13, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0]]
  - added grasp[move L->R highest deep/config-4]: [[0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 15, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 15, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 15, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 15, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0]]
  - added grasp[move L->R highest shallow/config-1]: [[0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 15, 0, 0, 0, 0, 0, 0, 0, 0], [0, 14, 1, 0, 0, 0, 0, 0, 0, 0], [0, 14, 1, 0, 0, 0, 0, 0, 0, 0], [1, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 13, 1, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0]]
  - added grasp[move L->R highest shallow/config-3]: [[0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 15, 0, 0, 0, 0, 0, 0, 0, 0], [0, 17, 3, 0, 0, 0, 0, 0, 0, 0], [0, 14, 0, 0, 0, 0, 0, 0, 0, 0], [0, 2, 0, 0, 0, 0, 0, 0, 0, 0], [0, 15, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0]]
  - added grasp[move L->R wrinkle deep/config-1]: [[0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 15, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 15, 0, 0, 0, 0, 0, 0, 0], [0, 0, 1, 13, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 2, 9, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0]]
  - added grasp[move L->R wrinkle deep/config-2]: [[0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 15, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 15, 0, 0, 0, 0, 0, 0, 0], [0, 0, 1, 14, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 1, 1, 1, 10, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0]]
  - added grasp[move L->R wrinkle deep/config-4]: [[0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 15, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 15, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 15, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 1, 0, 13, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0]]
  - added grasp[move L->R wrinkle shallow/config-1]: [[0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 15, 0, 0, 0, 0, 0, 0, 0, 0], [0, 14, 1, 0, 0, 0, 0, 0, 0, 0], [0, 13, 1, 1, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 12, 2, 1, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0]]
  - added grasp[move L->R wrinkle shallow/config-3]: [[0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 15, 0, 0, 0, 0, 0, 0, 0, 0], [0, 15, 0, 0, 0, 0, 0, 0, 0, 0], [0, 16, 1, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 11, 2, 1, 0, 1, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0]]
  - added grasp[move R->L highest deep/config-1]: [[0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 15, 0, 0, 0, 0, 0, 0, 0, 0], [0, 4, 11, 0, 0, 0, 0, 0, 0, 0], [0, 1, 0, 14, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 12, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 3, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 4, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 1, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0]]
  - added grasp[move R->L highest deep/config-2]: [[0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 15, 0, 0, 0, 0, 0, 0, 0, 0], [0, 2, 12, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 15, 0, 0, 0, 0, 0, 0], [0, 0, 0, 1, 14, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0]]
  - added grasp[move R->L highest deep/config-4]: [[0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 15, 0, 0, 0, 0, 0, 0, 0, 0], [0, 3, 12, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 15, 0, 0, 0, 0, 0, 0], [0, 0, 0, 1, 14, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0]]
  - added grasp[move R->L highest shallow/config-1]: [[0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 15, 0, 0, 0, 0, 0, 0, 0, 0], [0, 15, 0, 0, 0, 0, 0, 0, 0, 0], [0, 14, 0, 1, 0, 0, 0, 0, 0, 0], [0, 15, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0]]
  - added grasp[move R->L highest shallow/config-3]: [[0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 15, 0, 0, 0, 0, 0, 0, 0, 0], [0, 23, 2, 0, 0, 0, 0, 0, 0, 0], [0, 14, 1, 0, 0, 0, 0, 0, 0, 0], [0, 18, 0, 0, 0, 0, 0, 0, 0, 0], [0, 3, 1, 1, 0, 0, 0, 0, 0, 0], [0, 3, 2, 1, 0, 0, 0, 0, 0, 0], [0, 5, 3, 1, 1, 0, 0, 0, 0, 0], [0, 10, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0]]
  - added grasp[move R->L wrinkle deep/config-1]: [[0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 15, 0, 0, 0, 0, 0, 0, 0, 0], [0, 1, 14, 0, 0, 0, 0, 0, 0, 0], [0, 0, 1, 14, 0, 0, 0, 0, 0, 0], [0, 0, 1, 5, 9, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0]]
  - added grasp[move R->L wrinkle deep/config-2]: [[0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 15, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 15, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 15, 0, 0, 0, 0, 0, 0], [0, 0, 0, 1, 14, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0]]
  - added grasp[move R->L wrinkle deep/config-4]: [[0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 15, 0, 0, 0, 0, 0, 0, 0, 0], [0, 1, 14, 0, 0, 0, 0, 0, 0, 0], [0, 0, 1, 14, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 15, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0]]
  - added grasp[move R->L wrinkle shallow/config-1]: [[0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 15, 0, 0, 0, 0, 0, 0, 0, 0], [0, 14, 1, 0, 0, 0, 0, 0, 0, 0], [0, 13, 1, 0, 0, 0, 0, 0, 0, 0], [0, 13, 2, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0]]
  - added grasp[move R->L wrinkle shallow/config-3]: [[0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 15, 0, 0, 0, 0, 0, 0, 0, 0], [0, 14, 1, 0, 0, 0, 0, 0, 0, 0], [0, 20, 0, 0, 0, 0, 0, 0, 0, 0], [0, 15, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0]]
  - added grasp[remove L]: [[0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [1, 55, 0, 0, 0, 0, 0, 0, 0, 0], [0, 19, 3, 0, 0, 0, 0, 0, 0, 0], [0, 16, 0, 0, 0, 0, 0, 0, 0, 0], [0, 2, 0, 0, 0, 0, 0, 0, 0, 0], [0, 14, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0]]
  - added grasp[remove R]: [[0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 28, 0, 0, 0, 0, 0, 0, 0, 0], [0, 15, 0, 0, 0, 0, 0, 0, 0, 0], [0, 15, 0, 0, 0, 0, 0, 0, 0, 0], [0, 15, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0]]
  - added observe[left]: [[732, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 207, 0, 0, 0, 0, 0, 0, 0, 0], [0, 77, 99, 3, 0, 0, 0, 0, 0, 0], [0, 28, 53, 91, 1, 0, 0, 0, 0, 0], [0, 0, 0, 0, 6, 1, 0, 0, 0, 0], [0, 12, 38, 26, 18, 68, 1, 0, 0, 0], [0, 0, 0, 2, 0, 1, 2, 0, 0, 0], [0, 0, 0, 0, 1, 1, 0, 3, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 1, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0]]
  - added observe[right]: [[685, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 185, 0, 0, 0, 0, 0, 0, 0, 0], [0, 77, 105, 0, 0, 0, 0, 0, 0, 0], [0, 31, 48, 101, 0, 0, 0, 0, 0, 0], [0, 23, 35, 26, 88, 2, 0, 0, 0, 0], [0, 0, 0, 0, 0, 8, 5, 0, 0, 0], [0, 2, 0, 0, 0, 0, 9, 3, 2, 0], [0, 0, 2, 0, 0, 0, 0, 20, 2, 1], [0, 0, 0, 0, 1, 0, 0, 1, 10, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0]]
discount: 0.95
rewards:
  remove_several: -100.0
  remove_one: 1.0
  remove_last: 5.0
  otherwise: -1.0
more_than_cap:
  9: 0.5
  10: 0.5
smoothing:
  alpha: 1.0
actions: paper
grasp:
  move R->L highest deep/config-1:
    units: counts
    source: 'widened from twin.yaml (sha256 5ce1c5c6f96e4b9f) by planning.widen: rows 0..3 are its rows,
      rows 4..>8 its >3 row, >3 read as all'
    trials: 108
    table:
    - [5, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    - [1, 19, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 5, 15, 0, 0, 0, 0, 0, 0, 0]
    - [0, 1, 0, 18, 0, 0, 0, 0, 0, 0]
    - [0, 0, 0, 0, 16, 0, 0, 0, 0, 0]
    - [0, 0, 0, 0, 0, 4, 0, 0, 0, 0]
    - [0, 0, 0, 0, 0, 0, 7, 0, 0, 0]
    - [0, 0, 0, 0, 0, 0, 0, 8, 0, 0]
    - [0, 0, 0, 0, 0, 0, 0, 0, 5, 0]
    - [0, 0, 0, 0, 0, 0, 0, 0, 0, 4]
    notes: probability counted as 5 trials per row (--prior-weight); clothsep learn added 65 samples (the
      provenance lists them)
  move R->L highest deep/config-2:
    units: counts
    source: 'widened from twin.yaml (sha256 5ce1c5c6f96e4b9f) by planning.widen: rows 0..3 are its rows,
      rows 4..>8 its >3 row, >3 read as all'
    trials: 102
    table:
    - [5, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 20, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 2, 16, 0, 0, 0, 0, 0, 0, 0]
    - [0, 0, 0, 20, 0, 0, 0, 0, 0, 0]
    - [0, 0, 0, 1, 18, 0, 0, 0, 0, 0]
    - [0, 0, 0, 0, 0, 4, 0, 0, 0, 0]
    - [0, 0, 0, 0, 0, 0, 4, 0, 0, 0]
    - [0, 0, 0, 0, 0, 0, 0, 4, 0, 0]
    - [0, 0, 0, 0, 0, 0, 0, 0, 4, 0]
    - [0, 0, 0, 0, 0, 0, 0, 0, 0, 4]
    notes: probability counted as 5 trials per row (--prior-weight); clothsep learn added 59 samples (the
      provenance lists them)
  move R->L highest deep/config-4:
    units: counts
    source: 'widened from twin.yaml (sha256 5ce1c5c6f96e4b9f) by planning.widen: rows 0..3 are its rows,
      rows 4..>8 its >3 row, >3 read as all'
    trials: 104
    table:
    - [5, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 20, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 4, 16, 0, 0, 0, 0, 0, 0, 0]
    - [0, 0, 0, 20, 0, 0, 0, 0, 0, 0]
    - [0, 0, 0, 1, 18, 0, 0, 0, 0, 0]
    - [0, 0, 0, 0, 0, 4, 0, 0, 0, 0]
    - [0, 0, 0, 0, 0, 0, 4, 0, 0, 0]
    - [0, 0, 0, 0, 0, 0, 0, 4, 0, 0]
    - [0, 0, 0, 0, 0, 0, 0, 0, 4, 0]
    - [0, 0, 0, 0, 0, 0, 0, 0, 0, 4]
    notes: probability counted as 5 trials per row (--prior-weight); clothsep learn added 60 samples (the
      provenance lists them)
  move R->L highest shallow/config-1:
    units: counts
    source: 'widened from twin.yaml (sha256 5ce1c5c6f96e4b9f) by planning.widen: rows 0..3 are its rows,
      rows 4..>8 its >3 row, >3 read as all'
    trials: 103
    table:
    - [5, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 20, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 20, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 18, 0, 1, 0, 0, 0, 0, 0, 0]
    - [0, 19, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 4, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 4, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 4, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 4, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 4, 0, 0, 0, 0, 0, 0, 0, 0]
    notes: probability counted as 5 trials per row (--prior-weight); clothsep learn added 60 samples (the
      provenance lists them)
  move R->L highest shallow/config-3:
    units: counts
    source: 'widened from twin.yaml (sha256 5ce1c5c6f96e4b9f) by planning.widen: rows 0..3 are its rows,
      rows 4..>8 its >3 row, >3 read as all'
    trials: 147
    table:
    - [5, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 20, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 28, 2, 0, 0, 0, 0, 0, 0, 0]
    - [0, 18, 1, 0, 0, 0, 0, 0, 0, 0]
    - [0, 22, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 7, 1, 1, 0, 0, 0, 0, 0, 0]
    - [0, 7, 2, 1, 0, 0, 0, 0, 0, 0]
    - [0, 9, 3, 1, 1, 0, 0, 0, 0, 0]
    - [0, 14, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 4, 0, 0, 0, 0, 0, 0, 0, 0]
    notes: probability counted as 5 trials per row (--prior-weight); clothsep learn added 104 samples
      (the provenance lists them)
  move R->L wrinkle deep/config-1:
    units: counts
    source: 'widened from twin.yaml (sha256 5ce1c5c6f96e4b9f) by planning.widen: rows 0..3 are its rows,
      rows 4..>8 its >3 row, >3 read as all'
    trials: 109
    table:
    - [5, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 20, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 1, 19, 0, 0, 0, 0, 0, 0, 0]
    - [0, 0, 1, 18, 0, 0, 0, 0, 0, 0]
    - [0, 0, 1, 6, 13, 0, 0, 0, 0, 0]
    - [0, 0, 0, 1, 0, 4, 0, 0, 0, 0]
    - [0, 0, 0, 1, 0, 0, 4, 0, 0, 0]
    - [0, 0, 0, 1, 0, 0, 0, 4, 0, 0]
    - [0, 0, 0, 1, 0, 0, 0, 0, 4, 0]
    - [0, 0, 0, 1, 0, 0, 0, 0, 0, 4]
    notes: probability counted as 5 trials per row (--prior-weight); clothsep learn added 60 samples (the
      provenance lists them)
  move R->L wrinkle deep/config-2:
    units: counts
    source: 'widened from twin.yaml (sha256 5ce1c5c6f96e4b9f) by planning.widen: rows 0..3 are its rows,
      rows 4..>8 its >3 row, >3 read as all'
    trials: 103
    table:
    - [5, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 20, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 0, 20, 0, 0, 0, 0, 0, 0, 0]
    - [0, 0, 0, 19, 0, 0, 0, 0, 0, 0]
    - [0, 0, 0, 1, 18, 0, 0, 0, 0, 0]
    - [0, 0, 0, 0, 0, 4, 0, 0, 0, 0]
    - [0, 0, 0, 0, 0, 0, 4, 0, 0, 0]
    - [0, 0, 0, 0, 0, 0, 0, 4, 0, 0]
    - [0, 0, 0, 0, 0, 0, 0, 0, 4, 0]
    - [0, 0, 0, 0, 0, 0, 0, 0, 0, 4]
    notes: probability counted as 5 trials per row (--prior-weight); clothsep learn added 60 samples (the
      provenance lists them)
  move R->L wrinkle deep/config-4:
    units: counts
    source: 'widened from twin.yaml (sha256 5ce1c5c6f96e4b9f) by planning.widen: rows 0..3 are its rows,
      rows 4..>8 its >3 row, >3 read as all'
    trials: 103
    table:
    - [5, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 20, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 1, 19, 0, 0, 0, 0, 0, 0, 0]
    - [0, 0, 1, 18, 0, 0, 0, 0, 0, 0]
    - [0, 0, 0, 0, 19, 0, 0, 0, 0, 0]
    - [0, 0, 0, 0, 0, 4, 0, 0, 0, 0]
    - [0, 0, 0, 0, 0, 0, 4, 0, 0, 0]
    - [0, 0, 0, 0, 0, 0, 0, 4, 0, 0]
    - [0, 0, 0, 0, 0, 0, 0, 0, 4, 0]
    - [0, 0, 0, 0, 0, 0, 0, 0, 0, 4]
    notes: probability counted as 5 trials per row (--prior-weight); clothsep learn added 60 samples (the
      provenance lists them)
  move R->L wrinkle shallow/config-1:
    units: counts
    source: 'widened from twin.yaml (sha256 5ce1c5c6f96e4b9f) by planning.widen: rows 0..3 are its rows,
      rows 4..>8 its >3 row, >3 read as all'
    trials: 108
    table:
    - [5, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 20, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 18, 1, 0, 0, 0, 0, 0, 0, 0]
    - [0, 17, 2, 0, 0, 0, 0, 0, 0, 0]
    - [0, 17, 3, 0, 0, 0, 0, 0, 0, 0]
    - [0, 4, 1, 0, 0, 0, 0, 0, 0, 0]
    - [0, 4, 1, 0, 0, 0, 0, 0, 0, 0]
    - [0, 4, 1, 0, 0, 0, 0, 0, 0, 0]
    - [0, 4, 1, 0, 0, 0, 0, 0, 0, 0]
    - [0, 4, 1, 0, 0, 0, 0, 0, 0, 0]
    notes: probability counted as 5 trials per row (--prior-weight); clothsep learn added 59 samples (the
      provenance lists them)
  move R->L wrinkle shallow/config-3:
    units: counts
    source: 'widened from twin.yaml (sha256 5ce1c5c6f96e4b9f) by planning.widen: rows 0..3 are its rows,
      rows 4..>8 its >3 row, >3 read as all'
    trials: 108
    table:
    - [5, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 20, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 19, 1, 0, 0, 0, 0, 0, 0, 0]
    - [0, 24, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 19, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 4, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 4, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 4, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 4, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 4, 0, 0, 0, 0, 0, 0, 0, 0]
    notes: probability counted as 5 trials per row (--prior-weight); clothsep learn added 65 samples (the
      provenance lists them)
  move L->R highest deep/config-1:
    units: counts
    source: 'widened from twin.yaml (sha256 5ce1c5c6f96e4b9f) by planning.widen: rows 0..3 are its rows,
      rows 4..>8 its >3 row, >3 read as all'
    trials: 106
    table:
    - [5, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    - [4, 16, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 1, 19, 0, 0, 0, 0, 0, 0, 0]
    - [0, 0, 1, 18, 0, 0, 0, 0, 0, 0]
    - [0, 0, 0, 0, 4, 0, 0, 0, 0, 0]
    - [0, 0, 0, 0, 0, 16, 0, 0, 0, 0]
    - [0, 0, 0, 0, 0, 0, 7, 0, 0, 0]
    - [0, 0, 0, 0, 0, 0, 0, 7, 0, 0]
    - [0, 0, 0, 0, 0, 0, 0, 0, 4, 0]
    - [0, 0, 0, 0, 0, 0, 0, 0, 0, 4]
    notes: probability counted as 5 trials per row (--prior-weight); clothsep learn added 63 samples (the
      provenance lists them)
  move L->R highest deep/config-2:
    units: counts
    source: 'widened from twin.yaml (sha256 5ce1c5c6f96e4b9f) by planning.widen: rows 0..3 are its rows,
      rows 4..>8 its >3 row, >3 read as all'
    trials: 102
    table:
    - [5, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 20, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 0, 19, 0, 0, 0, 0, 0, 0, 0]
    - [0, 0, 0, 20, 0, 0, 0, 0, 0, 0]
    - [0, 0, 0, 0, 4, 0, 0, 0, 0, 0]
    - [0, 0, 0, 0, 1, 17, 0, 0, 0, 0]
    - [0, 0, 0, 0, 0, 0, 4, 0, 0, 0]
    - [0, 0, 0, 0, 0, 0, 0, 4, 0, 0]
    - [0, 0, 0, 0, 0, 0, 0, 0, 4, 0]
    - [0, 0, 0, 0, 0, 0, 0, 0, 0, 4]
    notes: probability counted as 5 trials per row (--prior-weight); clothsep learn added 59 samples (the
      provenance lists them)
  move L->R highest deep/config-4:
    units: counts
    source: 'widened from twin.yaml (sha256 5ce1c5c6f96e4b9f) by planning.widen: rows 0..3 are its rows,
      rows 4..>8 its >3 row, >3 read as all'
    trials: 104
    table:
    - [5, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 20, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 1, 19, 0, 0, 0, 0, 0, 0, 0]
    - [0, 0, 0, 20, 0, 0, 0, 0, 0, 0]
    - [0, 0, 0, 0, 4, 0, 0, 0, 0, 0]
    - [0, 0, 0, 0, 0, 19, 0, 0, 0, 0]
    - [0, 0, 0, 0, 0, 0, 4, 0, 0, 0]
    - [0, 0, 0, 0, 0, 0, 0, 4, 0, 0]
    - [0, 0, 0, 0, 0, 0, 0, 0, 4, 0]
    - [0, 0, 0, 0, 0, 0, 0, 0, 0, 4]
    notes: probability counted as 5 trials per row (--prior-weight); clothsep learn added 60 samples (the
      provenance lists them)
  move L->R highest shallow/config-1:
    units: counts
    source: 'widened from twin.yaml (sha256 5ce1c5c6f96e4b9f) by planning.widen: rows 0..3 are its rows,
      rows 4..>8 its >3 row, >3 read as all'
    trials: 103
    table:
    - [5, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 20, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 19, 1, 0, 0, 0, 0, 0, 0, 0]
    - [0, 18, 1, 0, 0, 0, 0, 0, 0, 0]
    - [1, 4, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 17, 1, 0, 0, 0, 0, 0, 0, 0]
    - [0, 4, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 4, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 4, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 4, 0, 0, 0, 0, 0, 0, 0, 0]
    notes: probability counted as 5 trials per row (--prior-weight); clothsep learn added 60 samples (the
      provenance lists them)
  move L->R highest shallow/config-3:
    units: counts
    source: 'widened from twin.yaml (sha256 5ce1c5c6f96e4b9f) by planning.widen: rows 0..3 are its rows,
      rows 4..>8 its >3 row, >3 read as all'
    trials: 109
    table:
    - [5, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 20, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 22, 3, 0, 0, 0, 0, 0, 0, 0]
    - [0, 18, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 6, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 19, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 4, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 4, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 4, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 4, 0, 0, 0, 0, 0, 0, 0, 0]
    notes: probability counted as 5 trials per row (--prior-weight); clothsep learn added 66 samples (the
      provenance lists them)
  move L->R wrinkle deep/config-1:
    units: counts
    source: 'widened from twin.yaml (sha256 5ce1c5c6f96e4b9f) by planning.widen: rows 0..3 are its rows,
      rows 4..>8 its >3 row, >3 read as all'
    trials: 104
    table:
    - [5, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 20, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 0, 20, 0, 0, 0, 0, 0, 0, 0]
    - [0, 0, 1, 17, 0, 0, 0, 0, 0, 0]
    - [0, 0, 0, 1, 4, 0, 0, 0, 0, 0]
    - [0, 0, 0, 1, 2, 13, 0, 0, 0, 0]
    - [0, 0, 0, 1, 0, 0, 4, 0, 0, 0]
    - [0, 0, 0, 1, 0, 0, 0, 4, 0, 0]
    - [0, 0, 0, 1, 0, 0, 0, 0, 4, 0]
    - [0, 0, 0, 1, 0, 0, 0, 0, 0, 4]
    notes: probability counted as 5 trials per row (--prior-weight); clothsep learn added 55 samples (the
      provenance lists them)
  move L->R wrinkle deep/config-2:
    units: counts
    source: 'widened from twin.yaml (sha256 5ce1c5c6f96e4b9f) by planning.widen: rows 0..3 are its rows,
      rows 4..>8 its >3 row, >3 read as all'
    trials: 101
    table:
    - [5, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 20, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 0, 20, 0, 0, 0, 0, 0, 0, 0]
    - [0, 0, 1, 18, 0, 0, 0, 0, 0, 0]
    - [0, 0, 0, 0, 4, 0, 0, 0, 0, 0]
    - [0, 0, 1, 1, 1, 14, 0, 0, 0, 0]
    - [0, 0, 0, 0, 0, 0, 4, 0, 0, 0]
    - [0, 0, 0, 0, 0, 0, 0, 4, 0, 0]
    - [0, 0, 0, 0, 0, 0, 0, 0, 4, 0]
    - [0, 0, 0, 0, 0, 0, 0, 0, 0, 4]
    notes: probability counted as 5 trials per row (--prior-weight); clothsep learn added 58 samples (the
      provenance lists them)
  move L->R wrinkle deep/config-4:
    units: counts
    source: 'widened from twin.yaml (sha256 5ce1c5c6f96e4b9f) by planning.widen: rows 0..3 are its rows,
      rows 4..>8 its >3 row, >3 read as all'
    trials: 102
    table:
    - [5, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 20, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 0, 20, 0, 0, 0, 0, 0, 0, 0]
    - [0, 0, 0, 19, 0, 0, 0, 0, 0, 0]
    - [0, 0, 0, 0, 4, 0, 0, 0, 0, 0]
    - [0, 0, 0, 1, 0, 17, 0, 0, 0, 0]
    - [0, 0, 0, 0, 0, 0, 4, 0, 0, 0]
    - [0, 0, 0, 0, 0, 0, 0, 4, 0, 0]
    - [0, 0, 0, 0, 0, 0, 0, 0, 4, 0]
    - [0, 0, 0, 0, 0, 0, 0, 0, 0, 4]
    notes: probability counted as 5 trials per row (--prior-weight); clothsep learn added 59 samples (the
      provenance lists them)
  move L->R wrinkle shallow/config-1:
    units: counts
    source: 'widened from twin.yaml (sha256 5ce1c5c6f96e4b9f) by planning.widen: rows 0..3 are its rows,
      rows 4..>8 its >3 row, >3 read as all'
    trials: 109
    table:
    - [5, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 20, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 18, 1, 0, 0, 0, 0, 0, 0, 0]
    - [0, 17, 2, 1, 0, 0, 0, 0, 0, 0]
    - [0, 4, 1, 0, 0, 0, 0, 0, 0, 0]
    - [0, 16, 3, 1, 0, 0, 0, 0, 0, 0]
    - [0, 4, 1, 0, 0, 0, 0, 0, 0, 0]
    - [0, 4, 1, 0, 0, 0, 0, 0, 0, 0]
    - [0, 4, 1, 0, 0, 0, 0, 0, 0, 0]
    - [0, 4, 1, 0, 0, 0, 0, 0, 0, 0]
    notes: probability counted as 5 trials per row (--prior-weight); clothsep learn added 60 samples (the
      provenance lists them)
  move L->R wrinkle shallow/config-3:
    units: counts
    source: 'widened from twin.yaml (sha256 5ce1c5c6f96e4b9f) by planning.widen: rows 0..3 are its rows,
      rows 4..>8 its >3 row, >3 read as all'
    trials: 105
    table:
    - [5, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 20, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 20, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 20, 1, 0, 0, 0, 0, 0, 0, 0]
    - [0, 4, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 15, 2, 1, 0, 1, 0, 0, 0, 0]
    - [0, 4, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 4, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 4, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 4, 0, 0, 0, 0, 0, 0, 0, 0]
    notes: probability counted as 5 trials per row (--prior-weight); clothsep learn added 62 samples (the
      provenance lists them)
  remove L:
    units: counts
    source: 'widened from twin.yaml (sha256 5ce1c5c6f96e4b9f) by planning.widen: rows 0..3 are its rows,
      rows 4..>8 its >3 row, >3 read as all'
    trials: 154
    table:
    - [5, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    - [1, 60, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 24, 3, 0, 0, 0, 0, 0, 0, 0]
    - [0, 21, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 6, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 18, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 4, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 4, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 4, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 4, 0, 0, 0, 0, 0, 0, 0, 0]
    notes: probability counted as 5 trials per row (--prior-weight); clothsep learn added 110 samples
      (the provenance lists them)
  remove R:
    units: counts
    source: 'widened from twin.yaml (sha256 5ce1c5c6f96e4b9f) by planning.widen: rows 0..3 are its rows,
      rows 4..>8 its >3 row, >3 read as all'
    trials: 117
    table:
    - [5, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 33, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 20, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 20, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 19, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 4, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 4, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 4, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 4, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 4, 0, 0, 0, 0, 0, 0, 0, 0]
    notes: probability counted as 5 trials per row (--prior-weight); clothsep learn added 73 samples (the
      provenance lists them)
observe:
  left:
    units: counts
    source: 'widened from twin.yaml (sha256 5ce1c5c6f96e4b9f) by planning.widen: rows 0..3 are its rows,
      rows 4..>8 its >3 row, >3 read as all'
    trials: 1529
    table:
    - [737, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 212, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 79, 102, 3, 0, 0, 0, 0, 0, 0]
    - [0, 29, 55, 94, 1, 0, 0, 0, 0, 0]
    - [0, 1, 1, 1, 9, 1, 0, 0, 0, 0]
    - [0, 13, 39, 27, 18, 71, 1, 0, 0, 0]
    - [0, 1, 1, 3, 0, 1, 5, 0, 0, 0]
    - [0, 1, 1, 1, 1, 1, 0, 6, 0, 0]
    - [0, 1, 1, 1, 0, 0, 0, 0, 4, 0]
    - [0, 1, 1, 1, 0, 0, 0, 0, 0, 3]
    notes: probability counted as 5 trials per row (--prior-weight); clothsep learn added 1472 samples
      (the provenance lists them)
  right:
    units: counts
    source: 'widened from twin.yaml (sha256 5ce1c5c6f96e4b9f) by planning.widen: rows 0..3 are its rows,
      rows 4..>8 its >3 row, >3 read as all'
    trials: 1529
    table:
    - [690, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 190, 0, 0, 0, 0, 0, 0, 0, 0]
    - [0, 79, 108, 0, 0, 0, 0, 0, 0, 0]
    - [0, 32, 50, 104, 0, 0, 0, 0, 0, 0]
    - [0, 24, 36, 27, 91, 2, 0, 0, 0, 0]
    - [0, 1, 1, 1, 0, 11, 5, 0, 0, 0]
    - [0, 3, 1, 1, 0, 0, 12, 3, 2, 0]
    - [0, 1, 3, 1, 0, 0, 0, 23, 2, 1]
    - [0, 1, 1, 1, 1, 0, 0, 1, 13, 0]
    - [0, 1, 1, 1, 0, 0, 0, 0, 0, 3]
    notes: probability counted as 5 trials per row (--prior-weight); clothsep learn added 1472 samples
      (the provenance lists them)
