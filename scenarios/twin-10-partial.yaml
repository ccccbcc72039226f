# 10 garments partially occluded, POMDP planner on the model calibrated in the twin (K = 3:
# the count's top bucket is ">3"), issue #13: piles past the paper's five
name: twin-10-partial
description: "10 garments, partial occlusion, POMDP, on the model calibrated in the twin (K = 3)"
seed: 110
garments:                      # all start in the right area; size_m = [width, length]
  - {size_m: [0.2, 0.17], colour: [217, 26, 26]}   # red, hue 0
  - {size_m: [0.18, 0.16], colour: [26, 89, 230]}   # blue, hue 221
  - {size_m: [0.19, 0.14], colour: [26, 178, 51]}   # green, hue 130
  - {size_m: [0.16, 0.15], colour: [242, 217, 26]}   # yellow, hue 53
  - {size_m: [0.18, 0.18], colour: [140, 38, 191]}   # purple, hue 280
  - {size_m: [0.17, 0.15], colour: [255, 128, 13]}   # orange, hue 28
  - {size_m: [0.15, 0.17], colour: [125, 217, 33]}   # lime, hue 90
  - {size_m: [0.19, 0.16], colour: [33, 217, 201]}   # cyan, hue 175
  - {size_m: [0.16, 0.18], colour: [64, 33, 217]}   # violet, hue 250
  - {size_m: [0.17, 0.14], colour: [217, 33, 156]}   # magenta, hue 320
occlusion: partial             # partial: garments overlap; total: some lie fully under others
model: ../models/twin-clean.yaml    # the clothes model calibrated in the twin (clothsep calibrate)
policy: ../models/twin-clean.policy # alpha-vector policy solved for that model
planner: pomdp                 # pomdp (belief + policy) or mdp (perceptions taken as truth)
step_budget: 80                # actions before the episode is truncated
goal_threshold: 0.95           # planner's P(table empty) that ends the episode as goal
camera_noise: {depth_std_m: 0.002}
motion_timeout_s: 20.0         # simulated seconds a motion may run before it fails
retire_in_basket: true         # garments wholly in the basket leave the simulation: ~35 % faster (docs/twin.md)
