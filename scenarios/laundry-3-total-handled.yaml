# 3 garments like laundry, total occlusion, hard world, POMDP counting the actions it has
# left, on the model whose observation table was counted on total-occlusion piles only
# and whose grasp tables on piles the robot made (calibrate --observe-occlusion total
# --grasp-piles handled): after its first move most piles an episode grasps are ones it made
name: laundry-3-total-handled
description: "3 garments like laundry, total occlusion, hard world, POMDP counting its actions left, total-occlusion observation model, grasps on robot-made piles"
seed: 203
world: laundry                 # the hard world (twin/world.py): grasps hold every layer the
                               # fingertips reach, a Kinect v1 camera, garments like laundry
garments: {draw: 3}            # 3 garments drawn like laundry from each episode's seed
occlusion: total               # partial: garments overlap; total: some lie fully under others
model: ../models/twin-total-handled.yaml  # twin.yaml's trials: observations of total-occlusion piles, grasps of robot-made ones
policy: ../models/twin-total-handled.policy  # alpha-vector policy solved for that model
planner: pomdp                 # pomdp (belief + policy) or mdp (perceptions taken as truth)
step_budget: 40                # actions before the episode is truncated
deadline: {actions_left: 8, rollouts: 500}  # the last 8 actions chosen on rollouts of the model
goal_threshold: 0.95           # planner's P(table empty) that ends the episode as goal
camera_noise: {depth_std_m: 0.002}  # the Kinect model's depth noise at 1 m
motion_timeout_s: 20.0         # simulated seconds a motion may run before it fails
retire_in_basket: true         # garments wholly in the basket leave the simulation: less per step, the settle waits for the table only (docs/twin.md)
paper_row: pomdp-3-total       # the paper's Table III row it reproduces
