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
# Counts (units: counts) are smoothed by the planning package (alpha below).
format: clothsep-statistics/1
name: twin-laundry-seed14
provenance: 'Measured in the twin (clothsep 0.1.0): 1316 trials used, 4 discarded, 30 per cell, seed 14,
  world laundry, frames counted by the project''s perception (recounted: the observation table from the
  1316 trials whose frame was kept); actions and settings from paper.yaml.'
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
    trials: 2632
    table:
    - [1315, 1, 0, 0, 0]
    - [0, 329, 1, 0, 0]
    - [0, 158, 165, 4, 0]
    - [0, 78, 103, 145, 3]
    - [0, 34, 78, 79, 139]
  right: *id001
grasp:
  move R->L highest deep/config-1:
    units: counts
    source: 'twin calibration: grasp kind ''highest deep/config-1'', fresh piles (right) and robot-made
      (left)'
    trials: 119
    table:
    - [0, 0, 0, 0, 0]
    - [0, 30, 0, 0, 0]
    - [0, 6, 23, 0, 0]
    - [0, 1, 0, 29, 0]
    - [0, 0, 0, 0, 30]
  move R->L highest deep/config-2:
    units: counts
    source: 'twin calibration: grasp kind ''highest deep/config-2'', fresh piles (right) and robot-made
      (left)'
    trials: 120
    table:
    - [0, 0, 0, 0, 0]
    - [0, 30, 0, 0, 0]
    - [0, 3, 28, 0, 0]
    - [0, 3, 0, 26, 0]
    - [0, 0, 0, 0, 30]
  move R->L highest deep/config-4:
    units: counts
    source: 'twin calibration: grasp kind ''highest deep/config-4'', fresh piles (right) and robot-made
      (left)'
    trials: 120
    table:
    - [0, 0, 0, 0, 0]
    - [0, 30, 0, 0, 0]
    - [0, 3, 27, 0, 0]
    - [0, 1, 1, 28, 0]
    - [0, 1, 0, 0, 29]
  move R->L highest shallow/config-1:
    units: counts
    source: 'twin calibration: grasp kind ''highest shallow/config-1'', fresh piles (right) and robot-made
      (left)'
    trials: 119
    table:
    - [0, 0, 0, 0, 0]
    - [24, 6, 0, 0, 0]
    - [24, 4, 1, 0, 0]
    - [17, 5, 8, 0, 0]
    - [14, 5, 11, 0, 0]
  move R->L highest shallow/config-3:
    units: counts
    source: 'twin calibration: grasp kind ''highest shallow/config-3'', fresh piles (right) and robot-made
      (left)'
    trials: 119
    table:
    - [0, 0, 0, 0, 0]
    - [15, 15, 0, 0, 0]
    - [17, 7, 5, 0, 0]
    - [16, 6, 8, 0, 0]
    - [16, 5, 9, 0, 0]
  move R->L wrinkle deep/config-1:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle deep/config-1'', fresh piles (right) and robot-made
      (left)'
    trials: 120
    table:
    - [0, 0, 0, 0, 0]
    - [0, 30, 0, 0, 0]
    - [1, 2, 27, 0, 0]
    - [0, 0, 11, 19, 0]
    - [0, 0, 0, 11, 19]
  move R->L wrinkle deep/config-2:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle deep/config-2'', fresh piles (right) and robot-made
      (left)'
    trials: 120
    table:
    - [0, 0, 0, 0, 0]
    - [0, 30, 0, 0, 0]
    - [0, 1, 29, 0, 0]
    - [0, 0, 4, 26, 0]
    - [0, 0, 4, 6, 20]
  move R->L wrinkle deep/config-4:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle deep/config-4'', fresh piles (right) and robot-made
      (left)'
    trials: 119
    table:
    - [0, 0, 0, 0, 0]
    - [0, 30, 0, 0, 0]
    - [0, 0, 29, 0, 0]
    - [0, 0, 1, 29, 0]
    - [0, 0, 1, 3, 26]
  move R->L wrinkle shallow/config-1:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle shallow/config-1'', fresh piles (right) and robot-made
      (left)'
    trials: 120
    table:
    - [0, 0, 0, 0, 0]
    - [13, 17, 0, 0, 0]
    - [14, 6, 10, 0, 0]
    - [16, 8, 2, 4, 0]
    - [16, 7, 5, 2, 0]
  move R->L wrinkle shallow/config-3:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle shallow/config-3'', fresh piles (right) and robot-made
      (left)'
    trials: 120
    table:
    - [0, 0, 0, 0, 0]
    - [10, 20, 0, 0, 0]
    - [16, 9, 5, 0, 0]
    - [15, 6, 7, 2, 0]
    - [17, 2, 5, 1, 5]
  move L->R highest deep/config-1:
    units: counts
    source: 'twin calibration: grasp kind ''highest deep/config-1'', fresh piles (right) and robot-made
      (left)'
    trials: 119
    table:
    - [0, 0, 0, 0, 0]
    - [0, 30, 0, 0, 0]
    - [0, 6, 23, 0, 0]
    - [0, 1, 0, 29, 0]
    - [0, 0, 0, 0, 30]
  move L->R highest deep/config-2:
    units: counts
    source: 'twin calibration: grasp kind ''highest deep/config-2'', fresh piles (right) and robot-made
      (left)'
    trials: 120
    table:
    - [0, 0, 0, 0, 0]
    - [0, 30, 0, 0, 0]
    - [0, 3, 28, 0, 0]
    - [0, 3, 0, 26, 0]
    - [0, 0, 0, 0, 30]
  move L->R highest deep/config-4:
    units: counts
    source: 'twin calibration: grasp kind ''highest deep/config-4'', fresh piles (right) and robot-made
      (left)'
    trials: 120
    table:
    - [0, 0, 0, 0, 0]
    - [0, 30, 0, 0, 0]
    - [0, 3, 27, 0, 0]
    - [0, 1, 1, 28, 0]
    - [0, 1, 0, 0, 29]
  move L->R highest shallow/config-1:
    units: counts
    source: 'twin calibration: grasp kind ''highest shallow/config-1'', fresh piles (right) and robot-made
      (left)'
    trials: 119
    table:
    - [0, 0, 0, 0, 0]
    - [24, 6, 0, 0, 0]
    - [24, 4, 1, 0, 0]
    - [17, 5, 8, 0, 0]
    - [14, 5, 11, 0, 0]
  move L->R highest shallow/config-3:
    units: counts
    source: 'twin calibration: grasp kind ''highest shallow/config-3'', fresh piles (right) and robot-made
      (left)'
    trials: 119
    table:
    - [0, 0, 0, 0, 0]
    - [15, 15, 0, 0, 0]
    - [17, 7, 5, 0, 0]
    - [16, 6, 8, 0, 0]
    - [16, 5, 9, 0, 0]
  move L->R wrinkle deep/config-1:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle deep/config-1'', fresh piles (right) and robot-made
      (left)'
    trials: 120
    table:
    - [0, 0, 0, 0, 0]
    - [0, 30, 0, 0, 0]
    - [1, 2, 27, 0, 0]
    - [0, 0, 11, 19, 0]
    - [0, 0, 0, 11, 19]
  move L->R wrinkle deep/config-2:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle deep/config-2'', fresh piles (right) and robot-made
      (left)'
    trials: 120
    table:
    - [0, 0, 0, 0, 0]
    - [0, 30, 0, 0, 0]
    - [0, 1, 29, 0, 0]
    - [0, 0, 4, 26, 0]
    - [0, 0, 4, 6, 20]
  move L->R wrinkle deep/config-4:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle deep/config-4'', fresh piles (right) and robot-made
      (left)'
    trials: 119
    table:
    - [0, 0, 0, 0, 0]
    - [0, 30, 0, 0, 0]
    - [0, 0, 29, 0, 0]
    - [0, 0, 1, 29, 0]
    - [0, 0, 1, 3, 26]
  move L->R wrinkle shallow/config-1:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle shallow/config-1'', fresh piles (right) and robot-made
      (left)'
    trials: 120
    table:
    - [0, 0, 0, 0, 0]
    - [13, 17, 0, 0, 0]
    - [14, 6, 10, 0, 0]
    - [16, 8, 2, 4, 0]
    - [16, 7, 5, 2, 0]
  move L->R wrinkle shallow/config-3:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle shallow/config-3'', fresh piles (right) and robot-made
      (left)'
    trials: 120
    table:
    - [0, 0, 0, 0, 0]
    - [10, 20, 0, 0, 0]
    - [16, 9, 5, 0, 0]
    - [15, 6, 7, 2, 0]
    - [17, 2, 5, 1, 5]
  remove L:
    units: counts
    source: 'twin calibration: grasp kind ''remove'', fresh piles (right) and robot-made (left)'
    trials: 120
    table:
    - [0, 0, 0, 0, 0]
    - [0, 30, 0, 0, 0]
    - [0, 21, 9, 0, 0]
    - [0, 12, 17, 1, 0]
    - [0, 5, 24, 0, 1]
  remove R:
    units: counts
    source: 'twin calibration: grasp kind ''remove'', fresh piles (right) and robot-made (left)'
    trials: 120
    table:
    - [0, 0, 0, 0, 0]
    - [0, 30, 0, 0, 0]
    - [0, 21, 9, 0, 0]
    - [0, 12, 17, 1, 0]
    - [0, 5, 24, 0, 1]
