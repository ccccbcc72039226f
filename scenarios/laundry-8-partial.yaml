# 8 garments like laundry, partial occlusion, hard world, POMDP on the K = 3 model (counts 0..3 and >3
# per area), counting the actions it has left: the baseline of the K = 8 row (laundry-8-partial-k8)
name: laundry-8-partial
description: "8 garments like laundry, partial occlusion, hard world, POMDP on the K = 3 model, counting the actions it has left"
seed: 208
world: laundry                 # the hard world (twin/world.py): grasps hold every layer the
                               # fingertips reach, a Kinect v1 camera, garments like laundry
garments: {draw: 8}            # 8 garments drawn like laundry from each episode's seed
occlusion: partial             # partial: garments overlap; total: some lie fully under others
model: ../models/twin.yaml     # the clothes model calibrated in the twin (clothsep calibrate)
policy: ../models/twin.policy  # alpha-vector policy solved for that model
planner: pomdp                 # pomdp (belief + policy) or mdp (perceptions taken as truth)
deadline: {actions_left: 8, rollouts: 500}  # the last 8 actions chosen on rollouts of the model
step_budget: 64                # actions before the episode is truncated
goal_threshold: 0.95           # planner's P(table empty) that ends the episode as goal
camera_noise: {depth_std_m: 0.002}  # the Kinect model's depth noise at 1 m
motion_timeout_s: 20.0         # simulated seconds a motion may run before it fails
retire_in_basket: true         # garments wholly in the basket leave the simulation (docs/twin.md)
