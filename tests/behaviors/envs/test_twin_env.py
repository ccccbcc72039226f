"""``clothsep/Twin-v0`` on scripted worlds: every way an episode ends, seen through gymnasium.

Each episode runs in its own process (``behaviors.episodes.remote``), as with
the real twin; only the parts are fakes (``fake_worlds``), so these take
seconds.  The real twin's episodes are in ``test_twin_env_physics.py``.
"""

from __future__ import annotations

from pathlib import Path

import gymnasium
import numpy as np
import pytest
import yaml

import behaviors.envs
from behaviors.envs.twin_env import FRAME_SHAPE, TwinEnv, TwinEnvError
from behaviors.episodes.scenario import SCENARIO_DIR
from behaviors.errors import ExecutiveInputError
from planning.errors import PlanningInputError

CI = SCENARIO_DIR / "ci-2-partial.yaml"  # two garments, the paper's model, budget 12
MOVE_R, REMOVE_L, REMOVE_R = 3, 20, 21  # the paper's action numbers


def _world(name: str) -> type[TwinEnv]:
    return type(name, (TwinEnv,), {"builder": f"tests.behaviors.envs.fake_worlds:{name}"})


def test_registered_as_clothsep_twin() -> None:
    assert behaviors.envs.TWIN_ENV_ID == "clothsep/Twin-v0"
    env = gymnasium.make("clothsep/Twin-v0", scenario=CI)
    assert isinstance(env.unwrapped, TwinEnv)
    assert env.action_space == gymnasium.spaces.Discrete(22)
    assert env.observation_space == gymnasium.spaces.Dict(
        {"seen": gymnasium.spaces.MultiDiscrete([5, 5])}
    )
    framed = TwinEnv(CI, render_frames=True).observation_space
    assert framed["color"].shape == (*FRAME_SHAPE, 3) and framed["color"].dtype == np.uint8
    assert framed["depth"].shape == FRAME_SHAPE and framed["depth"].dtype == np.float32


def test_the_frame_shape_is_the_twin_cameras() -> None:
    from twin.camera import KINECT

    assert (KINECT.height, KINECT.width) == FRAME_SHAPE


def test_separating_one_at_a_time_ends_at_the_empty_table() -> None:
    env = _world("one_at_a_time")(CI)
    obs, info = env.reset(seed=3)
    assert obs["seen"].tolist() == [0, 2] and obs in env.observation_space
    assert info["truth"] == {
        "left": 0,
        "right": 2,
        "basket": 0,
        "elsewhere": 0,
        "stray": 0,
        "places": (),
    }
    obs, reward, terminated, truncated, info = env.step(MOVE_R)
    assert (obs["seen"].tolist(), reward, terminated, truncated) == ([1, 1], -1.0, False, False)
    assert info["action_name"] == "move R->L highest shallow/config-1"
    assert info["sim_steps"] > 0 and info["outcome"] is None
    obs, reward, terminated, _, info = env.step(REMOVE_L)
    assert (obs["seen"].tolist(), reward, terminated, info["removed"]) == ([0, 1], 1.0, False, 1)
    obs, reward, terminated, truncated, info = env.step(REMOVE_R)
    assert (obs["seen"].tolist(), reward, terminated, truncated) == ([0, 0], 5.0, True, False)
    assert info["truth"]["basket"] == 2 and info["outcome"] is None
    with pytest.raises(RuntimeError, match="reset"):
        env.step(REMOVE_R)
    obs, _ = env.reset(seed=3)  # a new episode, a new process
    assert obs["seen"].tolist() == [0, 2]
    env.close()


def test_a_remove_taking_two_terminates_and_the_scene_is_seen_again() -> None:
    env = _world("takes_two")(CI)
    env.reset(seed=1)
    obs, reward, terminated, truncated, info = env.step(REMOVE_R)
    assert (reward, terminated, truncated) == (-100.0, True, False)
    assert info["outcome"] == "failed" and info["removed"] == 2
    assert obs["seen"].tolist() == [0, 0]  # perceived after the remove: both in the basket


def test_the_budget_truncates() -> None:
    env = _world("one_at_a_time")(CI, step_budget=2)
    env.reset(seed=1)
    *_, truncated, info = env.step(MOVE_R)
    assert not truncated
    obs, reward, terminated, truncated, info = env.step(MOVE_R)
    assert (terminated, truncated, info["outcome"]) == (False, True, "truncated")
    assert info["reason"] == "step budget of 2 actions used up"
    assert obs["seen"].tolist() == [2, 0] and reward == -1.0  # seen after the 2nd move


def test_a_physics_fault_truncates_on_the_last_observation() -> None:
    env = _world("faults")(CI)
    first, _ = env.reset(seed=1)
    obs, reward, terminated, truncated, info = env.step(MOVE_R)
    assert (reward, terminated, truncated, info["outcome"]) == (-1.0, False, True, "aborted")
    assert "fake_watchdog" in info["reason"]
    assert obs["seen"].tolist() == first["seen"].tolist()


def test_a_seed_gives_one_episode() -> None:
    def episode(env: TwinEnv, seed: int) -> list[object]:
        obs, _ = env.reset(seed=seed)
        out: list[object] = [obs["seen"].tolist()]
        for _ in range(6):
            obs, reward, terminated, truncated, info = env.step(REMOVE_R)
            out.append((obs["seen"].tolist(), reward, info["truth"]))
            if terminated or truncated:
                break
        return out

    env = _world("seeded")(CI)
    runs = [episode(env, seed) for seed in (5, 5, 6, 7, 8)]
    assert runs[0] == runs[1]
    assert any(run != runs[0] for run in runs[2:])
    env.close()


def test_a_scene_that_cannot_be_built_or_a_crash_is_one_error() -> None:
    with pytest.raises(TwinEnvError, match=r"ci-2-partial\.yaml: seed 4: no episode .*settle"):
        _world("unbuildable")(CI).reset(seed=4)
    with pytest.raises(TwinEnvError, match="a scripted bug"):
        _world("crashes")(CI).reset(seed=4)


def test_bad_files_are_named_with_their_field(tmp_path: Path) -> None:
    with pytest.raises(ExecutiveInputError, match=r"no-such\.yaml: no such scenario file"):
        gymnasium.make("clothsep/Twin-v0", scenario=tmp_path / "no-such.yaml")
    data = yaml.safe_load(CI.read_text())
    data["model"], data["policy"] = str(CI.parent / data["model"]), str(CI.parent / data["policy"])
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump({**data, "step_budget": 0}))
    with pytest.raises(ExecutiveInputError, match=r"bad\.yaml: step_budget"):
        TwinEnv(bad)
    model = tmp_path / "model.yaml"
    statistics = yaml.safe_load(Path(data["model"]).read_text())
    model.write_text(yaml.safe_dump({**statistics, "discount": 2}))
    bad.write_text(yaml.safe_dump({**data, "model": str(model)}))
    with pytest.raises(PlanningInputError, match=r"model\.yaml.*discount"):
        TwinEnv(bad)
    with pytest.raises(ExecutiveInputError, match="step_budget"):
        TwinEnv(CI, step_budget=-1)
