# As paper-3-total-mdp, on the model calibrated in the twin: 3 garments, total occlusion, the MDP baseline
name: twin-3-total-mdp
description: "3 garments, total occlusion, MDP baseline, on the model calibrated in the twin"
seed: 103
garments:                      # all start in the right area; size_m = [width, length]
  - {size_m: [0.2, 0.17], colour: [200, 40, 40]}
  - {size_m: [0.18, 0.16], colour: [40, 170, 60]}
  - {size_m: [0.12, 0.1], colour: [40, 70, 200]}   # small: the one the others hide
occlusion: total               # partial: garments overlap; total: some lie fully under others
model: ../models/twin-clean.yaml    # the clothes model (statistics file), relative to this file
policy: ../models/twin-clean.policy # alpha-vector policy solved for that model
planner: mdp                   # pomdp (belief + policy) or mdp (perceptions taken as truth)
step_budget: 40                # actions before the episode is truncated
goal_threshold: 0.95           # planner's P(table empty) that ends the episode as goal
camera_noise: {depth_std_m: 0.002}
motion_timeout_s: 20.0         # simulated seconds a motion may run before it fails
paper_row: mdp-3-total            # the paper's Table III row it reproduces
