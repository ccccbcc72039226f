# 3 garments like laundry, partial occlusion, hard world, POMDP on the model learned from 500 of its own episodes (second round)
name: laundry-3-partial-learned-r2
description: "3 garments like laundry, partial occlusion, hard world, POMDP, model learned from 500 episodes of both occlusions"
seed: 221
world: laundry                 # the hard world (twin/world.py): grasps hold every layer the
                               # fingertips reach, a Kinect v1 camera, garments like laundry
garments: {draw: 3}            # 3 garments drawn like laundry from each episode's seed
occlusion: partial             # partial: garments overlap; total: some lie fully under others
model: ../models/twin-learned-laundry-r2.yaml   # twin.yaml plus what 500 laundry episodes showed: POMDP and MDP, partial and total, seeds 4001-4100, and the first learned model's 4101-4200
policy: ../models/twin-learned-laundry-r2.policy # solved for it (solve --timeout 120)
planner: pomdp                 # pomdp (belief + policy) or mdp (perceptions taken as truth)
step_budget: 40                # actions before the episode is truncated
goal_threshold: 0.95           # planner's P(table empty) that ends the episode as goal
camera_noise: {depth_std_m: 0.002}  # the Kinect model's depth noise at 1 m
motion_timeout_s: 20.0         # simulated seconds a motion may run before it fails
paper_row: pomdp-3-partial     # the paper's Table III row it reproduces
