# 3 garments like laundry, partial occlusion, hard world, POMDP, resting cloth parked out of the solve during carries
name: laundry-3-partial-park
description: "3 garments like laundry, partial occlusion, hard world, POMDP, resting cloth parked out of the solve during carries"
seed: 201
world: laundry                 # the hard world (twin/world.py): grasps hold every layer the
                               # fingertips reach, a Kinect v1 camera, garments like laundry
garments: {draw: 3}            # 3 garments drawn like laundry from each episode's seed
occlusion: partial             # partial: garments overlap; total: some lie fully under others
model: ../models/twin.yaml     # the clothes model calibrated in the twin (clothsep calibrate)
policy: ../models/twin.policy  # alpha-vector policy solved for that model
planner: pomdp                 # pomdp (belief + policy) or mdp (perceptions taken as truth)
step_budget: 40                # actions before the episode is truncated
goal_threshold: 0.95           # planner's P(table empty) that ends the episode as goal
camera_noise: {depth_std_m: 0.002}  # the Kinect model's depth noise at 1 m
motion_timeout_s: 20.0         # simulated seconds a motion may run before it fails
retire_in_basket: true         # garments wholly in the basket leave the simulation: less per step, the settle waits for the table only (docs/twin.md)
park_resting: true             # resting cloth leaves the solve while the hand carries other cloth (docs/twin.md)
paper_row: pomdp-3-partial     # the paper's Table III row it reproduces
