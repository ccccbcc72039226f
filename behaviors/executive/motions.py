"""Motion leaves: start a twin motion in ``initialise``, step it once per tick in ``update``.

A motion leaf returns RUNNING while the twin steps, SUCCESS when the motion
reports success, and FAILURE with the reason in ``feedback_message`` when it
fails, when there is no grasp point to go to, or when the physics faults
(then the episode outcome is *aborted*).  One motion step per tick
(:class:`behaviors.executive.clock.SimClock`): a motion that starts in the tick in
which the previous one stepped waits for the next tick.  Timeouts are a
decorator (:class:`behaviors.executive.timeout.SimTimeout`).
"""

from __future__ import annotations

from typing import Any

from py_trees.common import Access, Status

from behaviors.executive import keys
from behaviors.executive.clock import SimClock
from behaviors.executive.fast_tick import FastBehaviour
from behaviors.executive.placing import drop_offset
from behaviors.executive.ports import (
    GraspPoint,
    Motion,
    MotionKind,
    MotionRequest,
    PhysicsFault,
    TwinPort,
)
from behaviors.executive.task import TaskAction, TaskModel


class MotionLeaf(FastBehaviour):
    """One motion of the planned action.

    Args:
        name: behaviour name.
        kind: ``grasp`` (at the action's grasp point, with its depth and hand
            configuration), ``remove_grasp`` (the specialised grasp), ``lift``
            ``leave`` (on the action's target: the other area or the basket) or
            ``settle`` (wait until the garments are at rest).
    """

    def __init__(self, name: str, kind: MotionKind) -> None:
        super().__init__(name=name)
        self.kind: MotionKind = kind
        self.board = self.attach_blackboard_client(name=name)
        self.board.register_key(key=keys.ACTION, access=Access.READ)
        self.board.register_key(key=keys.GRASP_POINTS, access=Access.READ)
        self.board.register_key(key=keys.CLOTH_CENTRES, access=Access.READ)
        self.board.register_key(key=keys.OUTCOME, access=Access.WRITE)
        self.board.register_key(key=keys.REASON, access=Access.WRITE)
        self._twin: TwinPort | None = None
        self._clock: SimClock | None = None
        self._model: TaskModel | None = None
        self._motion: Motion | None = None
        self._refused = ""

    def setup(self, **kwargs: Any) -> None:
        """Take ``twin``, ``clock`` and ``model``."""
        self._twin = kwargs["twin"]
        self._clock = kwargs["clock"]
        self._model = kwargs["model"]

    def _request(self, action: TaskAction) -> MotionRequest | str:
        """The twin request for this motion, or why there is none."""
        if self.kind in ("lift", "settle"):
            return MotionRequest(kind=self.kind, place=action.source)
        kind = action.point_kind
        points: dict[tuple[str, str], GraspPoint] = self.board.get(keys.GRASP_POINTS)
        point = points.get((action.source, kind))
        if self.kind == "leave":
            if point is None or action.target == "basket":
                return MotionRequest(kind="leave", place=action.target)
            centres = (
                self.board.get(keys.CLOTH_CENTRES) if self.board.exists(keys.CLOTH_CENTRES) else {}
            )
            offset = drop_offset(point, centres.get(action.source))
            return MotionRequest(kind="leave", place=action.target, drop_offset_m=offset)
        if point is None:
            return f"no {kind} grasp point in the {action.source} area"
        return MotionRequest(
            kind=self.kind, place=action.source, point=point, depth=action.depth, hand=action.hand
        )

    def initialise(self) -> None:
        """Start the motion on the twin (no physics step yet)."""
        assert self._twin is not None and self._model is not None, "setup() not called"
        self._motion = None
        self._refused = ""
        action = self._model.actions[self.board.get(keys.ACTION)]
        request = self._request(action)
        if isinstance(request, str):
            self._refused = request
            return
        self._motion = self._twin.start(request)
        self.feedback_message = "started"

    def update(self) -> Status:
        """Step the twin once (if this tick has not stepped yet) and report."""
        assert self._clock is not None, "setup() not called"
        if self._refused:
            self.feedback_message = self._refused
            return Status.FAILURE
        assert self._motion is not None
        if not self._clock.claim_step():
            self.feedback_message = "waiting for the next tick"
            return Status.RUNNING
        try:
            status = self._motion.step()
        except PhysicsFault as fault:
            self._motion = None
            self.feedback_message = f"physics fault {fault}"
            self.board.set(keys.OUTCOME, "aborted")
            self.board.set(keys.REASON, f"physics fault during {self.name}: {fault}")
            return Status.FAILURE
        if status.state == "running":
            self.feedback_message = "moving"
            return Status.RUNNING
        self._motion = None
        if status.state == "success":
            self.feedback_message = "done"
            return Status.SUCCESS
        self.feedback_message = status.reason or "failed"
        return Status.FAILURE

    def terminate(self, new_status: Status) -> None:
        """Interrupted while running: tell the twin to stop commanding the arm."""
        if new_status == Status.INVALID and self._motion is not None:
            self._motion.cancel()
        self._motion = None
