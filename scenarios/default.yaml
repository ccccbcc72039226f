# The bundled default: 3 garments like laundry, partially occluded, in the hard world; the POMDP
# planner (the paper's first setup) told its piles' kind (the model calibrated in the twin whose
# observation table counts partially occluded piles and whose grasp tables the piles the robot
# made) and counting the actions it has left
name: default
description: "The bundled default: 3 garments like laundry, partially occluded, in the hard world; POMDP told its piles' kind, counting its actions left"
seed: 7
world: laundry                 # the hard world (twin/world.py): grasps hold every layer the
                               # fingertips reach, a Kinect v1 camera, garments like laundry
garments: {draw: 3}            # 3 garments drawn like laundry from each episode's seed
occlusion: partial             # partial: garments overlap; total: some lie fully under others
model: ../models/twin-partial-handled.yaml    # calibrated in the twin: observations of partial piles, grasps of robot-made ones
policy: ../models/twin-partial-handled.policy # alpha-vector policy solved for that model
planner: pomdp                 # pomdp (belief + policy) or mdp (perceptions taken as truth)
step_budget: 40                # actions before the episode is truncated
deadline: {actions_left: 8, rollouts: 500}  # the last 8 actions chosen on rollouts of the model
goal_threshold: 0.95           # planner's P(table empty) that ends the episode as goal
camera_noise: {depth_std_m: 0.002}  # the Kinect model's depth noise at 1 m
motion_timeout_s: 20.0         # simulated seconds a motion may run before it fails
retire_in_basket: true         # garments wholly in the basket leave the simulation (docs/twin.md)
paper_row: pomdp-3-partial     # the paper's Table III row it reproduces
