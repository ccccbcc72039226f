"""``clothsep/ClothesModel-v0``: the clothes POMDP as a gymnasium environment.

The environment must be the model: its draws follow the model's arrays, its
episodes end where the model says, and bad files are refused naming the field.
"""

from __future__ import annotations

import warnings
from pathlib import Path

import gymnasium
import numpy as np
import pytest
import yaml
from gymnasium.utils.env_checker import check_env

from planning.envs import MODEL_ENV_ID
from planning.envs.model_env import ClothesModelEnv
from planning.envs.tables import DEFAULT_MODEL
from planning.errors import PlanningInputError
from tests.planning.frequencies import assert_frequencies

MODELS = Path(__file__).resolve().parents[2] / "models"


@pytest.fixture(scope="module")
def env() -> ClothesModelEnv:
    made = gymnasium.make(MODEL_ENV_ID).unwrapped
    assert isinstance(made, ClothesModelEnv)
    return made


def test_passes_gymnasiums_checker_without_a_warning() -> None:
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_env(gymnasium.make(MODEL_ENV_ID).unwrapped)
    assert [str(w.message) for w in caught] == []


def test_spaces_follow_the_model() -> None:
    paper = gymnasium.make(MODEL_ENV_ID, model=MODELS / "paper.yaml")
    assert paper.action_space == gymnasium.spaces.Discrete(22)
    assert paper.observation_space == gymnasium.spaces.MultiDiscrete([5, 5])
    k8 = gymnasium.make(MODEL_ENV_ID, model=MODELS / "synthetic-k8.yaml")
    assert k8.observation_space == gymnasium.spaces.MultiDiscrete([10, 10])
    assert ClothesModelEnv().model.statistics.path == str(DEFAULT_MODEL)


def _one_step_samples(
    env: ClothesModelEnv, action: int, episodes: int
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """``(s0, s1, seen after, reward)`` of ``episodes`` one-step episodes (state indices)."""
    size = env.model.buckets.size
    rows = []
    env.reset(seed=11)
    for _ in range(episodes):
        _, info = env.reset()
        seen, reward, _, _, after = env.step(action)
        rows.append(
            (
                size * info["truth"][0] + info["truth"][1],
                size * after["truth"][0] + after["truth"][1],
                size * int(seen[0]) + int(seen[1]),
                reward,
            )
        )
    s0, s1, seen, reward = (np.array(column) for column in zip(*rows, strict=True))
    return s0, s1, seen, reward


@pytest.mark.parametrize("name", ["remove R", "move R->L highest deep/config-1"])
def test_draws_follow_the_models_arrays(env: ClothesModelEnv, name: str) -> None:
    pomdp = env.model.pomdp
    action = env.model.action_index(name)
    s0, s1, seen, reward = _one_step_samples(env, action, 12_000)
    assert_frequencies(s0, pomdp.initial_belief)
    for s in np.flatnonzero(pomdp.initial_belief):
        mine = s0 == s
        assert_frequencies(s1[mine], pomdp.transition[action, s])
        expected, spread = pomdp.reward[action, s], reward[mine].std()
        assert abs(reward[mine].mean() - expected) <= 5 * spread / np.sqrt(mine.sum()) + 1e-9
    for s in np.unique(s1):
        assert_frequencies(seen[s1 == s], pomdp.observation[action, s])


def test_episodes_end_where_the_model_says(env: ClothesModelEnv) -> None:
    rng = np.random.default_rng(3)
    env.reset(seed=5)
    ends = {"empty": 0, "several": 0, "budget": 0}
    for _ in range(400):
        obs, _ = env.reset()
        for step in range(1, env.step_budget + 1):
            obs, reward, terminated, truncated, info = env.step(int(rng.integers(22)))
            assert obs in env.observation_space
            several = info["outcome"] == "remove_several"
            assert (reward == -100.0) == several
            assert terminated == (info["truth"] == (0, 0) or several)
            assert truncated == (step == env.step_budget)
            if terminated or truncated:
                end = "empty" if info["truth"] == (0, 0) else "several" if several else "budget"
                ends[end] += 1
                break
    assert all(count > 0 for count in ends.values()), ends
    with pytest.raises(RuntimeError, match="reset"):
        env.step(0)


def test_a_seed_gives_one_episode() -> None:
    def episode(seed: int) -> list[tuple[int, ...]]:
        env = ClothesModelEnv(step_budget=30)
        obs, _ = env.reset(seed=seed)
        out = [tuple(obs)]
        for a in [3, 3, 13, 21, 20, 21, 20, 3, 21] * 3:
            obs, reward, terminated, truncated, info = env.step(a)
            out.append((*obs, reward, *info["truth"]))
            if terminated or truncated:
                break
        return out

    assert episode(4) == episode(4)
    assert len({tuple(episode(seed)) for seed in range(8)}) > 1


def test_refuses_bad_actions_and_budgets(env: ClothesModelEnv) -> None:
    env.reset(seed=0)
    with pytest.raises(ValueError, match=r"action: expected 0\.\.21"):
        env.step(22)
    with pytest.raises(ValueError, match="step_budget"):
        ClothesModelEnv(step_budget=0)


def test_a_bad_model_file_is_named_with_its_field(tmp_path: Path) -> None:
    with pytest.raises(PlanningInputError, match=r"no-such\.yaml"):
        gymnasium.make(MODEL_ENV_ID, model=tmp_path / "no-such.yaml")
    data = yaml.safe_load((MODELS / "paper.yaml").read_text())
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump({**data, "discount": 1.5}))
    with pytest.raises(PlanningInputError, match=r"bad\.yaml.*discount"):
        ClothesModelEnv(bad)
    starts_empty = tmp_path / "starts-empty.yaml"
    belief = {"left": [1.0, 0, 0, 0, 0], "right": [0.5, 0.5, 0, 0, 0]}
    starts_empty.write_text(yaml.safe_dump({**data, "initial_belief": belief}))
    with pytest.raises(PlanningInputError, match=r"starts-empty\.yaml: initial_belief: .*empty"):
        ClothesModelEnv(starts_empty)
