"""``clothsep/Twin-v0``: the digital twin behind the clothes model's action space.

Each ``reset`` starts the scenario's episode in a fresh process
(:mod:`behaviors.episodes.remote`), seeded and run exactly as ``clothsep run
SCENARIO --seed SEED`` runs it: the same seed streams, parts, tree, leaves
and motions, so driven by the scenario's own planner as the agent
(:class:`behaviors.envs.agent.PlannerAgent`) it makes the same actions,
observations and ground truth, step for step.  A fresh process per episode:
the twin is bit-reproducible only for the first scene a process builds.

- action: ``Discrete(A)``, the scenario model's actions, carried out by the
  executive's motions (grasp, lift, leave, settle);
- observation: a ``Dict`` with ``"seen"``, ``(2,)`` int64 in
  ``MultiDiscrete([K + 2, K + 2])`` — the garment-count buckets perception
  saw in the left and right area, as the executive tells a planner — and,
  with ``render_frames=True``, the RGB-D frame they were counted on:
  ``"color"`` ``(480, 640, 3)`` uint8 RGB, ``"depth"`` ``(480, 640)`` float32
  metres along the optical axis (0 = no return);
- reward: the executive's, scored from ground truth (−100 a remove that put
  several garments in the basket, +1 one, +5 the last one, −1 otherwise);
- terminated: no garment left on the table (ground truth), or a remove put
  several in the basket; truncated: the scenario's step budget used up, or a
  physics fault (``info["outcome"] == "aborted"``; the observation is then
  the last one made);
- ``info["truth"]``: ground truth (garments per place, each garment's place),
  never in the observation; also the step's ``removed``, ``sim_steps``,
  ``sim_time_s``, ``action_name``, ``grasp_point``, ``outcome``, ``reason``.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path
from typing import Any

import gymnasium
import numpy as np
from gymnasium import spaces

from behaviors.episodes.channel import Channel
from behaviors.episodes.remote import REAL_BUILDER, Act, Crashed, Start, Turn, Unbuilt
from behaviors.episodes.scenario import DEFAULT_SCENARIO, PROJECT_ROOT, Scenario, load_scenario
from behaviors.executive.ports import GroundTruth
from planning.clothes import load_clothes_model

Observation = dict[str, Any]  # str → NDArray: gymnasium's Dict space samples dict[str, Any]

#: The twin camera's image, ``(height, width)`` pixels (``twin.camera.KINECT``; not
#: imported: the env's own process needs no PyBullet).
FRAME_SHAPE = (480, 640)
#: Bound of the depth space, metres: the camera sees no farther than 4 m (noise included).
DEPTH_LIMIT_M = 10.0
#: Seeds drawn for ``reset()`` without one are below this.
SEED_LIMIT = 2**31
#: What an episode's process runs (not ``-m``: the messages must pickle as
#: ``behaviors.episodes.remote``'s classes, not as ``__main__``'s).
SERVE = "import sys; from behaviors.episodes.remote import main; sys.exit(main(sys.argv[1:]))"
#: Seconds a stopped episode's process is given to close its twin before it is killed
#: (one waiting for an action closes at once; one stopped mid-action has nothing to save).
CLOSE_TIMEOUT_S = 10.0


class TwinEnvError(RuntimeError):
    """The twin's process failed: its traceback, or why the scene could not be built."""


class _Episode:
    """One episode's process and the channel to it."""

    def __init__(self, start: Start) -> None:
        to_child_read, to_child_write = os.pipe()
        from_child_read, from_child_write = os.pipe()
        inherited = os.environ.get("PYTHONPATH", "").split(os.pathsep)
        paths = [str(PROJECT_ROOT), *filter(None, inherited)]  # this very package first
        self.process = subprocess.Popen(
            [sys.executable, "-c", SERVE, str(to_child_read), str(from_child_write)],
            pass_fds=(to_child_read, from_child_write),
            stdin=subprocess.DEVNULL,
            stdout=subprocess.DEVNULL,  # the agent's stdout is its own; stderr is shared
            env={**os.environ, "PYTHONPATH": os.pathsep.join(paths)},
            start_new_session=True,  # Ctrl-C stops the agent's process, which stops this one
        )
        os.close(to_child_read)
        os.close(from_child_write)
        self.channel = Channel(from_child_read, to_child_write)
        self.channel.send(start)

    def turn(self) -> Turn | Unbuilt:
        """The episode's next message."""
        message = self.channel.receive()
        if message is None:
            raise TwinEnvError(f"the twin's process ended (exit status {self.process.wait()})")
        if isinstance(message, Crashed):
            raise TwinEnvError(f"the twin's process raised:\n{message.error}")
        assert isinstance(message, Turn | Unbuilt), message
        return message

    def act(self, action: int) -> Turn:
        """Send ``action``; the turn after it."""
        try:
            self.channel.send(Act(action))
        except BrokenPipeError:
            status = self.process.wait()
            raise TwinEnvError(f"the twin's process ended (exit status {status})") from None
        turn = self.turn()
        assert isinstance(turn, Turn), turn
        return turn

    def close(self) -> None:
        """Stop the episode where it is and wait for its process."""
        self.channel.close()
        try:
            self.process.wait(timeout=CLOSE_TIMEOUT_S)
        except subprocess.TimeoutExpired:
            self.process.kill()
            self.process.wait()


def truth_info(truth: GroundTruth) -> dict[str, Any]:
    """Ground truth as ``info["truth"]``: garments per place and each garment's place."""
    return {
        "left": truth.left,
        "right": truth.right,
        "basket": truth.basket,
        "elsewhere": truth.elsewhere,
        "stray": truth.stray,
        "places": truth.places,
    }


class TwinEnv(gymnasium.Env[Observation, np.int64]):
    """A scenario's episodes in the twin (see the module docstring).

    Args:
        scenario: the scenario file (default ``scenarios/default.yaml``).
        render_frames: add the RGB-D frame to each observation.
        step_budget: actions before an episode is truncated (default: the scenario's).

    Raises:
        ExecutiveInputError: a bad scenario file (naming the file and the field).
        PlanningInputError: a bad model file (naming the file and the field).
    """

    # gymnasium declares it an instance attribute with a class default: not a ClassVar
    metadata: dict[str, Any] = {"render_modes": []}  # noqa: RUF012
    #: Makes each episode's parts (``module:function``; tests use fakes).
    builder = REAL_BUILDER

    def __init__(
        self,
        scenario: str | os.PathLike[str] = DEFAULT_SCENARIO,
        render_frames: bool = False,
        step_budget: int | None = None,
    ) -> None:
        self.scenario_path = Path(scenario)
        self._overrides: dict[str, Any] = {}
        if step_budget is not None:
            self._overrides["step_budget"] = step_budget
        self.scenario: Scenario = load_scenario(self.scenario_path, self._overrides)
        model = load_clothes_model(self.scenario.model)
        self.buckets = model.buckets
        self.render_frames = bool(render_frames)
        size = self.buckets.size
        self._n_actions = len(model.actions)
        self.action_space = spaces.Discrete(self._n_actions)
        parts: dict[str, spaces.Space[Any]] = {"seen": spaces.MultiDiscrete([size, size])}
        if self.render_frames:
            parts["color"] = spaces.Box(0, 255, (*FRAME_SHAPE, 3), np.uint8)
            parts["depth"] = spaces.Box(0.0, DEPTH_LIMIT_M, FRAME_SHAPE, np.float32)
        self.observation_space = spaces.Dict(parts)
        self._episode: _Episode | None = None
        self._live = False

    def _observation(self, turn: Turn) -> Observation:
        seen = np.array(self.buckets.pair(turn.observation), dtype=np.int64)
        observation: Observation = {"seen": seen}
        if self.render_frames:
            if turn.frame is None:
                raise TwinEnvError("the twin's process sent no frame")
            color, depth = turn.frame
            if color.shape[:2] != FRAME_SHAPE:
                raise TwinEnvError(f"frame of {color.shape[:2]} pixels, expected {FRAME_SHAPE}")
            observation["color"], observation["depth"] = color, depth
        return observation

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[Observation, dict[str, Any]]:
        """Build the scenario's scene for ``seed`` (as ``clothsep run --seed``; without one, a
        seed drawn from the env's generator) and perceive it."""
        super().reset(seed=seed)
        episode_seed = int(seed) if seed is not None else int(self.np_random.integers(SEED_LIMIT))
        scenario = load_scenario(self.scenario_path, {**self._overrides, "seed": episode_seed})
        self.close()
        self._episode = _Episode(Start(scenario, self.render_frames, self.builder))
        turn = self._episode.turn()
        if isinstance(turn, Unbuilt) or turn.outcome is not None:
            self.close()
            reason = turn.reason
            raise TwinEnvError(f"{self.scenario_path}: seed {episode_seed}: no episode ({reason})")
        self._live = True
        info = {"truth": truth_info(turn.truth), "seed": episode_seed, "sim_steps": 0}
        return self._observation(turn), info

    def step(self, action: np.int64 | int) -> tuple[Observation, float, bool, bool, dict[str, Any]]:
        """Carry out ``action`` in the twin; what is seen after it."""
        if self._episode is None or not self._live:
            raise RuntimeError("Twin-v0: step() before reset() or after the episode ended")
        a = int(action)
        if not 0 <= a < self._n_actions:
            raise ValueError(f"action: expected 0..{self._n_actions - 1}, found {action!r}")
        turn = self._episode.act(a)
        step = turn.step
        assert step is not None and step.action == a and step.reward is not None, step
        truth = step.truth
        terminated = truth.left + truth.right + truth.stray == 0 or turn.outcome == "failed"
        truncated = turn.outcome in ("truncated", "aborted")
        info = {
            "truth": truth_info(truth),
            "removed": step.removed,
            "sim_steps": step.sim_steps,
            "sim_time_s": step.sim_time_s,
            "action_name": step.action_name,
            "grasp_point": step.grasp_point,
            "outcome": turn.outcome,
            "reason": turn.reason,
        }
        observation = self._observation(turn)
        if terminated or truncated:
            self.close()
        return observation, float(step.reward), terminated, truncated, info

    def close(self) -> None:
        """Stop the running episode, if any (its process closes its twin)."""
        self._live = False
        if self._episode is not None:
            episode, self._episode = self._episode, None
            episode.close()
