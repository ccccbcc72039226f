# 2 garments partially occluded, both the same red: the colour count sees them as one
# where they touch; the depth count (perception/layers.py) tells them apart where one lies on the other
name: twin-2-same-colour
description: "2 garments partially occluded, both red, POMDP planner with the tables measured in the twin"
seed: 7
garments:                      # all start in the right area; size_m = [width, length]
  - {size_m: [0.2, 0.17], colour: [200, 40, 40]}
  - {size_m: [0.18, 0.16], colour: [200, 40, 40]}
occlusion: partial             # partial: garments overlap; total: some lie fully under others
model: ../models/twin-clean.yaml    # the clothes model calibrated in the twin (clothsep calibrate)
policy: ../models/twin-clean.policy # alpha-vector policy solved for that model
planner: pomdp                 # pomdp (belief + policy) or mdp (perceptions taken as truth)
step_budget: 40                # actions before the episode is truncated
goal_threshold: 0.95           # planner's P(table empty) that ends the episode as goal
camera_noise: {depth_std_m: 0.002}
motion_timeout_s: 20.0         # simulated seconds a motion may run before it fails
