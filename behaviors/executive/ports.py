"""The executive's ports: the small interfaces it needs from the twin, perception and planner.

The tree only talks to these protocols.  Adapters in ``behaviors.adapters``
wrap the real packages; ``tests/behaviors/fakes.py`` holds scripted fakes.
Records here are the executive's own vocabulary, so that a change of API in
another package touches one adapter, not the tree.

Areas are ``"left"`` and ``"right"`` (table areas) and ``"basket"``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal, Protocol

import numpy as np
from numpy.typing import NDArray

Area = Literal["left", "right"]
Place = Literal["left", "right", "basket"]
PointKind = Literal["highest", "wrinkle"]
MotionKind = Literal["grasp", "remove_grasp", "lift", "leave", "settle"]
MotionState = Literal["running", "success", "failure"]

FloatArray = NDArray[np.float64]


class PhysicsFault(Exception):
    """The simulation broke (a named watchdog fired); the episode is *aborted*.

    Attributes:
        name: the watchdog's name, e.g. ``"nan_state"`` or ``"penetration"``.
    """

    def __init__(self, name: str, detail: str = "") -> None:
        super().__init__(f"{name}: {detail}" if detail else name)
        self.name = name
        self.detail = detail


@dataclass(frozen=True)
class GraspPoint:
    """A point to grasp, world frame, metres."""

    x: float
    y: float
    z: float


@dataclass(frozen=True)
class MotionRequest:
    """One motion for the twin to execute.

    Attributes:
        kind: ``grasp`` (a move action's grasp), ``remove_grasp`` (the specialised
            single-garment grasp), ``lift``, ``leave`` or ``settle`` (step until
            the garments are at rest).
        place: for grasps the area grasped in; for ``leave`` where to drop
            (the other area or ``basket``); for ``lift`` and ``settle`` the
            action's source area (informative only).
        point: grasp point (world, metres); ``None`` for lift and leave.
        depth: ``"deep"`` or ``"shallow"`` (grasps); ``""`` otherwise.
        hand: hand configuration name (grasps); ``""`` otherwise.
        drop_offset_m: for ``leave`` on an area, ``(dx, dy)`` metres: let go this
            far from the area's centre (``behaviors.executive.placing``).
    """

    kind: MotionKind
    place: Place
    point: GraspPoint | None = None
    depth: str = ""
    hand: str = ""
    drop_offset_m: tuple[float, float] = (0.0, 0.0)


@dataclass(frozen=True)
class MotionStatus:
    """What a motion reports after one simulation step.

    Attributes:
        state: ``running`` (more steps needed), ``success`` or ``failure``.
        reason: why it failed (empty otherwise), e.g. ``"fingers closed on nothing"``.
    """

    state: MotionState
    reason: str = ""


class Motion(Protocol):
    """A started, step-budgeted motion."""

    def step(self) -> MotionStatus:
        """Advance the simulation at most one step; may raise :class:`PhysicsFault`.

        A motion may end without stepping (e.g. an unreachable target is
        refused before the arm moves); the runner then idles one step.
        """
        ...

    def cancel(self) -> None:
        """Stop commanding the arm (the tree interrupted the motion); no step is taken."""
        ...


@dataclass(frozen=True)
class GroundTruth:
    """The twin's truth, read only for scoring, never shown to the planner.

    Attributes:
        left: garments lying in the left area.
        right: garments lying in the right area.
        basket: garments in the basket.
        elsewhere: garments neither on the table nor in the basket (lost off the
            table, or in the hand mid-motion).
        stray: garments on the table but in neither area (no majority of their
            cloth in one): the planner's model has no place for them.
        places: where each garment lies, in the scenario's garment order (one of
            ``left``, ``right``, ``basket``, ``elsewhere``, ``stray``); empty when
            the source does not say (a fake, a log written before it existed).
            Two garments that change place together in one move travelled as one.
    """

    left: int
    right: int
    basket: int
    elsewhere: int
    stray: int = 0
    places: tuple[str, ...] = ()


class TwinPort(Protocol):
    """The simulated world, as the executive uses it."""

    @property
    def time_step_s(self) -> float:
        """Simulated seconds per physics step."""
        ...

    @property
    def steps(self) -> int:
        """Physics steps taken so far (the simulation clock)."""
        ...

    def capture(self) -> object:
        """Render the camera: an RGB-D frame (``perception.frame.Frame`` for the real twin)."""
        ...

    def start(self, request: MotionRequest) -> Motion:
        """Begin a motion; it moves the world only when stepped."""
        ...

    def step_idle(self) -> None:
        """Advance the simulation one step with the arm holding still."""
        ...

    def ground_truth(self) -> GroundTruth:
        """Read the truth (scoring only)."""
        ...

    def close(self) -> None:
        """Release the simulator (physics clients)."""
        ...


@dataclass(frozen=True)
class Percept:
    """What perception made of one frame.

    Attributes:
        seen_left: garments seen in the left area (0, 1, 2, ...; not bucketed).
        seen_right: garments seen in the right area.
        grasp_points: ``(area, kind)`` → grasp point, for the areas where one was found.
        stray_seen: garments seen on the table outside both areas (logged
            only: the POMDP has no place for them).
        stray_area_m2: visible cloth on the table outside both areas, m².
        stray_near: ``(left, right)``: the stray garments nearer each area.
        stray_points: ``(area, kind)`` → the highest point of the stray cloth
            nearer ``area`` (both kinds: the wrinkle map covers the areas only).
        cloth_masks: ``(left, right)``, each ``(H, W)`` bool: the pixels of the
            garments counted in that area (for pictures only; None when unknown).
        other_grasp_points: ``(area, kind)`` → further points to grasp there, best
            first, each away from the better ones (where to go when a grasp at
            the best point took nothing: ``behaviors.executive.regrasp``).
        cloth_centres: area → ``(x, y)`` world metres, the centre of the visible
            cloth counted there (where to drop a garment grasped there:
            ``behaviors.executive.placing``); areas with no cloth left out.
    """

    seen_left: int
    seen_right: int
    grasp_points: dict[tuple[Area, PointKind], GraspPoint]
    stray_seen: int = 0
    stray_area_m2: float = 0.0
    stray_near: tuple[int, int] = (0, 0)
    stray_points: dict[tuple[Area, PointKind], GraspPoint] = field(default_factory=dict)
    cloth_masks: tuple[NDArray[np.bool_], NDArray[np.bool_]] | None = field(
        default=None, compare=False, repr=False
    )
    other_grasp_points: dict[tuple[Area, PointKind], tuple[GraspPoint, ...]] = field(
        default_factory=dict
    )
    cloth_centres: dict[Area, tuple[float, float]] = field(default_factory=dict)

    def seen(self, area: Area) -> int:
        """Garments seen in ``area``."""
        return self.seen_left if area == "left" else self.seen_right


class PerceptionPort(Protocol):
    """Frame → garments seen per area and grasp points per area."""

    def perceive(self, frame: object) -> Percept:
        """Analyse one frame."""
        ...


@dataclass(frozen=True)
class BeliefStep:
    """A belief after an update.

    Attributes:
        belief: ``(S,)`` float64, sums to 1.
        note: how it was obtained when not by the plain Bayes rule (e.g. the
            floor recovery after a zero-likelihood observation); ``""`` otherwise.
    """

    belief: FloatArray
    note: str = ""


class PlannerPort(Protocol):
    """Belief → action; belief update."""

    @property
    def name(self) -> str:
        """``"pomdp"``, ``"mdp"`` or a diagnostic planner's name (oracle, random, greedy)."""
        ...

    def initial_belief(self) -> FloatArray:
        """The belief before the first action, ``(S,)``."""
        ...

    def update(self, belief: FloatArray, action: int | None, observation: int) -> BeliefStep:
        """The belief after ``action`` (``None`` before the first one) and ``observation``."""
        ...

    def action(self, belief: FloatArray) -> int:
        """The index of the next action."""
        ...
