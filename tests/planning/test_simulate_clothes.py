"""The clothes world with exact garment counts: Table III columns from seeded episodes."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from planning.clothes import ClothesModel, load_clothes_model
from planning.policy_files import read_policy
from planning.simulate import BeliefAgent, simulate_clothes
from planning.solver.baselines import mdp_baseline

PAPER = Path(__file__).resolve().parents[2] / "models" / "paper.yaml"


@pytest.fixture(scope="module")
def clothes():  # type: ignore[no-untyped-def]
    return load_clothes_model(PAPER)


def test_episodes_are_seeded_and_counted(clothes) -> None:  # type: ignore[no-untyped-def]
    agent = mdp_baseline(clothes.pomdp)
    a = simulate_clothes(clothes, agent, 3, 60, seed=5)
    b = simulate_clothes(clothes, agent, 3, 60, seed=5)
    assert np.array_equal(a.returns, b.returns) and np.array_equal(a.actions, b.actions)
    assert np.all(a.goal | a.failed | (a.actions == 100))
    assert not np.any(a.goal & a.failed)
    # A goal needs at least one removal per garment.
    assert np.all(a.actions[a.goal] >= 3)
    row = a.table_iii()
    assert 0.0 <= row["goal_reached_percent"] <= 100.0
    assert row["actions_used_percent"] == pytest.approx(100.0 * a.used.mean())


def test_pomdp_policy_beats_the_trusting_mdp_with_five_garments(clothes) -> None:  # type: ignore[no-untyped-def]
    model = clothes.pomdp
    policy = read_policy(PAPER.with_suffix(".policy"), model)  # the bundled policy
    pomdp = simulate_clothes(clothes, BeliefAgent(model, policy), 5, 200, seed=1).table_iii()
    mdp = simulate_clothes(clothes, mdp_baseline(model), 5, 200, seed=1).table_iii()
    assert pomdp["goal_reached_percent"] > mdp["goal_reached_percent"]
    assert pomdp["discounted_return_mean"] > mdp["discounted_return_mean"]
    assert pomdp["first_removal_step_mean"] >= 1.0


def test_cap_eight_world_with_more_garments_than_the_cap(k8: ClothesModel) -> None:
    agent = mdp_baseline(k8.pomdp)
    a = simulate_clothes(k8, agent, 11, 30, seed=1)  # 11 garments: the POMDP sees >8
    b = simulate_clothes(k8, agent, 11, 30, seed=1)
    assert np.array_equal(a.returns, b.returns) and np.array_equal(a.actions, b.actions)
    assert np.all(a.goal | a.failed | (a.actions == 100)) and not np.any(a.goal & a.failed)
    assert np.all(a.actions[a.goal] >= 11)
    assert a.table_iii()["garments"] == 11.0
