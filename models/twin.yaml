# Grasp and observation tables measured in the twin by `clothsep calibrate`
# (behaviors/calibration.py): per trial a fresh pile on the right area, one
# frame through the real perception, one grasp of the trial's kind, a lift;
# garments taken = garments the hand carries at the end of the lift (ground
# truth).  A failed or refused grasp takes 0.  Modelling choices:
# - a grasp kind's table, measured from the right, is used for both directions;
# - the observation table is shared by both areas: row 0 from the empty left
#   area, rows 1..>3 from the right;
# - >3 rows alternate 4 and 5 garments; piles of 2 or more alternate partial
#   and total occlusion.
# Counts (units: counts) are smoothed by the planning package (alpha below).
format: clothsep-statistics/1
name: twin-seed1
provenance: 'Measured in the twin (clothsep 0.1.0): 406 trials used, 34 discarded, 10 per cell, seed 1,
  garments from paper-5-partial.yaml; actions and settings from paper.yaml.'
discount: 0.95
rewards:
  remove_several: -100.0
  remove_one: 1.0
  remove_last: 5.0
  otherwise: -1.0
initial_belief:
  left: [1.0, 0.0, 0.0, 0.0, 0.0]
  right: [0.0, 0.25, 0.25, 0.25, 0.25]
more_than_three:
  4: 0.5
  5: 0.5
actions: paper
smoothing:
  alpha: 1.0
observe:
  left: &id001
    units: counts
    source: 'twin calibration: row 0 seen on the empty left area, rows 1..>3 on the right'
    trials: 812
    table:
    - [375, 31, 0, 0, 0]
    - [0, 110, 0, 0, 0]
    - [0, 20, 64, 0, 0]
    - [0, 33, 31, 39, 0]
    - [0, 29, 30, 41, 9]
  right: *id001
grasp:
  move R->L highest deep/config-1:
    units: counts
    source: 'twin calibration: grasp kind ''highest deep/config-1'', measured from the right'
    trials: 37
    table:
    - [0, 0, 0, 0, 0]
    - [0, 10, 0, 0, 0]
    - [0, 0, 7, 0, 0]
    - [0, 0, 0, 10, 0]
    - [0, 0, 0, 0, 10]
  move R->L highest deep/config-2:
    units: counts
    source: 'twin calibration: grasp kind ''highest deep/config-2'', measured from the right'
    trials: 39
    table:
    - [0, 0, 0, 0, 0]
    - [1, 9, 0, 0, 0]
    - [0, 0, 9, 0, 0]
    - [0, 0, 0, 10, 0]
    - [0, 0, 0, 0, 10]
  move R->L highest deep/config-4:
    units: counts
    source: 'twin calibration: grasp kind ''highest deep/config-4'', measured from the right'
    trials: 37
    table:
    - [0, 0, 0, 0, 0]
    - [0, 10, 0, 0, 0]
    - [0, 0, 9, 0, 0]
    - [0, 0, 0, 8, 0]
    - [0, 0, 0, 0, 10]
  move R->L highest shallow/config-1:
    units: counts
    source: 'twin calibration: grasp kind ''highest shallow/config-1'', measured from the right'
    trials: 36
    table:
    - [0, 0, 0, 0, 0]
    - [0, 10, 0, 0, 0]
    - [0, 5, 2, 0, 0]
    - [0, 7, 2, 0, 0]
    - [0, 8, 2, 0, 0]
  move R->L highest shallow/config-3:
    units: counts
    source: 'twin calibration: grasp kind ''highest shallow/config-3'', measured from the right'
    trials: 36
    table:
    - [0, 0, 0, 0, 0]
    - [0, 10, 0, 0, 0]
    - [0, 5, 1, 0, 0]
    - [0, 5, 4, 1, 0]
    - [0, 9, 1, 0, 0]
  move R->L wrinkle deep/config-1:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle deep/config-1'', measured from the right'
    trials: 35
    table:
    - [0, 0, 0, 0, 0]
    - [0, 10, 0, 0, 0]
    - [0, 0, 7, 0, 0]
    - [0, 0, 1, 7, 0]
    - [0, 0, 0, 1, 9]
  move R->L wrinkle deep/config-2:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle deep/config-2'', measured from the right'
    trials: 38
    table:
    - [0, 0, 0, 0, 0]
    - [0, 10, 0, 0, 0]
    - [0, 0, 9, 0, 0]
    - [0, 0, 0, 9, 0]
    - [0, 0, 0, 0, 10]
  move R->L wrinkle deep/config-4:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle deep/config-4'', measured from the right'
    trials: 37
    table:
    - [0, 0, 0, 0, 0]
    - [0, 10, 0, 0, 0]
    - [0, 0, 9, 0, 0]
    - [0, 0, 0, 9, 0]
    - [0, 0, 0, 0, 9]
  move R->L wrinkle shallow/config-1:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle shallow/config-1'', measured from the right'
    trials: 37
    table:
    - [0, 0, 0, 0, 0]
    - [0, 10, 0, 0, 0]
    - [0, 5, 2, 0, 0]
    - [0, 3, 4, 3, 0]
    - [0, 3, 1, 4, 2]
  move R->L wrinkle shallow/config-3:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle shallow/config-3'', measured from the right'
    trials: 38
    table:
    - [0, 0, 0, 0, 0]
    - [0, 10, 0, 0, 0]
    - [0, 1, 7, 0, 0]
    - [0, 2, 4, 4, 0]
    - [0, 3, 5, 0, 2]
  move L->R highest deep/config-1:
    units: counts
    source: 'twin calibration: grasp kind ''highest deep/config-1'', measured from the right'
    trials: 37
    table:
    - [0, 0, 0, 0, 0]
    - [0, 10, 0, 0, 0]
    - [0, 0, 7, 0, 0]
    - [0, 0, 0, 10, 0]
    - [0, 0, 0, 0, 10]
  move L->R highest deep/config-2:
    units: counts
    source: 'twin calibration: grasp kind ''highest deep/config-2'', measured from the right'
    trials: 39
    table:
    - [0, 0, 0, 0, 0]
    - [1, 9, 0, 0, 0]
    - [0, 0, 9, 0, 0]
    - [0, 0, 0, 10, 0]
    - [0, 0, 0, 0, 10]
  move L->R highest deep/config-4:
    units: counts
    source: 'twin calibration: grasp kind ''highest deep/config-4'', measured from the right'
    trials: 37
    table:
    - [0, 0, 0, 0, 0]
    - [0, 10, 0, 0, 0]
    - [0, 0, 9, 0, 0]
    - [0, 0, 0, 8, 0]
    - [0, 0, 0, 0, 10]
  move L->R highest shallow/config-1:
    units: counts
    source: 'twin calibration: grasp kind ''highest shallow/config-1'', measured from the right'
    trials: 36
    table:
    - [0, 0, 0, 0, 0]
    - [0, 10, 0, 0, 0]
    - [0, 5, 2, 0, 0]
    - [0, 7, 2, 0, 0]
    - [0, 8, 2, 0, 0]
  move L->R highest shallow/config-3:
    units: counts
    source: 'twin calibration: grasp kind ''highest shallow/config-3'', measured from the right'
    trials: 36
    table:
    - [0, 0, 0, 0, 0]
    - [0, 10, 0, 0, 0]
    - [0, 5, 1, 0, 0]
    - [0, 5, 4, 1, 0]
    - [0, 9, 1, 0, 0]
  move L->R wrinkle deep/config-1:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle deep/config-1'', measured from the right'
    trials: 35
    table:
    - [0, 0, 0, 0, 0]
    - [0, 10, 0, 0, 0]
    - [0, 0, 7, 0, 0]
    - [0, 0, 1, 7, 0]
    - [0, 0, 0, 1, 9]
  move L->R wrinkle deep/config-2:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle deep/config-2'', measured from the right'
    trials: 38
    table:
    - [0, 0, 0, 0, 0]
    - [0, 10, 0, 0, 0]
    - [0, 0, 9, 0, 0]
    - [0, 0, 0, 9, 0]
    - [0, 0, 0, 0, 10]
  move L->R wrinkle deep/config-4:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle deep/config-4'', measured from the right'
    trials: 37
    table:
    - [0, 0, 0, 0, 0]
    - [0, 10, 0, 0, 0]
    - [0, 0, 9, 0, 0]
    - [0, 0, 0, 9, 0]
    - [0, 0, 0, 0, 9]
  move L->R wrinkle shallow/config-1:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle shallow/config-1'', measured from the right'
    trials: 37
    table:
    - [0, 0, 0, 0, 0]
    - [0, 10, 0, 0, 0]
    - [0, 5, 2, 0, 0]
    - [0, 3, 4, 3, 0]
    - [0, 3, 1, 4, 2]
  move L->R wrinkle shallow/config-3:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle shallow/config-3'', measured from the right'
    trials: 38
    table:
    - [0, 0, 0, 0, 0]
    - [0, 10, 0, 0, 0]
    - [0, 1, 7, 0, 0]
    - [0, 2, 4, 4, 0]
    - [0, 3, 5, 0, 2]
  remove L:
    units: counts
    source: 'twin calibration: grasp kind ''remove'', measured from the right'
    trials: 36
    table:
    - [0, 0, 0, 0, 0]
    - [0, 10, 0, 0, 0]
    - [0, 6, 0, 0, 0]
    - [1, 9, 0, 0, 0]
    - [0, 9, 1, 0, 0]
  remove R:
    units: counts
    source: 'twin calibration: grasp kind ''remove'', measured from the right'
    trials: 36
    table:
    - [0, 0, 0, 0, 0]
    - [0, 10, 0, 0, 0]
    - [0, 6, 0, 0, 0]
    - [1, 9, 0, 0, 0]
    - [0, 9, 1, 0, 0]
