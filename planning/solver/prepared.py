"""The arrays every backup reuses, computed once per model.

Beliefs are handled unnormalised wherever possible: every bound used here is
positively homogeneous (``V(λ b) = λ V(b)``), so ``P(o | b, a) V(τ(b, a, o))``
is simply ``V`` of the unnormalised successor ``(b T_a) ⊙ O_a[:, o]``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from planning.model import POMDP, FloatArray


@dataclass(frozen=True, eq=False)
class Prepared:
    """A POMDP's arrays laid out for batched backups.

    Attributes:
        transition: ``(A, S, S)`` P(s2 | s, a).
        obs_t: ``(A, O, S)`` P(o | s2, a), observation axis before the state axis.
        reward: ``(A, S)`` expected immediate reward.
        discount: γ in (0, 1).
        initial_belief: ``(S,)``.
    """

    transition: FloatArray
    obs_t: FloatArray
    reward: FloatArray
    discount: float
    initial_belief: FloatArray

    @classmethod
    def of(cls, model: POMDP) -> Prepared:
        """Lay out ``model``'s arrays (copies; C-contiguous float64)."""
        return cls(
            transition=np.ascontiguousarray(model.transition, dtype=np.float64),
            obs_t=np.ascontiguousarray(model.observation.transpose(0, 2, 1), dtype=np.float64),
            reward=np.ascontiguousarray(model.reward, dtype=np.float64),
            discount=float(model.discount),
            initial_belief=np.ascontiguousarray(model.initial_belief, dtype=np.float64),
        )

    @property
    def shape(self) -> tuple[int, int, int]:
        """``(A, S, O)``."""
        n_a, n_o, n_s = self.obs_t.shape
        return n_a, n_s, n_o

    def successors(self, belief: FloatArray) -> FloatArray:
        """Unnormalised successors ``x[a, o, s2] = P(o, s2 | b, a)``; shape ``(A, O, S)``.

        ``x[a, o].sum()`` is P(o | b, a) and ``x[a, o] / x[a, o].sum()`` the
        updated belief.
        """
        predicted = belief @ self.transition  # (A, S): P(s2 | b, a)
        result: FloatArray = predicted[:, None, :] * self.obs_t
        return result
