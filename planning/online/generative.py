"""A POMDP's tables as pomdp-py's models: what POMCP and POUCT sample from.

Every draw takes one uniform in [0, 1) from ``uniform`` (the bound ``random``
method of the planner's own ``random.Random``, seeded from its stream) and
bisects the row's cumulative probabilities over its possible entries
(:class:`planning.envs.tables.SparseRows`):

- transition ``s2 ~ transition[a, s]``; observation ``o ~ observation[a, s2]``;
- reward ``reward[a, s]``: the POMDP's *expected* reward of ``a`` in ``s``,
  the quantity the offline solver optimises too (a world such as
  ``clothsep/ClothesModel-v0`` pays the reward of what the grasp did, whose
  mean this is);
- rollout: an action uniform over all of the model's (:class:`UniformRollout`),
  or the MDP policy's action in the simulated state (:class:`StateRollout`);
- :class:`TableBelief`: a state drawn from a belief ``(S,)`` (POUCT's root).

States, actions and observations are small objects wrapping an index, one per
index, equal and hashed by it (deep copies are the object itself).
"""

from __future__ import annotations

from bisect import bisect_right
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np
import pomdp_py

from planning.envs.tables import SparseRows
from planning.model import POMDP, FloatArray

Uniform = Callable[[], float]


class _Indexed:
    """Identity by index; immutable, so a deep copy is the object itself."""

    index: int

    def __hash__(self) -> int:
        return self.index

    def __eq__(self, other: object) -> bool:
        return (
            isinstance(other, _Indexed) and type(other) is type(self) and other.index == self.index
        )

    def __deepcopy__(self, memo: dict[int, Any]) -> _Indexed:
        return self

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self.index})"


class ModelState(_Indexed, pomdp_py.State):
    """State ``index`` of the POMDP."""

    def __init__(self, index: int) -> None:
        self.index = index


class ModelAction(_Indexed, pomdp_py.Action):
    """Action ``index`` of the POMDP."""

    def __init__(self, index: int) -> None:
        self.index = index


class ModelObservation(_Indexed, pomdp_py.Observation):
    """Observation ``index`` of the POMDP."""

    def __init__(self, index: int) -> None:
        self.index = index


class _Rows:
    """Rows of a ``(R, C)`` probability table, drawn by bisection at a uniform."""

    def __init__(self, table: FloatArray) -> None:
        self.cdf, self.codes = SparseRows.of(table).lists()

    def draw(self, row: int, u: float) -> int:
        return self.codes[row][bisect_right(self.cdf[row], u)]


class Transition(pomdp_py.TransitionModel):
    """``s2 ~ transition[a, s]``."""

    def __init__(self, pomdp: POMDP, states: Sequence[ModelState], uniform: Uniform) -> None:
        self.rows = _Rows(pomdp.transition.reshape(-1, pomdp.n_states))
        self.n_states = pomdp.n_states
        self.states = tuple(states)
        self.uniform = uniform

    def sample(self, state: ModelState, action: ModelAction) -> ModelState:
        """The next state."""
        row = action.index * self.n_states + state.index
        return self.states[self.rows.draw(row, self.uniform())]


class Observe(pomdp_py.ObservationModel):
    """``o ~ observation[a, s2]``."""

    def __init__(
        self, pomdp: POMDP, observations: Sequence[ModelObservation], uniform: Uniform
    ) -> None:
        self.rows = _Rows(pomdp.observation.reshape(-1, pomdp.n_observations))
        self.n_states = pomdp.n_states
        self.observations = tuple(observations)
        self.uniform = uniform

    def sample(self, next_state: ModelState, action: ModelAction) -> ModelObservation:
        """What is seen in ``next_state``."""
        row = action.index * self.n_states + next_state.index
        return self.observations[self.rows.draw(row, self.uniform())]


class Reward(pomdp_py.RewardModel):
    """``reward[a, s]``, the expected reward (see the module docstring)."""

    def __init__(self, pomdp: POMDP) -> None:
        self.reward: list[list[float]] = pomdp.reward.tolist()

    def sample(self, state: ModelState, action: ModelAction, next_state: ModelState) -> float:
        """The expected reward of ``action`` in ``state``."""
        return self.reward[action.index][state.index]


class UniformRollout(pomdp_py.RolloutPolicy):
    """Rollouts (and the tree's actions): every action of the model, drawn uniformly."""

    def __init__(self, actions: Sequence[ModelAction], uniform: Uniform) -> None:
        self.actions = list(actions)
        self.uniform = uniform

    def rollout(self, state: ModelState, history: tuple[Any, ...]) -> ModelAction:
        """A uniformly drawn action."""
        return self.actions[int(self.uniform() * len(self.actions))]

    def get_all_actions(
        self, state: ModelState | None = None, history: tuple[Any, ...] | None = None
    ) -> list[ModelAction]:
        """Every action, in the model's order (the tree expands them in it)."""
        return self.actions


class StateRollout(UniformRollout):
    """Rollouts by a state policy: ``state_actions[s]`` in state ``s`` (the tree: every action).

    Args:
        actions: the model's actions.
        state_actions: ``(S,)`` action index per state (e.g. the MDP's ``argmax_a Q(a, s)``).
        uniform: unused by the rollout (kept for the tree's interface).
    """

    def __init__(
        self, actions: Sequence[ModelAction], state_actions: Sequence[int], uniform: Uniform
    ) -> None:
        super().__init__(actions, uniform)
        self.chosen = [self.actions[int(a)] for a in state_actions]

    def rollout(self, state: ModelState, history: tuple[Any, ...]) -> ModelAction:
        """The state policy's action."""
        return self.chosen[state.index]


class TableBelief(pomdp_py.GenerativeDistribution):
    """A belief ``(S,)`` as pomdp-py's distribution: states drawn at ``uniform``."""

    def __init__(self, belief: FloatArray, states: Sequence[ModelState], uniform: Uniform) -> None:
        self.belief = np.asarray(belief, dtype=np.float64)
        self.states = tuple(states)
        self.uniform = uniform
        self.rows = _Rows(self.belief[None, :])

    def random(self) -> ModelState:
        """A state drawn from the belief."""
        return self.states[self.rows.draw(0, self.uniform())]

    def __getitem__(self, state: ModelState) -> float:
        return float(self.belief[state.index])

    def mpe(self) -> ModelState:
        """The most probable state."""
        return self.states[int(np.argmax(self.belief))]


class ModelObjects:
    """One object per state, action and observation index of ``pomdp``, and its models.

    Args:
        pomdp: the model.
        uniform: uniforms in [0, 1) for every draw the models make.
        state_actions: ``(S,)`` an action per state for :class:`StateRollout`; None:
            :class:`UniformRollout`.
    """

    def __init__(
        self, pomdp: POMDP, uniform: Uniform, state_actions: Sequence[int] | None = None
    ) -> None:
        self.states = tuple(ModelState(i) for i in range(pomdp.n_states))
        self.actions = tuple(ModelAction(i) for i in range(pomdp.n_actions))
        self.observations = tuple(ModelObservation(i) for i in range(pomdp.n_observations))
        self.transition = Transition(pomdp, self.states, uniform)
        self.observe = Observe(pomdp, self.observations, uniform)
        self.reward = Reward(pomdp)
        self.rollout: UniformRollout = (
            UniformRollout(self.actions, uniform)
            if state_actions is None
            else StateRollout(self.actions, state_actions, uniform)
        )
        self.uniform = uniform

    def agent(self, belief: pomdp_py.GenerativeDistribution) -> pomdp_py.Agent:
        """A fresh pomdp-py agent (no history, no tree) starting at ``belief``."""
        return pomdp_py.Agent(belief, self.rollout, self.transition, self.observe, self.reward)
