# 3 garments like laundry, partial occlusion, hard world, POMDP counting the actions it has
# left, on the told model (laundry-3-partial-handled's) learned further from the robot's own
# episodes: the 200 of the partial rows on the recounted models, seeds 4001-4100 (clothsep learn);
# its rows run on fresh seeds (4101-4200), beside the told model on the same piles
name: laundry-3-partial-handled-learned
description: "3 garments like laundry, partial occlusion, hard world, POMDP counting its actions left, the told model learned from 200 of its episodes"
seed: 211
world: laundry                 # the hard world (twin/world.py): grasps hold every layer the
                               # fingertips reach, a Kinect v1 camera, garments like laundry
garments: {draw: 3}            # 3 garments drawn like laundry from each episode's seed
occlusion: partial             # partial: garments overlap; total: some lie fully under others
model: ../models/twin-partial-handled-learned.yaml  # twin-partial-handled.yaml plus 200 episodes' grasps and views
policy: ../models/twin-partial-handled-learned.policy  # solved for it (clothsep solve --timeout 120)
planner: pomdp                 # pomdp (belief + policy) or mdp (perceptions taken as truth)
step_budget: 40                # actions before the episode is truncated
deadline: {actions_left: 8, rollouts: 500}  # the last 8 actions chosen on rollouts of the model
goal_threshold: 0.95           # planner's P(table empty) that ends the episode as goal
camera_noise: {depth_std_m: 0.002}  # the Kinect model's depth noise at 1 m
motion_timeout_s: 20.0         # simulated seconds a motion may run before it fails
retire_in_basket: true         # garments wholly in the basket leave the simulation: less per step, the settle waits for the table only (docs/twin.md)
paper_row: pomdp-3-partial     # the paper's Table III row it reproduces
