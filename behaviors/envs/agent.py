"""The executive's planners as gymnasium agents: the bundled policy, the MDP baseline, ...

:class:`PlannerAgent` does with each observation what the tree does with a
perception: the planner's belief update (``Update belief``), the goal check
(``Table not empty?``: it stops, returning ``None``, once P(empty table)
reaches the threshold) and the planner's action (``Plan``).  On
``clothsep/Twin-v0`` with the scenario's planner it therefore acts as
``clothsep run`` does; on ``clothsep/ClothesModel-v0`` it acts on the model.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path

from behaviors.episodes.scenario import load_scenario
from behaviors.executive.planners import PomdpPlanner
from behaviors.executive.ports import FloatArray, PlannerPort
from planning.buckets import CountBuckets
from planning.clothes import EMPTY, load_clothes_model
from planning.envs.tables import DEFAULT_MODEL, DEFAULT_POLICY
from planning.policy_files import read_policy

#: P(empty table) at which the agent stops (the scenarios' ``goal_threshold``).
DEFAULT_GOAL_THRESHOLD = 0.95


class PlannerAgent:
    """A planner port acting on observations of garment-count buckets ``(left, right)``.

    Args:
        planner: the executive's planner (``behaviors.executive.planners``).
        buckets: the model's count buckets (the observation's encoding).
        goal_threshold: P(empty table) at which :meth:`act` returns ``None``.
    """

    def __init__(
        self,
        planner: PlannerPort,
        buckets: CountBuckets,
        goal_threshold: float = DEFAULT_GOAL_THRESHOLD,
    ) -> None:
        self.planner = planner
        self.buckets = buckets
        self.goal_threshold = goal_threshold
        self.belief: FloatArray = planner.initial_belief()
        self._last: int | None = None

    @classmethod
    def for_scenario(cls, scenario: str | os.PathLike[str]) -> PlannerAgent:
        """The scenario's planner (``pomdp``, ``mdp`` or ``greedy``: the ``oracle`` reads the
        twin's truth and ``random`` needs the episode's stream, which an agent has not) on
        its model, stopping at its goal threshold."""
        from behaviors.episodes.wiring import load_planner  # imports the twin: only when needed

        loaded = load_scenario(scenario)
        model, planner = load_planner(loaded)
        return cls(planner, model.buckets, loaded.goal_threshold)

    @classmethod
    def for_policy(
        cls,
        model: str | os.PathLike[str] = DEFAULT_MODEL,
        policy: str | os.PathLike[str] = DEFAULT_POLICY,
        goal_threshold: float = DEFAULT_GOAL_THRESHOLD,
    ) -> PlannerAgent:
        """The POMDP planner with a policy file solved for ``model`` (default: the bundled
        ``models/twin.yaml`` and ``models/twin.policy``)."""
        clothes = load_clothes_model(model)
        planner = PomdpPlanner(clothes.pomdp, read_policy(Path(policy), clothes.pomdp))
        return cls(planner, clothes.buckets, goal_threshold)

    def reset(self) -> None:
        """Start a new episode: the planner's initial belief, no action yet."""
        self.belief = self.planner.initial_belief()
        self._last = None

    def act(self, seen: Sequence[int]) -> int | None:
        """The action after seeing ``seen`` (``(left, right)`` buckets), or ``None`` when the
        planner believes the table empty."""
        left, right = (int(count) for count in seen)
        observation = self.buckets.index(left, right)
        self.belief = self.planner.update(self.belief, self._last, observation).belief
        if float(self.belief[EMPTY]) >= self.goal_threshold:
            return None
        self._last = int(self.planner.action(self.belief))
        return self._last
