"""The tree's leaves: perceive, update belief, guards, plan; the dispatch guards.

Lifecycle (py_trees): ``__init__`` stores configuration and declares
blackboard keys; ``setup(**kwargs)`` takes the ports (``twin``,
``perception``, ``planner``, ``model``, ``clock``); ``update`` never blocks and
sets ``feedback_message``.  The motion leaves are in ``behaviors.executive.motions``.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import py_trees
from py_trees.common import Access, Status

from behaviors.executive import keys, regrasp
from behaviors.executive.fast_tick import FastBehaviour, FastEternalGuard, KeyReader
from behaviors.executive.ports import (
    Area,
    GraspPoint,
    Percept,
    PerceptionPort,
    PlannerPort,
    PointKind,
    TwinPort,
)
from behaviors.executive.task import TaskModel, state_label


class _Leaf(FastBehaviour):
    """A leaf with one blackboard client and the ports it needs from ``setup``."""

    reads: tuple[str, ...] = ()
    writes: tuple[str, ...] = ()
    needs: tuple[str, ...] = ()

    def __init__(self, name: str) -> None:
        super().__init__(name=name)
        self.board = self.attach_blackboard_client(name=name)
        for key in self.reads:
            self.board.register_key(key=key, access=Access.READ)
        for key in self.writes:
            self.board.register_key(key=key, access=Access.WRITE)
        self.ports: dict[str, Any] = {}

    def setup(self, **kwargs: Any) -> None:
        """Take the ports this leaf uses (listed in ``needs``)."""
        missing = [n for n in self.needs if n not in kwargs]
        if missing:
            raise KeyError(f"{self.name}: setup() needs {missing}")
        self.ports = {n: kwargs[n] for n in self.needs}

    def _end(self, outcome: str, reason: str) -> None:
        self.board.set(keys.OUTCOME, outcome)
        self.board.set(keys.REASON, reason)


def told_to_planner(
    percept: Percept,
) -> tuple[tuple[int, int], dict[tuple[Area, PointKind], GraspPoint], str]:
    """What the planner is told of a percept: ``(left, right)`` counts, grasp points, a note.

    The areas' counts and grasp points, except when both areas are seen empty
    while stray cloth lies on the table outside them: a planner that does not
    model stray cloth must not be told the table is empty then, so each stray
    garment is told as lying in the area nearer to it, with the stray cloth's
    highest point as that area's grasp points (note: why).
    """
    seen = (percept.seen_left, percept.seen_right)
    if seen != (0, 0) or sum(percept.stray_near) == 0:
        return seen, dict(percept.grasp_points), ""
    note = "areas empty: stray cloth told as lying in the nearer area"
    return percept.stray_near, dict(percept.stray_points), note


class Perceive(_Leaf):
    """Capture a frame and count garments per area; write observation and grasp points.

    Stray cloth is logged; it is told to the planner only as
    :func:`told_to_planner` says (when both areas are seen empty).  After an
    action that changed no count, the grasp points move off the point that
    action grasped at (:mod:`behaviors.executive.regrasp`).
    """

    writes = (
        keys.OBSERVATION,
        keys.SEEN,
        keys.GRASP_POINTS,
        keys.STRAY,
        keys.FAILED_GRASPS,
        keys.CLOTH_CENTRES,
    )
    needs = ("twin", "perception", "model")

    def __init__(self, name: str) -> None:
        super().__init__(name)
        self.board.register_key(key=keys.ACTION, access=Access.READ)

    def _before(
        self, model: TaskModel
    ) -> tuple[tuple[int, int] | None, tuple[Area, GraspPoint] | None, regrasp.Failed]:
        """What was seen before the last action, where it grasped, and the memory."""

        def known(key: str) -> Any:
            return self.board.get(key) if self.board.exists(key) else None

        action, seen = known(keys.ACTION), known(keys.SEEN)
        failed: regrasp.Failed = known(keys.FAILED_GRASPS) or {}
        points = known(keys.GRASP_POINTS) or {}
        if action is None or seen is None:
            return None, None, failed
        task = model.actions[action]
        point = points.get((task.source, task.point_kind))
        return seen, None if point is None else (task.source, point), failed

    def update(self) -> Status:
        twin: TwinPort = self.ports["twin"]
        perception: PerceptionPort = self.ports["perception"]
        model: TaskModel = self.ports["model"]
        seen_before, used, failed = self._before(model)
        percept = perception.perceive(twin.capture())
        (left, right), best, note = told_to_planner(percept)
        failed = regrasp.note_outcome(failed, seen_before, (left, right), used)
        points, moved = regrasp.choose_points(best, percept.other_grasp_points, failed)
        observation = model.observation_index(left, right)
        self.board.set(keys.OBSERVATION, observation)
        self.board.set(keys.SEEN, (left, right))
        self.board.set(keys.GRASP_POINTS, points)
        self.board.set(keys.FAILED_GRASPS, failed)
        self.board.set(keys.CLOTH_CENTRES, dict(percept.cloth_centres))
        self.board.set(keys.STRAY, (int(percept.stray_seen), float(percept.stray_area_m2)))
        stray = f", stray {percept.stray_seen}" if percept.stray_seen else ""
        self.feedback_message = (
            f"seen left {percept.seen_left}, right {percept.seen_right}{stray}"
            f" -> o={state_label(observation, model.n_states)}"
        )
        if note:
            self.feedback_message += f" ({note})"
        if moved:
            self.feedback_message += f" (grasp points moved off {moved} where a grasp took nothing)"
        return Status.SUCCESS


class UpdateBelief(_Leaf):
    """b ← update(b, last action, observation) through the planner port."""

    reads = (keys.OBSERVATION, keys.ACTION)
    writes = (keys.BELIEF, keys.BELIEF_NOTE)
    needs = ("planner",)

    def __init__(self, name: str) -> None:
        super().__init__(name)
        self.board.register_key(key=keys.BELIEF, access=Access.READ)

    def update(self) -> Status:
        planner: PlannerPort = self.ports["planner"]
        belief = self.board.get(keys.BELIEF)
        step = planner.update(belief, self.board.get(keys.ACTION), self.board.get(keys.OBSERVATION))
        self.board.set(keys.BELIEF, step.belief)
        self.board.set(keys.BELIEF_NOTE, step.note)
        best = int(np.argmax(step.belief))
        label = state_label(best, len(step.belief))
        self.feedback_message = f"most probable {label} p={step.belief[best]:.3f}"
        if step.note:
            self.feedback_message += f" ({step.note})"
        return Status.SUCCESS


class GoalGuard(_Leaf):
    """SUCCESS while the planner's P(table empty) < threshold; else outcome *goal*, FAILURE."""

    reads = (keys.BELIEF,)
    writes = (keys.OUTCOME, keys.REASON)
    needs = ("model",)

    def __init__(self, name: str, threshold: float) -> None:
        super().__init__(name)
        self.threshold = threshold

    def update(self) -> Status:
        model: TaskModel = self.ports["model"]
        p_empty = float(self.board.get(keys.BELIEF)[model.empty_state])
        if p_empty >= self.threshold:
            reason = f"P(empty table)={p_empty:.4f} >= {self.threshold:g}"
            self._end("goal", reason)
            self.feedback_message = reason
            return Status.FAILURE
        self.feedback_message = f"P(empty table)={p_empty:.4f} < {self.threshold:g}"
        return Status.SUCCESS


class BudgetGuard(_Leaf):
    """SUCCESS while fewer than ``budget`` actions were planned; else outcome *truncated*."""

    reads = (keys.PLAN_STEPS,)
    writes = (keys.OUTCOME, keys.REASON)

    def __init__(self, name: str, budget: int) -> None:
        super().__init__(name)
        self.budget = budget

    def update(self) -> Status:
        steps = int(self.board.get(keys.PLAN_STEPS))
        if steps >= self.budget:
            reason = f"step budget of {self.budget} actions used up"
            self._end("truncated", reason)
            self.feedback_message = reason
            return Status.FAILURE
        self.feedback_message = f"{steps}/{self.budget} actions"
        return Status.SUCCESS


class Plan(_Leaf):
    """Write the planner's next action for the current belief."""

    reads = (keys.BELIEF, keys.PLAN_STEPS)
    writes = (keys.ACTION, keys.PLAN_STEPS)
    needs = ("planner", "model")

    def update(self) -> Status:
        planner: PlannerPort = self.ports["planner"]
        model: TaskModel = self.ports["model"]
        action = int(planner.action(self.board.get(keys.BELIEF)))
        if not 0 <= action < len(model.actions):
            raise ValueError(f"planner returned action {action}, model has {len(model.actions)}")
        self.board.set(keys.ACTION, action)
        self.board.set(keys.PLAN_STEPS, int(self.board.get(keys.PLAN_STEPS)) + 1)
        self.feedback_message = f"a={action} {model.actions[action].name}"
        return Status.SUCCESS


class KindGuard(FastEternalGuard):
    """Guards a dispatch branch: its child runs while the planned action is of ``kind``.

    An eternal guard: the condition is checked on every tick, so a new plan
    re-decides the dispatch and a branch whose kind no longer matches stops
    its running child.

    Args:
        name: behaviour name.
        child: the branch's motions.
        kind: ``move`` or ``remove``.
    """

    def __init__(self, name: str, child: py_trees.behaviour.Behaviour, kind: str) -> None:
        super().__init__(
            name=name, child=child, condition=self._is_kind, blackboard_keys=[keys.ACTION]
        )
        self.kind = kind
        self._not_kind = f"not a {kind}"
        self._kinds: tuple[str, ...] = ()
        self._action = KeyReader(self.blackboard, keys.ACTION)

    def setup(self, **kwargs: Any) -> None:
        """Take the action kinds from ``model``."""
        model: TaskModel = kwargs["model"]
        self._kinds = tuple(action.kind for action in model.actions)

    def _is_kind(self) -> bool:
        action = self._action()
        if action is not None and self._kinds[action] == self.kind:
            self.feedback_message = ""
            return True
        self.feedback_message = self._not_kind
        return False
