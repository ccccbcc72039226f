# 3 garments like laundry, partial occlusion, hard world, POMDP on the model learned from its own episodes, gentle carry
name: laundry-3-partial-learned-gentle
description: "3 garments like laundry, partial occlusion, hard world, POMDP, model learned from 100 episodes, gentle carry"
seed: 201
world: laundry                 # the hard world (twin/world.py): grasps hold every layer the
                               # fingertips reach, a Kinect v1 camera, garments like laundry
garments: {draw: 3}            # 3 garments drawn like laundry from each episode's seed
grasps: {transit_accel_m_s2: 1.5}  # the loaded hand's ramps kept below cloth-on-cloth
                               # friction x g (2.0 m/s²): cloth lying on the carried garment
                               # stays on it at the stop (the world's default: 4 m/s²)
occlusion: partial             # partial: garments overlap; total: some lie fully under others
model: ../models/twin-learned-laundry-3-partial.yaml   # twin.yaml plus what the 100 laundry-3-partial episodes (seeds 4001-4100) showed (clothsep learn)
policy: ../models/twin-learned-laundry-3-partial.policy # solved for it (solve --timeout 120)
planner: pomdp                 # pomdp (belief + policy) or mdp (perceptions taken as truth)
step_budget: 40                # actions before the episode is truncated
goal_threshold: 0.95           # planner's P(table empty) that ends the episode as goal
camera_noise: {depth_std_m: 0.002}  # the Kinect model's depth noise at 1 m
motion_timeout_s: 20.0         # simulated seconds a motion may run before it fails
paper_row: pomdp-3-partial     # the paper's Table III row it reproduces
