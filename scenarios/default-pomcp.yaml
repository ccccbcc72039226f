# The bundled default, planned online by pomdp-py's POMCP instead of the offline policy
name: default-pomcp
description: "The bundled default, planned online by pomdp-py's POMCP (1000 simulations per decision) on the default's model instead of the offline policy (no deadline: that is the offline POMDP planner's)"
seed: 7
world: laundry                 # the hard world (twin/world.py)
garments: {draw: 3}            # 3 garments drawn like laundry from each episode's seed
occlusion: partial             # partial: garments overlap; total: some lie fully under others
model: ../models/twin-partial-handled.yaml    # the default's: calibrated in the twin, told its piles' kind
policy: ../models/twin-partial-handled.policy # not read by POMCP (kept so the default's fields are all here)
planner: pomcp                 # pomdp-py's POMCP, a tree search per decision
planning_budget:               # per decision (behaviors/episodes/scenario_budget.py)
  simulations: 1000            # reproducible (seconds: T is not)
  max_depth: 20                # steps a simulation looks ahead
  particles: 1000              # POMCP's belief
  rollout: mdp                 # the MDP policy past the tree (or uniform: every action alike)
step_budget: 40                # actions before the episode is truncated
goal_threshold: 0.95           # planner's P(table empty) that ends the episode as goal
camera_noise: {depth_std_m: 0.002}  # the Kinect model's depth noise at 1 m
motion_timeout_s: 20.0         # simulated seconds a motion may run before it fails
retire_in_basket: true         # garments wholly in the basket leave the simulation (docs/twin.md)
paper_row: pomdp-3-partial     # the paper's Table III row it reproduces
