"""The executive's planners as gymnasium agents."""

from __future__ import annotations

import gymnasium
import numpy as np
import pytest

import behaviors.envs  # noqa: F401  (registers the ids)
from behaviors.envs.agent import PlannerAgent
from behaviors.episodes.scenario import PROJECT_ROOT, SCENARIO_DIR
from planning.buckets import PAPER_BUCKETS
from tests.behaviors.fakes import ScriptedPlanner


def test_the_agent_updates_stops_and_plans_as_the_tree_does() -> None:
    planner = ScriptedPlanner([7, 20])  # its belief: one-hot on the last observation
    agent = PlannerAgent(planner, PAPER_BUCKETS, goal_threshold=0.95)
    assert agent.act(np.array([0, 2])) == 7
    assert agent.act((1, 1)) == 20
    assert agent.act((0, 0)) is None  # P(empty table) = 1: it believes it is done
    assert planner.updates == [(None, 2), (7, 6), (20, 0)]  # the first update: no action yet
    agent.reset()
    assert agent.act((0, 3)) == 0 and planner.updates[-1] == (None, 3)


def test_a_scenarios_agent_is_its_planner() -> None:
    assert PlannerAgent.for_scenario(SCENARIO_DIR / "ci-2-partial.yaml").planner.name == "pomdp"
    mdp = PlannerAgent.for_scenario(SCENARIO_DIR / "paper-3-partial-mdp.yaml")
    assert mdp.planner.name == "mdp" and mdp.goal_threshold == 0.95
    with pytest.raises(ValueError, match="planner stream"):
        PlannerAgent.for_scenario(SCENARIO_DIR / "random-5.yaml")


def _separated(agent: PlannerAgent | None, model: str, episodes: int) -> float:
    """The share of episodes that end at the empty table (an agent of None acts at random)."""
    env = gymnasium.make("clothsep/ClothesModel-v0", model=PROJECT_ROOT / model)
    rng = np.random.default_rng(0)
    env.reset(seed=0)
    separated = 0
    for _ in range(episodes):
        obs, info = env.reset()
        if agent is not None:
            agent.reset()
        while True:
            action = int(rng.integers(22)) if agent is None else agent.act(obs)
            if action is None:
                break
            obs, _, terminated, truncated, info = env.step(action)
            if terminated or truncated:
                break
        separated += info["truth"] == (0, 0)
    return separated / episodes


# the laundry world's model (twin) is the hardest: its removes on a pile take two or more
# in a third to five sixths of trials and it sees a pile of three as three in 41 %
@pytest.mark.parametrize(("name", "least"), [("twin", 0.9), ("twin-clean", 0.95), ("paper", 0.95)])
def test_the_bundled_policies_separate_the_models_piles(name: str, least: float) -> None:
    model, policy = PROJECT_ROOT / f"models/{name}.yaml", PROJECT_ROOT / f"models/{name}.policy"
    assert _separated(PlannerAgent.for_policy(model, policy), f"models/{name}.yaml", 300) >= least
    assert _separated(None, f"models/{name}.yaml", 300) <= 0.7
