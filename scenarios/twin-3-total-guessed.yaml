# As twin-3-total, on a guessed model: rule-made tables, no calibration (issue #13: a start that learning can improve)
name: twin-3-total-guessed
description: "3 garments, total occlusion, POMDP, on a guessed model (rule-made tables, no calibration)"
seed: 103
garments:                      # all start in the right area; size_m = [width, length]
  - {size_m: [0.2, 0.17], colour: [200, 40, 40]}
  - {size_m: [0.18, 0.16], colour: [40, 170, 60]}
  - {size_m: [0.12, 0.1], colour: [40, 70, 200]}   # small: the one the others hide
occlusion: total               # partial: garments overlap; total: some lie fully under others
model: ../models/synthetic-k3.yaml   # rule-made tables (clothsep model synthetic --count-cap 3), not measured
policy: ../models/synthetic-k3.policy # solved for it (clothsep solve, 120 s)
planner: pomdp                 # pomdp (belief + policy) or mdp (perceptions taken as truth)
step_budget: 40                # actions before the episode is truncated
goal_threshold: 0.95           # planner's P(table empty) that ends the episode as goal
camera_noise: {depth_std_m: 0.002}
motion_timeout_s: 20.0         # simulated seconds a motion may run before it fails
