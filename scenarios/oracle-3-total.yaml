# DIAGNOSTIC, not a planner of the paper: 3 garments totally occluded, the oracle planner, which reads the twin's ground truth (the physics ceiling)
name: oracle-3-total
description: "DIAGNOSTIC: 3 garments totally occluded, oracle planner reading ground truth (what any planner could reach in this twin)"
seed: 103
garments:                      # all start in the right area; size_m = [width, length]
  - {size_m: [0.2, 0.17], colour: [200, 40, 40]}
  - {size_m: [0.18, 0.16], colour: [40, 170, 60]}
  - {size_m: [0.12, 0.1], colour: [40, 70, 200]}   # small: the one the others hide
occlusion: total               # partial: garments overlap; total: some lie fully under others
model: ../models/twin-clean.yaml    # the clothes model (statistics file), relative to this file
policy: ../models/twin-clean.policy # alpha-vector policy solved for that model
planner: oracle                 # DIAGNOSTIC: reads the twin's ground truth (the physics ceiling)
step_budget: 40                # actions before the episode is truncated
goal_threshold: 0.95           # planner's P(table empty) that ends the episode as goal
camera_noise: {depth_std_m: 0.002}
motion_timeout_s: 20.0         # simulated seconds a motion may run before it fails
