"""``clothsep/ClothesModel-v0`` vectorised: the same model, as arrays, with next-step autoreset."""

from __future__ import annotations

import gymnasium
import numpy as np
import pytest
from gymnasium.vector import AutoresetMode

from planning.envs import MODEL_ENV_ID
from planning.envs.model_env import ClothesModelEnv
from planning.envs.vector_env import ClothesModelVectorEnv
from tests.planning.frequencies import assert_frequencies


def test_make_vec_gives_the_native_vector_env() -> None:
    envs = gymnasium.make_vec(MODEL_ENV_ID, num_envs=8, step_budget=5)
    assert isinstance(envs, ClothesModelVectorEnv)
    assert envs.metadata["autoreset_mode"] is AutoresetMode.NEXT_STEP
    assert envs.single_observation_space == gymnasium.spaces.MultiDiscrete([5, 5])
    assert envs.observation_space.shape == (8, 2)
    assert envs.action_space == gymnasium.spaces.MultiDiscrete([22] * 8)
    obs, infos = envs.reset(seed=0)
    assert obs in envs.observation_space
    assert infos["truth"].shape == (8, 2) and infos["_truth"].all()


def test_one_step_follows_the_models_arrays() -> None:
    envs = ClothesModelVectorEnv(num_envs=20_000)
    pomdp = envs.model.pomdp
    size = envs.model.buckets.size
    action = envs.model.action_index("remove R")
    _, before = envs.reset(seed=2)
    seen, rewards, _, _, after = envs.step(np.full(envs.num_envs, action))
    s0 = size * before["truth"][:, 0] + before["truth"][:, 1]
    s1 = size * after["truth"][:, 0] + after["truth"][:, 1]
    o = size * seen[:, 0] + seen[:, 1]
    assert_frequencies(s0, pomdp.initial_belief)
    for s in np.flatnonzero(pomdp.initial_belief):
        mine = s0 == s
        assert_frequencies(s1[mine], pomdp.transition[action, s])
        spread = rewards[mine].std()
        assert abs(rewards[mine].mean() - pomdp.reward[action, s]) <= 5 * spread / np.sqrt(
            mine.sum()
        )
    for s in np.unique(s1):
        assert_frequencies(o[s1 == s], pomdp.observation[action, s])


def test_an_ended_episode_restarts_on_the_next_step() -> None:
    envs = ClothesModelVectorEnv(num_envs=64, step_budget=3)
    b0_support = set(np.flatnonzero(envs.model.pomdp.initial_belief))
    size = envs.model.buckets.size
    rng = np.random.default_rng(1)
    envs.reset(seed=1)
    done = np.zeros(64, dtype=bool)
    steps = np.zeros(64, dtype=int)
    for _ in range(20):
        obs, rewards, terminated, truncated, infos = envs.step(rng.integers(22, size=64))
        truth = size * infos["truth"][:, 0] + infos["truth"][:, 1]
        # restarted: reward 0, neither flag, a state b0 gives
        assert np.all(rewards[done] == 0.0)
        assert not terminated[done].any() and not truncated[done].any()
        assert set(truth[done]) <= b0_support
        steps = np.where(done, 0, steps + 1)
        assert np.array_equal(truncated, steps >= 3)
        assert np.all(terminated[truth == 0] | done[truth == 0])
        assert obs in envs.observation_space
        done = terminated | truncated


def test_a_seed_gives_the_same_batch() -> None:
    def run(seed: int) -> list[np.ndarray]:
        envs = ClothesModelVectorEnv(num_envs=16)
        obs, _ = envs.reset(seed=seed)
        out = [obs]
        for a in [3, 21, 20, 13, 21, 21]:
            obs, rewards, terminated, truncated, _ = envs.step(np.full(16, a))
            out += [obs, rewards, terminated, truncated]
        return out

    assert all(np.array_equal(x, y) for x, y in zip(run(9), run(9), strict=True))
    assert not all(np.array_equal(x, y) for x, y in zip(run(9), run(10), strict=True))


def test_the_vector_env_and_the_single_one_agree_on_the_return() -> None:
    """The same policy (always the right area's deep move, then removes) on both forms."""
    single = ClothesModelEnv(step_budget=10)
    envs = ClothesModelVectorEnv(num_envs=4000, step_budget=10)
    plan = [0, 20, 21, 20, 21, 20, 21, 20, 21, 20]
    single.reset(seed=3)
    returns = []
    for _ in range(4000):
        single.reset()
        total = 0.0
        for a in plan:
            _, reward, terminated, truncated, _ = single.step(a)
            total += reward
            if terminated or truncated:
                break
        returns.append(total)
    envs.reset(seed=3)
    totals = np.zeros(4000)
    alive = np.ones(4000, dtype=bool)
    for a in plan:
        _, rewards, terminated, truncated, _ = envs.step(np.full(4000, a))
        totals += np.where(alive, rewards, 0.0)
        alive &= ~(terminated | truncated)
    spread = np.hypot(np.std(returns), totals.std()) / np.sqrt(4000)
    assert abs(np.mean(returns) - totals.mean()) <= 5 * spread


def test_refuses_bad_actions() -> None:
    envs = ClothesModelVectorEnv(num_envs=4)
    with pytest.raises(RuntimeError, match="reset"):
        envs.step(np.zeros(4, dtype=int))
    envs.reset(seed=0)
    with pytest.raises(ValueError, match=r"4 integers in 0\.\.21"):
        envs.step(np.array([0, 1, 22, 0]))
    with pytest.raises(ValueError, match="4 integers"):
        envs.step(np.zeros(3, dtype=int))
    with pytest.raises(ValueError, match="num_envs"):
        ClothesModelVectorEnv(num_envs=0)
