"""Planner adapters: the POMDP alpha-vector policy and the paper's MDP baseline.

Both use the same model (states ``(n_left, n_right)``, the same actions);
they differ in how they treat perception:

- :class:`PomdpPlanner` keeps a belief, updated by Bayes' rule
  (``planning.belief.update_with_floor``: an observation the model deems
  impossible is handled by the planning package's documented floor recovery,
  and the step's ``belief_note`` says so), and asks an alpha-vector policy.
- :class:`MdpPlanner` takes each perception as the truth (the paper's
  baseline, section IV-A): the belief is one-hot on the observed state and
  the action is the MDP policy's action for that state.

The first perception of an episode comes before any action; the POMDP
planner keeps its prior ``b0`` then (the paper's Fig. 6 starts from ``b0``),
the MDP planner takes it as the state.
"""

from __future__ import annotations

from typing import Protocol

import numpy as np
from numpy.typing import NDArray

from behaviors.ports import BeliefStep, FloatArray
from planning.belief import update_with_floor
from planning.model import POMDP
from planning.simulate import observed_states


class PolicyLike(Protocol):
    """Anything with ``action(belief) -> int`` (``planning.policy.AlphaVectorPolicy``)."""

    def action(self, belief: FloatArray) -> int:
        """Index of the action for ``belief``."""
        ...


class PomdpPlanner:
    """Belief update on the POMDP, action from an alpha-vector policy.

    Args:
        pomdp: the model (its observation indices must be the executive's,
            ``5 * left_bucket + right_bucket``; see ``behaviors.adapters``).
        policy: the solved policy.
        floor: the recovery floor passed to ``update_with_floor``.
    """

    name = "pomdp"

    def __init__(self, pomdp: POMDP, policy: PolicyLike, floor: float = 1e-3) -> None:
        self.pomdp = pomdp
        self.policy = policy
        self.floor = floor

    def initial_belief(self) -> FloatArray:
        """The model's ``b0``."""
        return np.array(self.pomdp.initial_belief, dtype=np.float64)

    def update(self, belief: FloatArray, action: int | None, observation: int) -> BeliefStep:
        """Bayes' rule; before the first action the prior is kept."""
        if action is None:
            return BeliefStep(np.array(belief, dtype=np.float64))
        posterior, recovered = update_with_floor(
            self.pomdp, belief, action, observation, floor=self.floor
        )
        note = f"zero-likelihood observation: floor {self.floor:g} recovery" if recovered else ""
        return BeliefStep(posterior, note)

    def action(self, belief: FloatArray) -> int:
        """The policy's action."""
        return int(self.policy.action(belief))


class MdpPlanner:
    """The fully observable baseline: perception taken as the state.

    Args:
        pomdp: the model (for ``b0`` and the observation → state naming).
        q: ``(A, S)`` Q-values of the underlying MDP
            (``planning.solver.baselines.mdp_baseline(model).q``).
    """

    name = "mdp"

    def __init__(self, pomdp: POMDP, q: FloatArray) -> None:
        if q.shape != (pomdp.n_actions, pomdp.n_states):
            raise ValueError(
                f"q has shape {q.shape}, expected ({pomdp.n_actions}, {pomdp.n_states})"
            )
        self.pomdp = pomdp
        self.state_actions: NDArray[np.int64] = np.asarray(q.argmax(axis=0), dtype=np.int64)
        self.named = observed_states(pomdp)  # (A, O): the state each observation names

    def initial_belief(self) -> FloatArray:
        """The model's ``b0`` (replaced by the first perception)."""
        return np.array(self.pomdp.initial_belief, dtype=np.float64)

    def update(self, belief: FloatArray, action: int | None, observation: int) -> BeliefStep:
        """One-hot on the state the observation names (``planning.simulate.observed_states``)."""
        state = int(self.named[0 if action is None else action, observation])
        out = np.zeros(self.pomdp.n_states, dtype=np.float64)
        out[state] = 1.0
        return BeliefStep(out)

    def action(self, belief: FloatArray) -> int:
        """The MDP policy's action in the (believed) state."""
        return int(self.state_actions[int(np.argmax(belief))])
