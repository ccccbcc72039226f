# 8 garments partially occluded, POMDP planner on a K = 8 model (counts 0..8 and >8),
# issue #13: the same piles as twin-8-partial, which runs the K = 3 model
name: twin-8-partial-k8
description: "8 garments, partial occlusion, POMDP, on the K = 8 model learned from the twin's episodes"
seed: 108
garments:                      # all start in the right area; size_m = [width, length]
  - {size_m: [0.2, 0.17], colour: [217, 26, 26]}   # red, hue 0
  - {size_m: [0.18, 0.16], colour: [26, 89, 230]}   # blue, hue 221
  - {size_m: [0.19, 0.14], colour: [26, 178, 51]}   # green, hue 130
  - {size_m: [0.16, 0.15], colour: [242, 217, 26]}   # yellow, hue 53
  - {size_m: [0.18, 0.18], colour: [140, 38, 191]}   # purple, hue 280
  - {size_m: [0.17, 0.15], colour: [255, 128, 13]}   # orange, hue 28
  - {size_m: [0.15, 0.17], colour: [125, 217, 33]}   # lime, hue 90
  - {size_m: [0.19, 0.16], colour: [33, 217, 201]}   # cyan, hue 175
occlusion: partial             # partial: garments overlap; total: some lie fully under others
model: ../models/twin-k8-learned.yaml   # K = 8 (counts 0..8, >8), learned: docs/experiments.md
policy: ../models/twin-k8-learned.policy  # solved for it (clothsep solve --timeout 600)
planner: pomdp                 # pomdp (belief + policy) or mdp (perceptions taken as truth)
step_budget: 64                # actions before the episode is truncated
goal_threshold: 0.95           # planner's P(table empty) that ends the episode as goal
camera_noise: {depth_std_m: 0.002}
motion_timeout_s: 20.0         # simulated seconds a motion may run before it fails
retire_in_basket: true         # garments wholly in the basket leave the simulation: ~35 % faster (docs/twin.md)
