"""Scripted fakes of the twin, perception and planner (named as fakes: no physics, no camera).

``FakeTwin`` keeps garment counts per area and executes motions in a fixed
number of steps; what each grasp catches comes from a script.  Used by the
tree tests to get exact, hand-checkable status traces.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np

from behaviors.episodes.scenario import Scenario
from behaviors.episodes.session import Components, SeedStreams
from behaviors.executive.ports import (
    Area,
    BeliefStep,
    FloatArray,
    GraspPoint,
    GroundTruth,
    MotionRequest,
    MotionStatus,
    Percept,
    PhysicsFault,
    PointKind,
)
from behaviors.executive.task import TaskAction, TaskModel

#: A grasp's scripted result: how many garments it catches, or a failure reason.
GraspScript = int | str


@dataclass(frozen=True)
class FakeFrame:
    """What the fake camera 'sees': the true counts (plus nothing else)."""

    left: int
    right: int


class FakeMotion:
    """Takes ``steps`` steps, then applies its effect and reports its result."""

    def __init__(
        self,
        twin: FakeTwin,
        steps: int,
        result: MotionStatus,
        effect: Callable[[], None] | None = None,
    ) -> None:
        self.twin = twin
        self.remaining = steps
        self.result = result
        self.effect = effect
        self.cancelled = False

    def step(self) -> MotionStatus:
        if self.remaining <= 0:  # refused before moving: no physics step
            return self.result
        for _ in range(self.twin.steps_per_call):
            self.twin.tick_physics()
        self.remaining -= 1
        if self.remaining > 0:
            return MotionStatus("running")
        if self.effect is not None:
            self.effect()
        return self.result

    def cancel(self) -> None:
        self.cancelled = True
        self.twin.cancelled += 1


@dataclass
class FakeTwin:
    """A scripted world: counts per area; grasps catch what ``grasps`` says, in order.

    Attributes:
        left, right, basket, held: garment counts (the ground truth).
        grasps: results of successive grasps (``int`` caught, ``str`` failure reason;
            a reason starting "unreachable" fails at once, without a physics step);
            when exhausted, a grasp catches one garment.
        motion_steps: physics steps every motion takes.
        fault_at_step: raise a :class:`PhysicsFault` on this physics step (1-based).
        steps: physics steps taken.
        calls: ``(kind, place)`` of every motion started.
        grasped_at: the point of every grasp started (``grasp`` and ``remove_grasp``).
        requests: every motion request, in order.
        steps_per_call: physics steps per ``Motion.step`` call (2 breaks lockstep).
        fail_settle: every settle motion fails ("not at rest").
        truth_reads: calls of ``ground_truth`` so far.
        rng: when the script is exhausted, grasps catch 0, 1 or 2 garments
            (p = 0.2, 0.6, 0.2) drawn from it (else always 1).
    """

    left: int = 0
    right: int = 3
    basket: int = 0
    held: int = 0
    grasps: list[GraspScript] = field(default_factory=list)
    motion_steps: int = 2
    fault_at_step: int | None = None
    steps: int = 0
    cancelled: int = 0
    calls: list[tuple[str, str]] = field(default_factory=list)
    grasped_at: list[GraspPoint | None] = field(default_factory=list)
    requests: list[MotionRequest] = field(default_factory=list)
    rng: np.random.Generator | None = None
    closed: bool = False
    steps_per_call: int = 1
    fail_settle: bool = False
    truth_reads: int = 0

    time_step_s: float = 0.01

    def tick_physics(self) -> None:
        self.steps += 1
        if self.fault_at_step is not None and self.steps == self.fault_at_step:
            raise PhysicsFault("fake_watchdog", f"scripted fault at step {self.steps}")

    def capture(self) -> FakeFrame:
        return FakeFrame(self.left, self.right)

    def _count(self, place: str) -> int:
        return int(getattr(self, place))

    def _move(self, source: str, target: str, n: int) -> None:
        setattr(self, source, self._count(source) - n)
        setattr(self, target, self._count(target) + n)

    def start(self, request: MotionRequest) -> FakeMotion:
        self.calls.append((request.kind, request.place))
        self.requests.append(request)
        if request.kind in ("grasp", "remove_grasp"):
            self.grasped_at.append(request.point)
            if self.grasps:
                script = self.grasps.pop(0)
            elif self.rng is not None:
                script = int(self.rng.choice(3, p=[0.2, 0.6, 0.2]))
            else:
                script = 1
            if isinstance(script, str):
                steps = 0 if script.startswith("unreachable") else self.motion_steps
                return FakeMotion(self, steps, MotionStatus("failure", script))
            caught = min(script, self._count(request.place))
            place = request.place
            return FakeMotion(
                self,
                self.motion_steps,
                MotionStatus("success"),
                lambda: self._move(place, "held", caught),
            )
        if request.kind == "leave":
            target = request.place
            return FakeMotion(
                self,
                self.motion_steps,
                MotionStatus("success"),
                lambda: self._move("held", target, self.held),
            )
        if request.kind == "settle" and self.fail_settle:
            return FakeMotion(self, self.motion_steps, MotionStatus("failure", "not at rest"))
        return FakeMotion(self, self.motion_steps, MotionStatus("success"))

    def step_idle(self) -> None:
        self.tick_physics()

    def ground_truth(self) -> GroundTruth:
        self.truth_reads += 1
        return GroundTruth(self.left, self.right, self.basket, elsewhere=self.held)

    def close(self) -> None:
        self.closed = True


@dataclass
class FakePerception:
    """Sees the true counts unless ``misses`` says otherwise; a grasp point wherever seen.

    Attributes:
        misses: successive ``(left, right)`` overrides of what is seen (then the truth).
        stray: ``(garments, m²)`` reported outside the areas in every percept.
        stray_near: ``(left, right)`` of those stray garments nearer each area
            (a grasp point for each side that has some).
        offers_others: also offer a further point of each kind, 0.05 m from the best
            (y + 0.05), wherever a garment is seen.

    The cloth seen in an area is centred 0.04 m from its highest point (at y = -0.04).
    """

    misses: list[tuple[int, int]] = field(default_factory=list)
    stray: tuple[int, float] = (0, 0.0)
    stray_near: tuple[int, int] = (0, 0)
    offers_others: bool = False

    def perceive(self, frame: object) -> Percept:
        assert isinstance(frame, FakeFrame)
        left, right = self.misses.pop(0) if self.misses else (frame.left, frame.right)
        points: dict[tuple[Area, PointKind], GraspPoint] = {}
        areas: list[tuple[Area, int, float]] = [("left", left, -0.3), ("right", right, 0.3)]
        for area, count, x in areas:
            if count > 0:
                points[(area, "highest")] = GraspPoint(x, 0.0, 0.05)
                points[(area, "wrinkle")] = GraspPoint(x, 0.02, 0.03)
        stray_points: dict[tuple[Area, PointKind], GraspPoint] = {}
        for area, count, x in (
            ("left", self.stray_near[0], -0.5),
            ("right", self.stray_near[1], 0.5),
        ):
            if count > 0:
                for kind in ("highest", "wrinkle"):
                    stray_points[(area, kind)] = GraspPoint(x, 0.0, 0.02)  # type: ignore[index]
        others = (
            {key: (GraspPoint(p.x, p.y + 0.05, p.z),) for key, p in points.items()}
            if self.offers_others
            else {}
        )
        return Percept(
            left,
            right,
            points,
            stray_seen=self.stray[0],
            stray_area_m2=self.stray[1],
            stray_near=self.stray_near,
            stray_points=stray_points,
            other_grasp_points=others,
            cloth_centres={area: (x, -0.04) for area, count, x in areas if count > 0},
        )


class ScriptedPlanner:
    """Plays a fixed list of actions; beliefs are one-hot on the observation (a fake)."""

    name = "scripted"

    def __init__(self, actions: Sequence[int], n_states: int = 25) -> None:
        self.script = list(actions)
        self.n_states = n_states
        self.updates: list[tuple[int | None, int]] = []

    def initial_belief(self) -> FloatArray:
        return np.full(self.n_states, 1.0 / self.n_states)

    def update(self, belief: FloatArray, action: int | None, observation: int) -> BeliefStep:
        self.updates.append((action, observation))
        out = np.zeros(self.n_states)
        out[observation] = 1.0
        return BeliefStep(out)

    def action(self, belief: FloatArray) -> int:
        return self.script.pop(0) if self.script else MOVE_RIGHT_TO_LEFT


MOVE_RIGHT_TO_LEFT, MOVE_LEFT_TO_RIGHT, REMOVE_LEFT, REMOVE_RIGHT = 0, 1, 2, 3

#: A four-action model for the tree tests.
FAKE_MODEL = TaskModel(
    actions=(
        TaskAction("move R->L highest deep", "move", "right", "highest", "deep", "h1"),
        TaskAction("move L->R wrinkle shallow", "move", "left", "wrinkle", "shallow", "h2"),
        TaskAction("remove left", "remove", "left", "highest", "shallow", "pinch"),
        TaskAction("remove right", "remove", "right", "highest", "shallow", "pinch"),
    )
)


class GreedyPlanner(ScriptedPlanner):
    """A fake policy: remove where one garment is seen alone, else move right to left."""

    def action(self, belief: FloatArray) -> int:
        left, right = divmod(int(np.argmax(belief)), 5)
        if left == 1:
            return REMOVE_LEFT
        if right == 1 and left == 0:
            return REMOVE_RIGHT
        return MOVE_RIGHT_TO_LEFT if right > 0 else MOVE_LEFT_TO_RIGHT


def fake_builder(scenario: Scenario, seeds: SeedStreams) -> Components:
    """Fakes for a scenario: all garments on the right, seeded random grasps."""
    return Components(
        twin=FakeTwin(right=len(scenario.garments), rng=seeds.twin),
        perception=FakePerception(),
        planner=GreedyPlanner([]),
        model=FAKE_MODEL,
    )
