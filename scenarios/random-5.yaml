# DIAGNOSTIC, not a planner of the paper: 5 garments, uniformly random actions from the model (counts physics faults over random episodes)
name: random-5
description: "DIAGNOSTIC: 5 garments partially occluded, uniformly random actions (how often the physics faults)"
seed: 105
garments:                      # all start in the right area; size_m = [width, length]
  - {size_m: [0.2, 0.17], colour: [200, 40, 40]}
  - {size_m: [0.18, 0.16], colour: [40, 170, 60]}
  - {size_m: [0.19, 0.14], colour: [40, 70, 200]}
  - {size_m: [0.12, 0.1], colour: [220, 200, 40]}   # small: a total pile hides it
  - {size_m: [0.18, 0.18], colour: [170, 50, 170]}
occlusion: partial             # partial: garments overlap; total: some lie fully under others
model: ../models/twin-clean.yaml    # the clothes model (statistics file), relative to this file
policy: ../models/twin-clean.policy # alpha-vector policy solved for that model
planner: random                 # DIAGNOSTIC: uniform random actions (counts physics faults)
step_budget: 40                # actions before the episode is truncated
goal_threshold: 0.95           # planner's P(table empty) that ends the episode as goal
camera_noise: {depth_std_m: 0.002}
motion_timeout_s: 20.0         # simulated seconds a motion may run before it fails
