"""The POMDP planner that counts its actions left, on the bundled paper model."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from behaviors.executive.planners import DeadlinePlanner
from planning.clothes import load_clothes_model
from planning.policy_files import read_policy

MODELS = Path(__file__).resolve().parents[3] / "models"


def _planner(step_budget: int, actions_left: int, seed: int = 1) -> DeadlinePlanner:
    clothes = load_clothes_model(MODELS / "paper.yaml")
    policy = read_policy(MODELS / "paper.policy", clothes.pomdp)
    return DeadlinePlanner(
        clothes, policy, step_budget, 0.95, actions_left, 300, np.random.default_rng(seed)
    )


def test_before_its_last_actions_it_is_the_policy_and_draws_nothing() -> None:
    planner = _planner(step_budget=10, actions_left=3)
    state = planner.rng.bit_generator.state
    belief = planner.initial_belief()
    for observation in range(6):
        assert planner.action(belief) == planner.policy.action(belief)
        belief = planner.update(belief, planner.action(belief), observation).belief
    assert planner.taken == 6 and planner.last_choice is None
    assert planner.rng.bit_generator.state == state


def test_in_its_last_actions_it_removes_a_garment_it_is_sure_is_alone() -> None:
    planner = _planner(step_budget=5, actions_left=2)
    clothes = load_clothes_model(MODELS / "paper.yaml")
    belief = np.zeros(clothes.pomdp.n_states)
    belief[clothes.pomdp.states.index("L0-R1")] = 1.0
    planner.taken = 4  # one action left
    assert planner.action(belief) == clothes.action_index("remove R")
    assert planner.last_choice is not None
    assert planner.last_choice.success[clothes.action_index("remove R")] > 0.5
