"""``clothsep/Twin-v0`` on the real twin, the small scenario (two garments): gymnasium's
checker, and the env driven by the scenario's planner against ``clothsep run``'s log."""

from __future__ import annotations

import json
import subprocess
import sys
import warnings
from pathlib import Path
from typing import Any

import gymnasium
import pytest
from gymnasium.utils.env_checker import check_env

import behaviors.envs  # noqa: F401  (registers the ids)
from behaviors.envs.agent import PlannerAgent
from behaviors.episodes.scenario import SCENARIO_DIR
from planning.buckets import PAPER_BUCKETS

CI = SCENARIO_DIR / "ci-2-partial.yaml"
#: Not the scenario's own seed (3): ``--seed`` and ``reset(seed=...)`` both override it.
SEED = 4


@pytest.mark.slow
@pytest.mark.physics
def test_passes_gymnasiums_checker_without_a_warning() -> None:
    env = gymnasium.make("clothsep/Twin-v0", scenario=CI)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_env(env.unwrapped)
    env.close()
    assert [str(w.message) for w in caught] == []


def _plain(value: Any) -> Any:
    """As the episode log writes it (tuples as lists)."""
    return json.loads(json.dumps(value))


@pytest.mark.slow
@pytest.mark.physics
def test_driven_by_the_scenarios_planner_it_is_clothsep_run(tmp_path: Path) -> None:
    """The same actions, observations, rewards and ground truth, and the same physics: every
    grasp point and physics-step count of the log, to the last bit."""
    log = tmp_path / "run.jsonl"
    command = [sys.executable, "-m", "behaviors.cli", "run", str(CI), "--seed", str(SEED)]
    run = subprocess.run(
        [*command, "--quiet", "--log", str(log)], capture_output=True, text=True, timeout=1200
    )
    assert run.returncode == 0, run.stderr[-2000:]
    lines = [json.loads(line) for line in log.read_text().splitlines()]
    start, steps = lines[1], [line for line in lines if line["type"] == "step"]
    assert start["type"] == "start" and steps[-1]["outcome"] is not None

    env = gymnasium.make("clothsep/Twin-v0", scenario=CI, render_frames=True)
    agent = PlannerAgent.for_scenario(CI)
    obs, info = env.reset(seed=SEED)
    assert _plain(info["truth"]) == start["truth"]
    ended = False
    for logged in steps:
        assert obs in env.observation_space
        assert list(obs["seen"]) == list(PAPER_BUCKETS.pair(logged["observation"]))
        action = agent.act(obs["seen"])
        assert action == logged["action"]
        if action is None:  # the planner believes the table empty: the run's goal
            break
        assert not ended, "the env ended its episode before the run did"
        obs, reward, terminated, truncated, info = env.step(action)
        assert reward == logged["reward"]
        assert _plain(info["truth"]) == logged["truth"]
        assert info["removed"] == logged["removed"]
        assert info["sim_steps"] == logged["sim_steps"]
        assert _plain(info["grasp_point"]) == logged["grasp_point"]
        assert info["action_name"] == logged["action_name"]
        ended = terminated or truncated
    assert ended and steps[-1]["outcome"] == "goal"  # the table emptied: both stopped there
    env.close()
