# Grasp and observation tables measured in the twin by `clothsep calibrate`
# (behaviors/lab/calibration.py): per trial a pile, one frame through the real
# perception, one action of the trial's kind (grasp, lift, leave on the other
# area or in the basket, settle); garments taken = garments that left the
# grasped area (ground truth).  Half the trials
# grasp a fresh pile on the right area, half a pile the robot has made (carried
# to the left area by deep grasps first; its row is the garments the left area
# then holds).  A failed or refused grasp takes 0.  Modelling choices:
# - a grasp kind's table is used for both directions (the scene is
#   mirror-symmetric about the border between the areas);
# - the observation table is shared by both areas: every trial adds one sample
#   per area (garments there, ground truth, against garments seen there);
# - >3 rows alternate 4 and 5 garments; piles of 2 or more alternate partial
#   and total occlusion.
# - the observation table counts only the total-occlusion piles and
#   those of fewer than two garments.
# - the grasp tables count only the trials on handled piles.
# Counts (units: counts) are smoothed by the planning package (alpha below).
format: clothsep-statistics/1
name: twin-laundry-seed14-total-handled
provenance: 'Measured in the twin (clothsep 0.1.0): 657 trials used, 4 discarded, 30 per cell, seed 14,
  world laundry, frames counted by the project''s perception, the observation table from total-occlusion
  piles only, the grasp tables from handled piles only; actions and settings from paper.yaml.'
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
    source: 'twin calibration: one sample per area and trial (garments there against seen there)'
    trials: 1576
    table:
    - [788, 0, 0, 0, 0]
    - [0, 329, 1, 0, 0]
    - [0, 146, 4, 0, 0]
    - [0, 76, 77, 1, 0]
    - [0, 34, 70, 44, 6]
  right: *id001
grasp:
  move R->L highest deep/config-1:
    units: counts
    source: 'twin calibration: grasp kind ''highest deep/config-1'', fresh piles (right) and robot-made
      (left)'
    trials: 59
    table:
    - [0, 0, 0, 0, 0]
    - [0, 15, 0, 0, 0]
    - [0, 1, 13, 0, 0]
    - [0, 0, 0, 15, 0]
    - [0, 0, 0, 0, 15]
  move R->L highest deep/config-2:
    units: counts
    source: 'twin calibration: grasp kind ''highest deep/config-2'', fresh piles (right) and robot-made
      (left)'
    trials: 60
    table:
    - [0, 0, 0, 0, 0]
    - [0, 15, 0, 0, 0]
    - [0, 1, 15, 0, 0]
    - [0, 1, 0, 13, 0]
    - [0, 0, 0, 0, 15]
  move R->L highest deep/config-4:
    units: counts
    source: 'twin calibration: grasp kind ''highest deep/config-4'', fresh piles (right) and robot-made
      (left)'
    trials: 60
    table:
    - [0, 0, 0, 0, 0]
    - [0, 15, 0, 0, 0]
    - [0, 0, 15, 0, 0]
    - [0, 0, 0, 15, 0]
    - [0, 0, 0, 0, 15]
  move R->L highest shallow/config-1:
    units: counts
    source: 'twin calibration: grasp kind ''highest shallow/config-1'', fresh piles (right) and robot-made
      (left)'
    trials: 60
    table:
    - [0, 0, 0, 0, 0]
    - [12, 3, 0, 0, 0]
    - [12, 3, 0, 0, 0]
    - [10, 3, 2, 0, 0]
    - [7, 3, 5, 0, 0]
  move R->L highest shallow/config-3:
    units: counts
    source: 'twin calibration: grasp kind ''highest shallow/config-3'', fresh piles (right) and robot-made
      (left)'
    trials: 59
    table:
    - [0, 0, 0, 0, 0]
    - [9, 6, 0, 0, 0]
    - [11, 3, 0, 0, 0]
    - [12, 2, 1, 0, 0]
    - [9, 3, 3, 0, 0]
  move R->L wrinkle deep/config-1:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle deep/config-1'', fresh piles (right) and robot-made
      (left)'
    trials: 60
    table:
    - [0, 0, 0, 0, 0]
    - [0, 15, 0, 0, 0]
    - [1, 0, 14, 0, 0]
    - [0, 0, 4, 11, 0]
    - [0, 0, 0, 3, 12]
  move R->L wrinkle deep/config-2:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle deep/config-2'', fresh piles (right) and robot-made
      (left)'
    trials: 60
    table:
    - [0, 0, 0, 0, 0]
    - [0, 15, 0, 0, 0]
    - [0, 0, 15, 0, 0]
    - [0, 0, 1, 14, 0]
    - [0, 0, 0, 2, 13]
  move R->L wrinkle deep/config-4:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle deep/config-4'', fresh piles (right) and robot-made
      (left)'
    trials: 59
    table:
    - [0, 0, 0, 0, 0]
    - [0, 15, 0, 0, 0]
    - [0, 0, 14, 0, 0]
    - [0, 0, 0, 15, 0]
    - [0, 0, 0, 1, 14]
  move R->L wrinkle shallow/config-1:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle shallow/config-1'', fresh piles (right) and robot-made
      (left)'
    trials: 60
    table:
    - [0, 0, 0, 0, 0]
    - [9, 6, 0, 0, 0]
    - [11, 2, 2, 0, 0]
    - [10, 2, 0, 3, 0]
    - [10, 2, 2, 1, 0]
  move R->L wrinkle shallow/config-3:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle shallow/config-3'', fresh piles (right) and robot-made
      (left)'
    trials: 60
    table:
    - [0, 0, 0, 0, 0]
    - [8, 7, 0, 0, 0]
    - [12, 3, 0, 0, 0]
    - [10, 2, 2, 1, 0]
    - [9, 1, 1, 1, 3]
  move L->R highest deep/config-1:
    units: counts
    source: 'twin calibration: grasp kind ''highest deep/config-1'', fresh piles (right) and robot-made
      (left)'
    trials: 59
    table:
    - [0, 0, 0, 0, 0]
    - [0, 15, 0, 0, 0]
    - [0, 1, 13, 0, 0]
    - [0, 0, 0, 15, 0]
    - [0, 0, 0, 0, 15]
  move L->R highest deep/config-2:
    units: counts
    source: 'twin calibration: grasp kind ''highest deep/config-2'', fresh piles (right) and robot-made
      (left)'
    trials: 60
    table:
    - [0, 0, 0, 0, 0]
    - [0, 15, 0, 0, 0]
    - [0, 1, 15, 0, 0]
    - [0, 1, 0, 13, 0]
    - [0, 0, 0, 0, 15]
  move L->R highest deep/config-4:
    units: counts
    source: 'twin calibration: grasp kind ''highest deep/config-4'', fresh piles (right) and robot-made
      (left)'
    trials: 60
    table:
    - [0, 0, 0, 0, 0]
    - [0, 15, 0, 0, 0]
    - [0, 0, 15, 0, 0]
    - [0, 0, 0, 15, 0]
    - [0, 0, 0, 0, 15]
  move L->R highest shallow/config-1:
    units: counts
    source: 'twin calibration: grasp kind ''highest shallow/config-1'', fresh piles (right) and robot-made
      (left)'
    trials: 60
    table:
    - [0, 0, 0, 0, 0]
    - [12, 3, 0, 0, 0]
    - [12, 3, 0, 0, 0]
    - [10, 3, 2, 0, 0]
    - [7, 3, 5, 0, 0]
  move L->R highest shallow/config-3:
    units: counts
    source: 'twin calibration: grasp kind ''highest shallow/config-3'', fresh piles (right) and robot-made
      (left)'
    trials: 59
    table:
    - [0, 0, 0, 0, 0]
    - [9, 6, 0, 0, 0]
    - [11, 3, 0, 0, 0]
    - [12, 2, 1, 0, 0]
    - [9, 3, 3, 0, 0]
  move L->R wrinkle deep/config-1:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle deep/config-1'', fresh piles (right) and robot-made
      (left)'
    trials: 60
    table:
    - [0, 0, 0, 0, 0]
    - [0, 15, 0, 0, 0]
    - [1, 0, 14, 0, 0]
    - [0, 0, 4, 11, 0]
    - [0, 0, 0, 3, 12]
  move L->R wrinkle deep/config-2:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle deep/config-2'', fresh piles (right) and robot-made
      (left)'
    trials: 60
    table:
    - [0, 0, 0, 0, 0]
    - [0, 15, 0, 0, 0]
    - [0, 0, 15, 0, 0]
    - [0, 0, 1, 14, 0]
    - [0, 0, 0, 2, 13]
  move L->R wrinkle deep/config-4:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle deep/config-4'', fresh piles (right) and robot-made
      (left)'
    trials: 59
    table:
    - [0, 0, 0, 0, 0]
    - [0, 15, 0, 0, 0]
    - [0, 0, 14, 0, 0]
    - [0, 0, 0, 15, 0]
    - [0, 0, 0, 1, 14]
  move L->R wrinkle shallow/config-1:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle shallow/config-1'', fresh piles (right) and robot-made
      (left)'
    trials: 60
    table:
    - [0, 0, 0, 0, 0]
    - [9, 6, 0, 0, 0]
    - [11, 2, 2, 0, 0]
    - [10, 2, 0, 3, 0]
    - [10, 2, 2, 1, 0]
  move L->R wrinkle shallow/config-3:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle shallow/config-3'', fresh piles (right) and robot-made
      (left)'
    trials: 60
    table:
    - [0, 0, 0, 0, 0]
    - [8, 7, 0, 0, 0]
    - [12, 3, 0, 0, 0]
    - [10, 2, 2, 1, 0]
    - [9, 1, 1, 1, 3]
  remove L:
    units: counts
    source: 'twin calibration: grasp kind ''remove'', fresh piles (right) and robot-made (left)'
    trials: 60
    table:
    - [0, 0, 0, 0, 0]
    - [0, 15, 0, 0, 0]
    - [0, 14, 1, 0, 0]
    - [0, 12, 2, 1, 0]
    - [0, 4, 10, 0, 1]
  remove R:
    units: counts
    source: 'twin calibration: grasp kind ''remove'', fresh piles (right) and robot-made (left)'
    trials: 60
    table:
    - [0, 0, 0, 0, 0]
    - [0, 15, 0, 0, 0]
    - [0, 14, 1, 0, 0]
    - [0, 12, 2, 1, 0]
    - [0, 4, 10, 0, 1]
