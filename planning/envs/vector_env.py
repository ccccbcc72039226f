"""``clothsep/ClothesModel-v0`` vectorised: many episodes of the clothes POMDP as numpy arrays.

The same draws as :class:`planning.envs.model_env.ClothesModelEnv` (from
:class:`planning.envs.tables.EnvTables`), for ``num_envs`` episodes at once:
states ``(N,)``; observations ``(N, 2)`` int64 in ``MultiDiscrete`` of shape
``(N, 2)``; actions ``(N,)`` in ``MultiDiscrete([A] * N)``; rewards ``(N,)``
float64; ``infos["truth"]`` ``(N, 2)`` the true states' buckets (with
gymnasium's ``infos["_truth"]`` mask).  Autoreset is gymnasium's
``NEXT_STEP``: the step after an episode ended resets it (its action is
ignored, its reward 0, neither flag set).  ``gymnasium.make_vec(
"clothsep/ClothesModel-v0", num_envs=N)`` makes one.
"""

from __future__ import annotations

import os
from typing import Any

import numpy as np
from gymnasium import spaces
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space
from numpy.typing import NDArray

from planning.clothes import REMOVE_SEVERAL, ClothesModel
from planning.envs.tables import (
    DEFAULT_MODEL,
    DEFAULT_STEP_BUDGET,
    N_OUTCOMES,
    EnvTables,
    IntArray,
    load_env_model,
)
from planning.model import FloatArray

BoolArray = NDArray[np.bool_]


class ClothesModelVectorEnv(VectorEnv[IntArray, IntArray, NDArray[Any]]):
    """``num_envs`` episodes of the clothes POMDP (see the module docstring).

    Args:
        num_envs: episodes stepped together (>= 1).
        model: the statistics file (default ``models/twin.yaml``).
        step_budget: actions after which an episode is truncated (>= 1).

    Raises:
        PlanningInputError: a bad model file (naming the file and the field).
        ValueError: ``num_envs`` or ``step_budget`` below 1.
    """

    # gymnasium declares it an instance attribute with a class default: not a ClassVar
    metadata: dict[str, Any] = {  # noqa: RUF012
        "render_modes": [],
        "autoreset_mode": AutoresetMode.NEXT_STEP,
    }

    def __init__(
        self,
        num_envs: int = 1,
        model: str | os.PathLike[str] = DEFAULT_MODEL,
        step_budget: int = DEFAULT_STEP_BUDGET,
    ) -> None:
        for name, value in (("num_envs", num_envs), ("step_budget", step_budget)):
            if int(value) < 1:
                raise ValueError(f"{name}: expected an integer >= 1, found {value!r}")
        self.model: ClothesModel = load_env_model(model)
        self.num_envs = int(num_envs)
        self.step_budget = int(step_budget)
        self._tables = EnvTables.of(self.model)
        size = self.model.buckets.size
        self.single_action_space = spaces.Discrete(self._tables.n_actions)
        self.action_space = batch_space(self.single_action_space, self.num_envs)
        self.single_observation_space = spaces.MultiDiscrete([size, size])
        self.observation_space = batch_space(self.single_observation_space, self.num_envs)
        self._states = np.zeros(self.num_envs, dtype=np.int64)
        self._steps = np.zeros(self.num_envs, dtype=np.int64)
        self._done = np.zeros(self.num_envs, dtype=bool)
        self._started = False

    def _fresh(self, count: int) -> tuple[IntArray, IntArray]:
        """``count`` start states and the observations made of them (as after action 0)."""
        tables, rng = self._tables, self.np_random
        states = tables.start.draw(np.zeros(count, dtype=np.int64), rng.random(count))
        return states, tables.observe.draw(states, rng.random(count))

    def _infos(self, states: IntArray) -> dict[str, Any]:
        return {"truth": self._tables.pairs[states], "_truth": np.ones(self.num_envs, dtype=bool)}

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[IntArray, dict[str, Any]]:
        """Start every episode afresh; ``(N, 2)`` observations and the infos."""
        super().reset(seed=seed)
        states, seen = self._fresh(self.num_envs)
        self._states, self._started = states, True
        self._steps[:] = 0
        self._done[:] = False
        return self._tables.pairs[seen], self._infos(states)

    def step(
        self, actions: NDArray[Any]
    ) -> tuple[IntArray, FloatArray, BoolArray, BoolArray, dict[str, Any]]:
        """One action per episode, ``(N,)``; episodes that ended last step restart instead."""
        if not self._started:
            raise RuntimeError("ClothesModel-v0: step() before reset()")
        tables, rng, n_s = self._tables, self.np_random, self._tables.n_states
        a = np.asarray(actions, dtype=np.int64).reshape(-1)
        if a.shape != (self.num_envs,) or a.min() < 0 or a.max() >= tables.n_actions:
            raise ValueError(
                f"actions: expected {self.num_envs} integers in 0..{tables.n_actions - 1}, "
                f"found {actions!r}"
            )
        u = rng.random((2, self.num_envs))
        codes = tables.step.draw(a * n_s + self._states, u[0])
        states, outcomes = np.divmod(codes, N_OUTCOMES)
        seen = tables.observe.draw(a * n_s + states, u[1])
        rewards = tables.rewards[outcomes]
        self._steps += 1
        terminated = tables.terminal[states] | (outcomes == REMOVE_SEVERAL)
        truncated = self._steps >= self.step_budget
        done = self._done
        if done.any():
            states[done], seen[done] = self._fresh(int(done.sum()))
            rewards[done] = 0.0
            terminated[done] = False
            truncated[done] = False
            self._steps[done] = 0
        self._states = states
        self._done = terminated | truncated
        infos = self._infos(states)
        return tables.pairs[seen], rewards, terminated, truncated, infos
