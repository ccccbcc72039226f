"""pomdp-py's POMCP and POUCT on the model's tables: legal, sensible, reproducible under a seed."""

from __future__ import annotations

import random

import numpy as np
import pytest

from planning.clothes import EMPTY, load_clothes_model
from planning.envs.tables import DEFAULT_MODEL
from planning.model import POMDP
from planning.online.planner import OnlinePlanner
from planning.online.settings import SearchSettings

ALGORITHMS = ("pomcp", "pouct")


def _tiger() -> POMDP:
    """Tiger that ends: listen (-1, right 85 %), open a door: +10 (no tiger), -100 (tiger)."""
    stay = np.eye(3)
    done = np.array([[0.0, 0.0, 1.0]] * 3)
    listen = np.array([[0.85, 0.15], [0.15, 0.85], [0.5, 0.5]])
    return POMDP(
        states=("tiger-left", "tiger-right", "done"),
        actions=("listen", "open-left", "open-right"),
        observations=("hear-left", "hear-right"),
        transition=np.array([stay, done, done]),
        observation=np.array([listen, np.full((3, 2), 0.5), np.full((3, 2), 0.5)]),
        reward=np.array([[-1.0, -1.0, 0.0], [-100.0, 10.0, 0.0], [10.0, -100.0, 0.0]]),
        discount=0.95,
        initial_belief=np.array([0.5, 0.5, 0.0]),
        terminal=np.array([False, False, True]),
    )


@pytest.fixture(scope="module")
def clothes_pomdp() -> POMDP:
    return load_clothes_model(DEFAULT_MODEL).pomdp


def _episode(pomdp: POMDP, algorithm: str, seed: int, steps: int = 4) -> list[object]:
    """A scripted episode (always seeing three on the right): actions, beliefs and notes."""
    planner = OnlinePlanner(
        pomdp, algorithm, SearchSettings(simulations=60, particles=200), np.random.default_rng(seed)
    )
    trace: list[object] = []
    belief, _ = planner.update(planner.initial_belief(), None, 3)
    for _ in range(steps):
        action = planner.action(belief)
        belief, note = planner.update(belief, action, 3)
        trace += [action, belief.tolist(), note]
    return trace


@pytest.mark.parametrize("algorithm", ALGORITHMS)
def test_it_picks_the_models_actions_and_keeps_a_belief(
    clothes_pomdp: POMDP, algorithm: str
) -> None:
    trace = _episode(clothes_pomdp, algorithm, seed=3)
    for action, belief in zip(trace[0::3], trace[1::3], strict=True):
        assert isinstance(action, int) and 0 <= action < clothes_pomdp.n_actions
        assert np.isclose(sum(belief), 1.0) and min(belief) >= 0.0  # type: ignore[arg-type]


@pytest.mark.parametrize("algorithm", ALGORITHMS)
def test_the_same_seed_gives_the_same_episode_whatever_the_global_random(
    clothes_pomdp: POMDP, algorithm: str
) -> None:
    random.seed(1)
    first = _episode(clothes_pomdp, algorithm, seed=5)
    random.seed(2)  # pomdp-py's draws come from the planner's stream, not from this
    state = random.getstate()
    again = _episode(clothes_pomdp, algorithm, seed=5)
    assert random.getstate() == state  # the global generator is put back as it was
    assert again == first


@pytest.mark.parametrize("algorithm", ALGORITHMS)
def test_it_listens_when_unsure_and_opens_the_safe_door_when_sure(algorithm: str) -> None:
    pomdp = _tiger()
    settings = SearchSettings(simulations=500, max_depth=10)
    planner = OnlinePlanner(pomdp, algorithm, settings, np.random.default_rng(0))
    assert planner.action(planner.initial_belief()) == 0  # 50/50: opening is worth -45
    if algorithm == "pouct":  # POUCT searches from the belief it is given (a new tree each)
        planner.initial_belief()
        assert planner.action(np.array([1.0, 0.0, 0.0])) == 2
        planner.initial_belief()
        assert planner.action(np.array([0.0, 1.0, 0.0])) == 1


def test_pomcp_redraws_its_particles_after_an_observation_it_never_simulated(
    clothes_pomdp: POMDP,
) -> None:
    planner = OnlinePlanner(
        clothes_pomdp,
        "pomcp",
        SearchSettings(simulations=2, particles=50),
        np.random.default_rng(0),
    )
    b0 = planner.initial_belief()
    action = planner.action(b0)
    unseen = 24  # seen >3 left and >3 right: no particle starts with garments on the left
    belief, note = planner.update(b0, action, unseen)
    assert note.startswith("particle deprivation: particles redrawn from the Bayes update")
    assert np.isclose(belief.sum(), 1.0) and belief[EMPTY] < 1.0
    assert 0 <= planner.action(belief) < clothes_pomdp.n_actions  # a new tree


def test_a_budget_is_simulations_or_seconds_never_both() -> None:
    assert SearchSettings().reproducible
    assert not SearchSettings(simulations=0, seconds=0.5).reproducible
    for simulations, seconds in ((0, 0.0), (10, 1.0)):
        with pytest.raises(ValueError, match="exactly one of simulations and seconds"):
            SearchSettings(simulations=simulations, seconds=seconds)
    with pytest.raises(ValueError, match="rollout"):
        SearchSettings(rollout="greedy")  # type: ignore[arg-type]


def test_an_mdp_rollout_is_a_choice(clothes_pomdp: POMDP) -> None:
    planner = OnlinePlanner(
        clothes_pomdp,
        "pouct",
        SearchSettings(simulations=50, rollout="mdp"),
        np.random.default_rng(0),
    )
    assert 0 <= planner.action(planner.initial_belief()) < clothes_pomdp.n_actions
    assert planner.last_simulations == 50
