# 5 garments like laundry, partial occlusion, hard world, POMDP on a K = 5 model (counts 0..5 and >5
# per area) learned from the laundry calibration and the first 5-garment episodes, counting the actions it has left,
# resting cloth parked out of the solve during carries
name: laundry-5-partial-k5-park
description: "5 garments like laundry, partial occlusion, hard world, POMDP on the K = 5 model, counting the actions it has left, resting cloth parked out of the solve during carries"
seed: 206
world: laundry                 # the hard world (twin/world.py): grasps hold every layer the
                               # fingertips reach, a Kinect v1 camera, garments like laundry
garments: {draw: 5}            # 5 garments drawn like laundry from each episode's seed
occlusion: partial             # partial: garments overlap; total: some lie fully under others
model: ../models/twin-k5-learned-laundry.yaml    # K = 5, learned: docs/experiments.md
policy: ../models/twin-k5-learned-laundry.policy # solved for it (clothsep solve --timeout 400)
planner: pomdp                 # pomdp (belief + policy) or mdp (perceptions taken as truth)
deadline: {actions_left: 8, rollouts: 500}  # the last 8 actions chosen on rollouts of the model
step_budget: 40                # actions before the episode is truncated
goal_threshold: 0.95           # planner's P(table empty) that ends the episode as goal
camera_noise: {depth_std_m: 0.002}  # the Kinect model's depth noise at 1 m
motion_timeout_s: 20.0         # simulated seconds a motion may run before it fails
retire_in_basket: true         # garments wholly in the basket leave the simulation (docs/twin.md)
park_resting: true             # resting cloth leaves the solve while the hand carries other cloth (docs/twin.md)
paper_row: pomdp-5-partial     # the paper's Table III row it reproduces
