"""Rollouts that count the actions left (planning/deadline.py), on the bundled paper model."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from planning.clothes import ClothesModel, load_clothes_model
from planning.deadline import DeadlineChoice, RolloutTables, best_within, success_within
from planning.policy import AlphaVectorPolicy
from planning.policy_files import read_policy

MODELS = Path(__file__).resolve().parents[2] / "models"


@pytest.fixture(scope="module")
def paper() -> tuple[ClothesModel, AlphaVectorPolicy, RolloutTables]:
    clothes = load_clothes_model(MODELS / "paper.yaml")
    policy = read_policy(MODELS / "paper.policy", clothes.pomdp)
    return clothes, policy, RolloutTables.of(clothes)


def _sure(clothes: ClothesModel, state: str) -> np.ndarray:
    belief = np.zeros(clothes.pomdp.n_states)
    belief[clothes.pomdp.states.index(state)] = 1.0
    return belief


def _choose_when_sure(
    paper: tuple[ClothesModel, AlphaVectorPolicy, RolloutTables],
    state: str,
    rollouts: int,
    seed: int,
) -> DeadlineChoice:
    """best_within with one action left and the belief sure of ``state``."""
    clothes, policy, tables = paper
    return best_within(
        tables, policy, _sure(clothes, state), 1, rollouts, 0.95, np.random.default_rng(seed)
    )


def test_with_one_action_left_only_a_remove_of_the_lone_garment_can_succeed(
    paper: tuple[ClothesModel, AlphaVectorPolicy, RolloutTables],
) -> None:
    clothes = paper[0]
    choice = _choose_when_sure(paper, "L0-R1", 400, 3)
    remove_right = clothes.action_index("remove R")
    assert choice.action == remove_right
    moves = [a for a, spec in enumerate(clothes.actions) if spec.name.startswith("move")]
    assert all(choice.success[a] == 0.0 for a in moves)
    # a remove of one garment takes exactly it with the grasp table's probability; the
    # table is then empty and seen empty, so the goal follows
    taken_one = clothes.grasp[remove_right][1, 1]
    assert choice.success[remove_right] == pytest.approx(taken_one, abs=0.08)


def test_no_action_can_separate_two_areas_of_one_garment_each_in_one_action(
    paper: tuple[ClothesModel, AlphaVectorPolicy, RolloutTables],
) -> None:
    choice = _choose_when_sure(paper, "L1-R1", 200, 4)
    assert choice.success.max() == 0.0
    assert choice.action == choice.policy_action  # nothing beats the policy: its action stays


def test_more_actions_left_never_make_the_policy_less_likely_to_succeed(
    paper: tuple[ClothesModel, AlphaVectorPolicy, RolloutTables],
) -> None:
    clothes, policy, tables = paper
    belief = np.asarray(clothes.pomdp.initial_belief, dtype=np.float64)
    rng = np.random.default_rng(5)
    n = 400
    cdf = np.cumsum(belief)
    states = np.searchsorted(cdf, rng.random(n) * cdf[-1], side="right").astype(np.intp)
    draws = rng.random((n, 30, 2))
    first = policy.action(belief)
    # the same draws, cut at more and more actions: a rollout that succeeded in t
    # actions succeeds in t + 1 as well
    rates = [
        success_within(tables, policy, states, belief, first, draws[:, :t], 0.95)
        for t in (2, 5, 10, 30)
    ]
    assert rates == sorted(rates) and rates[0] < rates[-1]
    assert rates[0] >= 0.0 and rates[-1] <= 1.0


def test_the_same_draws_give_the_same_choice(
    paper: tuple[ClothesModel, AlphaVectorPolicy, RolloutTables],
) -> None:
    clothes, policy, tables = paper
    belief = np.asarray(clothes.pomdp.initial_belief, dtype=np.float64)
    one = best_within(tables, policy, belief, 4, 300, 0.95, np.random.default_rng(9))
    two = best_within(tables, policy, belief, 4, 300, 0.95, np.random.default_rng(9))
    assert one.action == two.action and np.array_equal(one.success, two.success)
