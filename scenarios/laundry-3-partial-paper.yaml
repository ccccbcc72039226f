# 3 garments like laundry, partial occlusion, hard world, POMDP on the paper's own tables: the start of the improve loop
name: laundry-3-partial-paper
description: "3 garments like laundry, partial occlusion, hard world, POMDP on the paper's tables (models/paper.yaml)"
seed: 202
world: laundry                 # the hard world (twin/world.py): grasps hold every layer the
                               # fingertips reach, a Kinect v1 camera, garments like laundry
garments: {draw: 3}            # 3 garments drawn like laundry from each episode's seed
occlusion: partial             # partial: garments overlap; total: some lie fully under others
model: ../models/paper.yaml    # the paper's Tables I and II (Monsó et al. 2012), not the twin's
policy: ../models/paper.policy # alpha-vector policy solved for them
planner: pomdp                 # pomdp (belief + policy) or mdp (perceptions taken as truth)
step_budget: 40                # actions before the episode is truncated
goal_threshold: 0.95           # planner's P(table empty) that ends the episode as goal
camera_noise: {depth_std_m: 0.002}  # the Kinect model's depth noise at 1 m
motion_timeout_s: 20.0         # simulated seconds a motion may run before it fails
paper_row: pomdp-3-partial     # the paper's Table III row it reproduces
