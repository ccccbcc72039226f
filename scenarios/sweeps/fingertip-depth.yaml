# Where planning pays: how far under the grasp point a shallow move's and the remove's
# fingertips reach, from the top layer only (0 m) to two layers down (0.024 m; the twin's
# garments lie ~0.012 m apart in a pile, twin/grasp_physics.py); the laundry world's own
# value is 0.012.  At each value: a model calibrated there, its policy, and every planner
# on the same 30 piles of 3 garments, total occlusion (clothsep sweep; docs/experiments.md).
name: fingertip-depth
description: "3 garments like laundry, total occlusion, fingertips reaching under the grasp point"
scenario: ../laundry-3-total.yaml
knob: [shallow_below_m, remove_below_m]
label: "fingertip depth under the grasp point (m), shallow moves and the remove"
values: [0.0, 0.006, 0.012, 0.018, 0.024]
planners: [pomdp, mdp, greedy, oracle]
episodes: 30
first_seed: 5001
calibration: {trials: 10, seed: 31, base: ../../models/twin.yaml}
solve_timeout_s: 120
