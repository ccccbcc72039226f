"""A Gymnasium agent behind the planner port, and in the unchanged tree on the fakes."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

from behaviors.episodes.episode import run_episode
from behaviors.episodes.wiring import task_model
from behaviors.executive.gym_agent import GymAgentPlanner
from behaviors.executive.tree import TreeConfig, build_tree
from planning.belief import update_with_floor
from planning.clothes import load_clothes_model
from planning.envs.tables import DEFAULT_MODEL
from tests.behaviors.fakes import FakePerception, FakeTwin

CLOTHES = load_clothes_model(DEFAULT_MODEL)
MOVE_R_TO_L, REMOVE_L, REMOVE_R = 0, 20, 21


class _Trained:
    """Stands in for a Stable-Baselines3 model: ``predict`` returns ``(action, state)``."""

    def __init__(self) -> None:
        self.seen: list[list[int]] = []

    def predict(self, observation: np.ndarray) -> tuple[np.ndarray, None]:
        assert observation.shape == (2,) and observation.dtype == np.int64
        self.seen.append(observation.tolist())
        left, right = observation.tolist()
        if left == 1:
            return np.array(REMOVE_L), None
        return np.array(REMOVE_R if right == 1 else MOVE_R_TO_L), None


def test_the_agent_sees_the_gym_observation_and_the_belief_is_bayes() -> None:
    trained = _Trained()
    planner = GymAgentPlanner(trained, CLOTHES.pomdp, name="sb3 stand-in")
    b0 = planner.initial_belief()
    b = planner.update(b0, None, CLOTHES.buckets.index(0, 3)).belief
    assert np.array_equal(b, b0)  # the prior is kept before the first action
    assert planner.action(b) == MOVE_R_TO_L and trained.seen == [[0, 3]]
    step = planner.update(b, MOVE_R_TO_L, CLOTHES.buckets.index(1, 2))
    expected, _ = update_with_floor(CLOTHES.pomdp, b, MOVE_R_TO_L, CLOTHES.buckets.index(1, 2))
    assert np.allclose(step.belief, expected)
    assert planner.action(step.belief) == REMOVE_L and trained.seen[-1] == [1, 2]


def test_a_callable_is_an_agent_too_and_a_bad_action_is_named() -> None:
    planner = GymAgentPlanner(lambda obs: int(obs[1]), CLOTHES.pomdp)
    planner.update(planner.initial_belief(), None, CLOTHES.buckets.index(0, 3))
    assert planner.action(planner.initial_belief()) == 3
    for bad, match in ((99, "not one of the model's 0..21"), (1.5, "one integer action")):
        wrong = GymAgentPlanner(lambda obs, value=bad: value, CLOTHES.pomdp, name="mine")
        with pytest.raises(ValueError, match=f"mine: .*{match}"):
            wrong.action(wrong.initial_belief())


def test_the_tree_runs_an_episode_on_the_agents_actions() -> None:
    trained = _Trained()
    twin = FakeTwin(right=2)  # every grasp catches one garment
    records: list[Any] = []
    summary = run_episode(
        build_tree(TreeConfig(goal_threshold=0.95, step_budget=8)),
        twin=twin,
        perception=FakePerception(),
        planner=GymAgentPlanner(trained, CLOTHES.pomdp),
        model=task_model(CLOTHES),
        on_step=records.append,
    )
    assert trained.seen[:3] == [[0, 2], [1, 1], [0, 1]]
    assert [r.action for r in records][:3] == [MOVE_R_TO_L, REMOVE_L, REMOVE_R]
    assert summary.garments_removed == 2 and summary.separated
