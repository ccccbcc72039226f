"""``clothsep/ClothesModel-v0``: the clothes POMDP itself as a gymnasium environment (no physics).

An episode starts in a state drawn from the model's start belief and, each
step, draws the next state jointly with what the grasp did from
:func:`planning.clothes.outcome_table` and the observation from the model's
observation table (:mod:`planning.envs.tables`):

- action: ``Discrete(A)``, the model's actions in its order (the paper's 22);
- observation: ``(2,)`` int64 in ``MultiDiscrete([K + 2, K + 2])``: the
  garment-count buckets seen in the left and the right area (``K + 1`` is
  ``>K``); the one returned by ``reset`` is drawn as after any action (the
  clothes model's observation does not depend on the action);
- reward: the model's reward of the grasp's outcome (−1 anything but a remove
  that took garments, +1 a remove that took one, +5 the last one, −100
  several; averaged over outcomes it is ``pomdp.reward[a, s]``);
- terminated: at the empty table, or when a remove took several garments;
- truncated: after ``step_budget`` actions;
- ``info["truth"]``: the true state's ``(left, right)`` buckets (never part of
  the observation); ``info["outcome"]`` after a step: one of ``OUTCOMES``.

Pure Python per step (``bisect`` on the rows as lists, uniforms drawn in
blocks of :data:`UNIFORM_BLOCK` from the environment's ``np_random``);
``clothsep bench gym`` measures it.
"""

from __future__ import annotations

import os
from bisect import bisect_right
from typing import Any

import gymnasium
import numpy as np
from gymnasium import spaces

from planning.clothes import OUTCOMES, REMOVE_SEVERAL, ClothesModel
from planning.envs.tables import (
    DEFAULT_MODEL,
    DEFAULT_STEP_BUDGET,
    N_OUTCOMES,
    EnvTables,
    IntArray,
    load_env_model,
)

#: Uniforms drawn from ``np_random`` at a time (even: a step takes two).
UNIFORM_BLOCK = 4096


class ClothesModelEnv(gymnasium.Env[IntArray, np.int64]):
    """The clothes POMDP of a statistics file (see the module docstring).

    Args:
        model: the statistics file (default: the model calibrated in the twin,
            ``models/twin.yaml``).
        step_budget: actions after which an episode is truncated (>= 1).

    Raises:
        PlanningInputError: a bad model file (naming the file and the field).
        ValueError: a step budget below 1.
    """

    # gymnasium declares it an instance attribute with a class default: not a ClassVar
    metadata: dict[str, Any] = {"render_modes": []}  # noqa: RUF012

    def __init__(
        self,
        model: str | os.PathLike[str] = DEFAULT_MODEL,
        step_budget: int = DEFAULT_STEP_BUDGET,
    ) -> None:
        if int(step_budget) < 1:
            raise ValueError(f"step_budget: expected an integer >= 1, found {step_budget!r}")
        self.model: ClothesModel = load_env_model(model)
        self.step_budget = int(step_budget)
        tables = EnvTables.of(self.model)
        size = self.model.buckets.size
        self.action_space = spaces.Discrete(tables.n_actions)
        self.observation_space = spaces.MultiDiscrete([size, size])
        self._n_actions, self._n_states = tables.n_actions, tables.n_states
        start_cdf, start_codes = tables.start.lists()
        self._start_cdf, self._start_codes = start_cdf[0], start_codes[0]
        self._step_cdf, self._step_codes = tables.step.lists()
        self._observe_cdf, self._observe_codes = tables.observe.lists()
        self._rewards = tables.rewards.tolist()
        self._terminal = tables.terminal.tolist()
        self._truth = [(int(left), int(right)) for left, right in tables.pairs]
        self._observations = [np.array(pair, dtype=np.int64) for pair in tables.pairs]
        self._uniforms: list[float] = []
        self._next_uniform = 0
        self._state: int | None = None
        self._steps = 0

    def _two_uniforms(self) -> tuple[float, float]:
        k = self._next_uniform
        if k >= len(self._uniforms):
            self._uniforms = self.np_random.random(UNIFORM_BLOCK).tolist()
            k = 0
        self._next_uniform = k + 2
        return self._uniforms[k], self._uniforms[k + 1]

    def _observe(self, action: int, state: int, u: float) -> IntArray:
        row = action * self._n_states + state
        o = self._observe_codes[row][bisect_right(self._observe_cdf[row], u)]
        return self._observations[o].copy()

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[IntArray, dict[str, Any]]:
        """Draw a start state from the model's start belief and what is seen of it."""
        super().reset(seed=seed)
        if seed is not None:
            self._uniforms, self._next_uniform = [], 0
        u_state, u_seen = self._two_uniforms()
        state = self._start_codes[bisect_right(self._start_cdf, u_state)]
        self._state, self._steps = state, 0
        return self._observe(0, state, u_seen), {"truth": self._truth[state]}

    def step(self, action: np.int64 | int) -> tuple[IntArray, float, bool, bool, dict[str, Any]]:
        """Carry out ``action``: the next state, what its grasp did, what is seen."""
        state = self._state
        if state is None:
            raise RuntimeError("ClothesModel-v0: step() before reset() or after the episode ended")
        a = int(action)
        if not 0 <= a < self._n_actions:
            raise ValueError(f"action: expected 0..{self._n_actions - 1}, found {action!r}")
        u_next, u_seen = self._two_uniforms()
        row = a * self._n_states + state
        code = self._step_codes[row][bisect_right(self._step_cdf[row], u_next)]
        nxt, outcome = divmod(code, N_OUTCOMES)
        self._steps += 1
        terminated = self._terminal[nxt] or outcome == REMOVE_SEVERAL
        truncated = self._steps >= self.step_budget
        self._state = None if terminated or truncated else nxt
        info = {"truth": self._truth[nxt], "outcome": OUTCOMES[outcome]}
        return self._observe(a, nxt, u_seen), self._rewards[outcome], terminated, truncated, info
