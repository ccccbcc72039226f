"""A Gymnasium-trained agent behind the planner port: the tree unchanged, the agent deciding.

:class:`GymAgentPlanner` shows the agent what ``clothsep/ClothesModel-v0``
shows it — ``(2,)`` int64, the count buckets ``[left, right]`` seen
(``K + 1`` is ``>K``) — and executes the action index it returns.  It keeps
the model's Bayes belief beside it (``planning.belief.update_with_floor``, as
the ``pomdp`` planner does), because the tree ends an episode as *goal* on
P(table empty) ≥ ``goal_threshold`` and logs the belief at every step.

The agent is anything with ``predict(observation)`` (Stable-Baselines3's
returns ``(action, state)``: the first item is taken) or a callable
``observation -> action``.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, Protocol, runtime_checkable

import numpy as np

from behaviors.executive.planners import bayes_step
from behaviors.executive.ports import BeliefStep, FloatArray
from planning.buckets import CountBuckets
from planning.model import POMDP


@runtime_checkable
class Predicts(Protocol):
    """An agent with ``predict(observation)`` (Stable-Baselines3's ``BaseAlgorithm``)."""

    def predict(self, observation: Any) -> Any:
        """The action (or ``(action, state)``) for ``observation``."""
        ...


GymAgent = Predicts | Callable[[Any], Any]


class GymAgentPlanner:
    """A Gymnasium agent deciding the executive's actions (see the module docstring).

    Args:
        agent: ``predict(obs)`` or a callable ``obs -> action``; ``obs`` is ``(2,)`` int64.
        pomdp: the model (``(K + 2)²`` states; its belief is kept for the goal check).
        name: the planner's name in logs and summaries.
        floor: the recovery floor of ``update_with_floor``.
    """

    def __init__(
        self, agent: GymAgent, pomdp: POMDP, name: str = "gym agent", floor: float = 1e-3
    ) -> None:
        self.agent = agent
        self.pomdp = pomdp
        self.name = name
        self.floor = floor
        self.buckets = CountBuckets.for_states(pomdp.n_states)
        self.seen: tuple[int, int] = (0, 0)

    def initial_belief(self) -> FloatArray:
        """The model's ``b0``."""
        return np.array(self.pomdp.initial_belief, dtype=np.float64)

    def update(self, belief: FloatArray, action: int | None, observation: int) -> BeliefStep:
        """Remember what was seen; Bayes' rule (the prior kept before the first action)."""
        self.seen = self.buckets.pair(observation)
        return bayes_step(self.pomdp, belief, action, observation, self.floor)

    def action(self, belief: FloatArray) -> int:
        """The agent's action for the last observation.

        Raises:
            ValueError: the agent returned no action index of the model.
        """
        observation = np.array(self.seen, dtype=np.int64)
        if isinstance(self.agent, Predicts):
            chosen = self.agent.predict(observation)
        else:
            chosen = self.agent(observation)
        if isinstance(chosen, tuple):  # Stable-Baselines3: (action, recurrent state)
            chosen = chosen[0]
        value = np.asarray(chosen)
        if value.size != 1 or not np.issubdtype(value.dtype, np.integer):
            raise ValueError(f"{self.name}: expected one integer action, found {chosen!r}")
        index = int(value.reshape(()))
        if not 0 <= index < self.pomdp.n_actions:
            last = self.pomdp.n_actions - 1
            raise ValueError(f"{self.name}: action {index} is not one of the model's 0..{last}")
        return index
