# 5 garments like laundry, partial occlusion, hard world, the paper's colour-histogram count (the paper's robot in the twin), POMDP
name: histogram-5-partial
description: "5 garments like laundry, partial occlusion, hard world, the paper's colour-histogram count (the paper's robot in the twin), POMDP"
seed: 215
world: laundry                 # the hard world (twin/world.py): grasps hold every layer the
                               # fingertips reach, a Kinect v1 camera, garments like laundry
garments: {draw: 5}            # 5 garments drawn like laundry from each episode's seed
occlusion: partial             # partial: garments overlap; total: some lie fully under others
model: ../models/twin-histogram.yaml     # the model calibrated in the twin, frames counted by the colour histogram
policy: ../models/twin-histogram.policy  # alpha-vector policy solved for that model
planner: pomdp                 # pomdp (belief + policy) or mdp (perceptions taken as truth)
perception: colour-histogram   # the paper's count (perception/histogram.py): the paper's robot in the twin
step_budget: 40                # actions before the episode is truncated
goal_threshold: 0.95           # planner's P(table empty) that ends the episode as goal
camera_noise: {depth_std_m: 0.002}  # the Kinect model's depth noise at 1 m
motion_timeout_s: 20.0         # simulated seconds a motion may run before it fails
retire_in_basket: true         # garments wholly in the basket leave the simulation: less per step, the settle waits for the table only (docs/twin.md)
paper_row: pomdp-5-partial     # the paper's Table III row it reproduces
