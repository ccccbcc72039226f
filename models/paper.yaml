# The clothes-separation model of Monsó, Alenyà & Torras, "POMDP Approach to
# Robotized Clothes Separation" (IROS 2012), section III, as a statistics file.
# Format: planning/statistics.py (docstring).  Build and check it with
#   bin/clothsep model check models/paper.yaml
#
# Every table: rows = garments present (0, 1, 2, 3, >3); columns = garments
# taken (grasp) or seen (observe), same buckets.  The paper prints its tables
# the other way round (columns = present): the numbers below are its numbers,
# transposed.
#
# What is the paper's and what is ours:
# - observe (both areas): the paper's Table II, exactly (percent).
# - grasp of "move R->L wrinkle shallow/config-3" and "move L->R wrinkle
#   shallow/config-3": the paper's Table I (its action 9,
#   {wrinkle}{lifted{finger 3}}), exactly.  The paper gives the table for one
#   direction; we assume the grasp does not depend on the side it is done on.
# - every other grasp table: OUR ASSUMPTIONS, not measurements, built around
#   Table I with these rules (the paper's qualitative description, III-B):
#     * shallow ("lifted") grasps fail more: P(0 taken) 20-30 %;
#     * deep ("low") grasps fail rarely (5-10 %) but take 2 or more garments
#       more often, increasingly so with more garments present;
#     * hand configuration: config-4 grips widest and takes most, then
#       config-2, then config-1 (finger 1 alone grips least);
#     * the highest point lies on the top garment, so a highest-point grasp
#       takes a second garment less often than a wrinkle grasp (wrinkles form
#       where garments overlap): 5 points move from "2 taken" to "1 taken";
#     * the same table for both directions;
#     * remove (the specialised single-garment grasp: highest point, shallow,
#       "pinch"): 95 % success on a single garment, 10-20 % of taking two
#       from a pile.
#   These are to be replaced by tables measured in the twin (calibration).
# - more_than_three: OUR CHOICE.  ">3" stands for 4 or 5 garments, equally
#   likely (the paper's experiments use 3 and 5 garments): taking 1 garment
#   from ">3" leaves 3 or ">3" with probability 1/2 each.
format: clothsep-statistics/1
name: paper
provenance: >-
  Monso, Alenya & Torras, IROS 2012: Table II (observations) and Table I (one
  grasp) exactly; the other 21 grasp tables and more_than_three are documented
  assumptions (models/paper.yaml header).
discount: 0.95
rewards:
  remove_several: -100.0
  remove_one: 1.0
  remove_last: 5.0
  otherwise: -1.0
initial_belief:
  left: [1.0, 0.0, 0.0, 0.0, 0.0]
  right: [0.0, 0.25, 0.25, 0.25, 0.25]
more_than_three: {4: 0.5, 5: 0.5}
smoothing: {alpha: 1.0}
actions: paper

observe:
  left: &table-2
    units: percent
    source: Monso et al. 2012, Table II (transposed), colour-histogram count on the real robot
    trials: null   # not stated in the paper
    table:
      #  seen: 0     1     2     3    >3
      - [100.0,  0.0,  0.0,  0.0,  0.0]   # 0 present
      - [  0.0, 79.0,  9.0,  6.0,  6.0]   # 1 present
      - [  0.0, 26.0, 71.0,  3.0,  0.0]   # 2 present
      - [  0.0, 10.0, 31.0, 48.0, 11.0]   # 3 present
      - [  0.0,  3.5,  7.5, 30.5, 58.5]   # >3 present
  right: *table-2

grasp:
  # taken:      0   1   2   3  >3
  "move R->L highest deep/config-1": &highest-deep-1
    units: percent
    source: assumption (models/paper.yaml header)
    table:
      - [100,  0,  0,  0,  0]
      - [ 10, 90,  0,  0,  0]
      - [ 10, 60, 30,  0,  0]
      - [ 10, 50, 25, 15,  0]
      - [ 10, 45, 25, 15,  5]
  "move R->L highest deep/config-2": &highest-deep-2
    units: percent
    source: assumption (models/paper.yaml header)
    table:
      - [100,  0,  0,  0,  0]
      - [  8, 92,  0,  0,  0]
      - [  8, 55, 37,  0,  0]
      - [  8, 45, 27, 20,  0]
      - [  8, 40, 27, 17,  8]
  "move R->L highest deep/config-4": &highest-deep-4
    units: percent
    source: assumption (models/paper.yaml header)
    table:
      - [100,  0,  0,  0,  0]
      - [  5, 95,  0,  0,  0]
      - [  5, 50, 45,  0,  0]
      - [  5, 40, 30, 25,  0]
      - [  5, 35, 30, 20, 10]
  "move R->L highest shallow/config-1": &highest-shallow-1
    units: percent
    source: assumption (models/paper.yaml header)
    table:
      - [100,  0,  0,  0,  0]
      - [ 25, 75,  0,  0,  0]
      - [ 25, 60, 15,  0,  0]
      - [ 30, 45, 20,  5,  0]
      - [ 30, 55, 10,  5,  0]
  "move R->L highest shallow/config-3": &highest-shallow-3
    units: percent
    source: assumption (models/paper.yaml header), Table I with the highest-point rule
    table:
      - [100,  0,  0,  0,  0]
      - [ 20, 80,  0,  0,  0]
      - [ 20, 55, 25,  0,  0]
      - [ 30, 35, 25, 10,  0]
      - [ 30, 55, 15,  0,  0]
  "move R->L wrinkle deep/config-1": &wrinkle-deep-1
    units: percent
    source: assumption (models/paper.yaml header)
    table:
      - [100,  0,  0,  0,  0]
      - [ 10, 90,  0,  0,  0]
      - [ 10, 55, 35,  0,  0]
      - [ 10, 45, 30, 15,  0]
      - [ 10, 40, 30, 15,  5]
  "move R->L wrinkle deep/config-2": &wrinkle-deep-2
    units: percent
    source: assumption (models/paper.yaml header)
    table:
      - [100,  0,  0,  0,  0]
      - [  8, 92,  0,  0,  0]
      - [  8, 50, 42,  0,  0]
      - [  8, 40, 32, 20,  0]
      - [  8, 35, 32, 17,  8]
  "move R->L wrinkle deep/config-4": &wrinkle-deep-4
    units: percent
    source: assumption (models/paper.yaml header)
    table:
      - [100,  0,  0,  0,  0]
      - [  5, 95,  0,  0,  0]
      - [  5, 45, 50,  0,  0]
      - [  5, 35, 35, 25,  0]
      - [  5, 30, 35, 20, 10]
  "move R->L wrinkle shallow/config-1": &wrinkle-shallow-1
    units: percent
    source: assumption (models/paper.yaml header)
    table:
      - [100,  0,  0,  0,  0]
      - [ 25, 75,  0,  0,  0]
      - [ 25, 55, 20,  0,  0]
      - [ 30, 40, 25,  5,  0]
      - [ 30, 50, 15,  5,  0]
  "move R->L wrinkle shallow/config-3": &table-1
    units: percent
    source: Monso et al. 2012, Table I (transposed), action 9 {wrinkle}{lifted{finger 3}}, real robot
    trials: null   # not stated (the values are multiples of 10 %)
    table:
      - [100,  0,  0,  0,  0]
      - [ 20, 80,  0,  0,  0]
      - [ 20, 50, 30,  0,  0]
      - [ 30, 30, 30, 10,  0]
      - [ 30, 50, 20,  0,  0]
  "move L->R highest deep/config-1": *highest-deep-1
  "move L->R highest deep/config-2": *highest-deep-2
  "move L->R highest deep/config-4": *highest-deep-4
  "move L->R highest shallow/config-1": *highest-shallow-1
  "move L->R highest shallow/config-3": *highest-shallow-3
  "move L->R wrinkle deep/config-1": *wrinkle-deep-1
  "move L->R wrinkle deep/config-2": *wrinkle-deep-2
  "move L->R wrinkle deep/config-4": *wrinkle-deep-4
  "move L->R wrinkle shallow/config-1": *wrinkle-shallow-1
  "move L->R wrinkle shallow/config-3": *table-1
  "remove L": &remove
    units: percent
    source: assumption (models/paper.yaml header), the specialised single-garment grasp
    table:
      - [100,  0,  0,  0,  0]
      - [  5, 95,  0,  0,  0]
      - [ 10, 80, 10,  0,  0]
      - [ 10, 75, 15,  0,  0]
      - [ 10, 70, 15,  5,  0]
  "remove R": *remove
