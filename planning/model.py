"""A discrete POMDP as arrays: the one record every planning module shares.

Index conventions (used everywhere in ``planning``):

- ``transition[a, s, s2]`` = P(s2 | s, a); shape ``(A, S, S)``.
- ``observation[a, s2, o]`` = P(o | s2, a), the observation made after
  action ``a`` lands in ``s2``; shape ``(A, S, O)``.
- ``reward[a, s]`` = expected immediate reward of ``a`` in ``s``; shape ``(A, S)``.
- ``initial_belief[s]``; shape ``(S,)``.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]


@dataclass(frozen=True, eq=False)
class POMDP:
    """A finite POMDP with named states, actions and observations.

    Attributes:
        states: state names, length S.
        actions: action names, length A.
        observations: observation names, length O.
        transition: ``(A, S, S)`` float64, rows sum to 1.
        observation: ``(A, S, O)`` float64, rows sum to 1.
        reward: ``(A, S)`` float64, expected immediate reward.
        discount: in (0, 1).
        initial_belief: ``(S,)`` float64, sums to 1.
        terminal: ``(S,)`` bool; terminal states are absorbing with zero
            reward under every action (the clothes model's empty table).
        provenance: free text: where the numbers came from.
    """

    states: tuple[str, ...]
    actions: tuple[str, ...]
    observations: tuple[str, ...]
    transition: FloatArray
    observation: FloatArray
    reward: FloatArray
    discount: float
    initial_belief: FloatArray
    terminal: NDArray[np.bool_] = field(default_factory=lambda: np.zeros(0, dtype=bool))
    provenance: str = ""

    def __post_init__(self) -> None:
        if self.terminal.shape == (0,):
            object.__setattr__(self, "terminal", np.zeros(len(self.states), dtype=bool))
        n_s, n_a, n_o = len(self.states), len(self.actions), len(self.observations)
        expected = {
            "transition": (self.transition, (n_a, n_s, n_s)),
            "observation": (self.observation, (n_a, n_s, n_o)),
            "reward": (self.reward, (n_a, n_s)),
            "initial_belief": (self.initial_belief, (n_s,)),
            "terminal": (self.terminal, (n_s,)),
        }
        for name, (array, shape) in expected.items():
            if array.shape != shape:
                raise ValueError(f"POMDP.{name} has shape {array.shape}, expected {shape}")
        for name in ("transition", "observation", "reward", "initial_belief"):
            getattr(self, name).setflags(write=False)
        self.terminal.setflags(write=False)

    @property
    def n_states(self) -> int:
        """S, the number of states."""
        return len(self.states)

    @property
    def n_actions(self) -> int:
        """A, the number of actions."""
        return len(self.actions)

    @property
    def n_observations(self) -> int:
        """O, the number of observations."""
        return len(self.observations)

    def digest(self) -> str:
        """SHA-256 of names, arrays and discount: identifies the model for policies."""
        h = hashlib.sha256()
        for names in (self.states, self.actions, self.observations):
            h.update("\x1f".join(names).encode())
            h.update(b"\x1e")
        for array in (self.transition, self.observation, self.reward, self.initial_belief):
            h.update(np.ascontiguousarray(array, dtype="<f8").tobytes())
        h.update(np.ascontiguousarray(self.terminal, dtype=np.uint8).tobytes())
        h.update(repr(float(self.discount)).encode())
        return h.hexdigest()
