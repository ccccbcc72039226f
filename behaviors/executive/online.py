"""pomdp-py's POMCP and POUCT behind the planner port (``planner: pomcp`` / ``pouct``).

A thin adapter: :class:`planning.online.planner.OnlinePlanner` does the
belief, the search and the seeding; this wraps its ``(belief, note)`` in the
executive's :class:`~behaviors.executive.ports.BeliefStep`.  The planner's
``initial_belief`` starts a new episode (a fresh search tree).
"""

from __future__ import annotations

from behaviors.executive.ports import BeliefStep, FloatArray
from planning.online.planner import OnlinePlanner


class OnlinePlannerPort:
    """An :class:`OnlinePlanner` as a :class:`~behaviors.executive.ports.PlannerPort`.

    Args:
        planner: the online planner (its ``name`` is ``pomcp`` or ``pouct``).
    """

    def __init__(self, planner: OnlinePlanner) -> None:
        self.planner = planner
        self.name = planner.name

    def initial_belief(self) -> FloatArray:
        """``b0``; a new episode for the search."""
        return self.planner.initial_belief()

    def update(self, belief: FloatArray, action: int | None, observation: int) -> BeliefStep:
        """The planner's belief after ``action`` and ``observation``, with its note."""
        posterior, note = self.planner.update(belief, action, observation)
        return BeliefStep(posterior, note)

    def action(self, belief: FloatArray) -> int:
        """The search's best action."""
        return self.planner.action(belief)
