"""Step-budgeted, resumable motions: grasp, lift, leave, the remove grasp, settle.

A motion is an object whose :meth:`Motion.step` advances the world by one
physics step (through ``Twin.step``) and returns a :class:`MotionStatus`:
RUNNING, then SUCCESS or FAILURE with a reason.  Nothing blocks, so a
behaviour tree can tick a motion once per tick; calling ``step()`` on a
finished motion returns its final status without stepping.

- FAILURE (with a reason) — the target cannot be reached (checked with the
  arm's IK before the arm moves); the world is unchanged.
- :class:`twin.errors.HandStuckFault` — a motion ran past its step budget.
- Any other :class:`twin.errors.TwinFault` comes from the watchdog.

Motions move the hand pointing down along straight Cartesian lines at
``TRANSIT_SPEED_M_S``, ``APPROACH_SPEED_M_S`` into the pile, out of it for the
first ``PEEL_M`` of a lift and for the last ``LAND_M`` above a drop, and
``FREE_SPEED_M_S`` up and down in between (cloth hanging free in the air), by
IK and joint motors, one waypoint per step.
"""

from __future__ import annotations

import enum
from collections.abc import Generator, Sequence
from dataclasses import dataclass
from typing import Protocol

import numpy as np
from numpy.typing import NDArray

from twin import layout, pile
from twin._pybullet import pb
from twin.actions import GraspDepth, Target
from twin.arm import DOWN, REACH_TOLERANCE_M, Arm
from twin.config import TwinConfig
from twin.errors import TwinInputError
from twin.hand import (
    CLOSED_FLEX_RAD,
    CONFIGURATIONS,
    REMOVE_CONFIGURATION,
    HandConfiguration,
)
from twin.step_ledger import IDLE, StepLedger
from twin.watchdog import Watchdog, check_budget


class Twin(Protocol):
    """What a motion needs of the world it moves in (``twin.scene.Twin`` is one).

    A protocol, not an import of twin/scene.py, which imports this module.
    """

    arm: Arm | None
    dt: float
    steps: int
    watchdog: Watchdog
    carried: tuple[int, ...]
    held_configuration: HandConfiguration
    config: TwinConfig
    ledger: StepLedger

    def step(self) -> None:
        """Advance the world one physics step."""

    def grip(
        self,
        configuration: HandConfiguration,
        below_m: float = ...,
        top_layer_only: bool = ...,
        shallow: bool = ...,
    ) -> tuple[int, ...]:
        """Anchor the cloth in the grip volume; the garments held."""
        ...

    def release(self) -> None:
        """Let go of every held node."""

    def holds_cloth(self) -> bool:
        """Is any cloth node anchored to the hand?"""
        ...

    def retire_in_basket(self) -> tuple[int, ...]:
        """Retire the garments lying wholly in the basket, if the twin does that."""
        ...

    def park_resting(self, look: bool = ...) -> tuple[int, ...]:
        """Take the resting garments no hand holds out of the solve, if the twin does that."""
        ...

    def unpark(self) -> tuple[int, ...]:
        """Put every parked garment back in the solve."""
        ...

    def record_carried(self) -> None:
        """Note what the hand carries now."""

    def untangle_held(self) -> int:
        """Undo crossings between held and free garments; the nodes moved."""
        ...


#: The loaded transit's top speed, m/s (its ramps: ``GraspPhysics.transit_accel_m_s2``).
TRANSIT_SPEED_M_S = 1.6
#: Transit speed with nothing in the hand (to a grasp, back home), metres per second.
EMPTY_SPEED_M_S = 2.4
APPROACH_SPEED_M_S = 0.5
#: Vertical speed of a lift above ``PEEL_M`` and of a descent down to ``LAND_M``
#: above the drop pose, metres per second.
FREE_SPEED_M_S = 1.2
#: A lift rises this far at ``APPROACH_SPEED_M_S`` first (the gripped garment peels
#: off what lies under it), metres.
PEEL_M = 0.08
#: A descent covers its last this-far above the drop pose at ``APPROACH_SPEED_M_S``
#: (the hanging cloth touches down), metres.
LAND_M = 0.12
#: The flange counts as arrived within this distance of its goal, metres.
ARRIVED_M = 0.008
#: Fingertips this high above the grasp point before descending, metres.
APPROACH_ABOVE_M = 0.05

#: Lowest fingertip height above the table a lift settles for, metres.
MIN_LIFT_HEIGHT_M = 0.16

#: Steps the hand holds still at the top of a lift before what it carries is noted.
HOLD_AFTER_LIFT_STEPS = 30
#: During that hold, undo the crossings between the held garments and the others
#: (``Twin.untangle_held``): a garment whose cloth went through the gripped one
#: would otherwise hang on it by the crossing and travel with it, move after move.
UNTANGLE_IN_AIR = True
#: Steps the hand holds still at the drop pose before letting go.
HOLD_BEFORE_RELEASE_STEPS = 20
#: Steps the hand waits over the basket, at carrying height, before it goes down.
HOLD_OVER_BASKET_STEPS = 60

#: How far (metres, per axis) a drop on an area may be moved from the area's centre:
#: the areas are 0.40 x 0.42 m, so the grip centre stays 0.10 m inside their edges.
MAX_DROP_OFFSET_M = 0.10

GRASP_BUDGET = 1500
LIFT_BUDGET = 600
LEAVE_BUDGET = 2400
#: How often a carry looks for resting cloth to take out of the solve, steps.
PARK_EVERY_STEPS = 10


class Status(enum.Enum):
    """Where a motion stands."""

    RUNNING = "running"
    SUCCESS = "success"
    FAILURE = "failure"


@dataclass(frozen=True)
class MotionStatus:
    """A motion's state after a step.

    Attributes:
        state: running, success or failure.
        reason: why it failed (or a short note on success); "" while running.
        steps: physics steps the motion has taken.
    """

    state: Status
    reason: str
    steps: int

    @property
    def done(self) -> bool:
        """Has the motion ended (success or failure)?"""
        return self.state is not Status.RUNNING

    @property
    def succeeded(self) -> bool:
        """Did it end in success?"""
        return self.state is Status.SUCCESS


# A motion body yields after every physics step and returns (succeeded, reason).
Body = Generator[None, None, tuple[bool, str]]
Steps = Generator[None, None, None]


def _phase(twin: Twin, name: str, steps: Steps) -> Steps:
    """``steps``, booked to the phase ``name`` in ``twin.ledger`` (twin/step_ledger.py)."""
    twin.ledger.phase = name
    yield from steps


class Motion:
    """A resumable motion: call :meth:`step` until ``status.done``."""

    def __init__(self, name: str, twin: Twin, body: Body, budget: int) -> None:
        self.name = name
        self._twin = twin
        self._body = body
        self.budget = budget
        self.status = MotionStatus(Status.RUNNING, "", 0)

    def step(self) -> MotionStatus:
        """Advance one physics step (unless finished) and return the status."""
        if self.status.done:
            return self.status
        steps = self.status.steps
        try:
            next(self._body)
            steps += 1
            assert self._twin.arm is not None
            check_budget(self._twin.steps, self._twin.arm.body, self.name, steps, self.budget)
            self.status = MotionStatus(Status.RUNNING, "", steps)
        except StopIteration as stop:
            ok, reason = stop.value
            self._twin.ledger.phase = IDLE
            self.status = MotionStatus(Status.SUCCESS if ok else Status.FAILURE, reason, steps)
        return self.status


def _hand_rotation() -> NDArray[np.float64]:
    return np.array(pb.getMatrixFromQuaternion(pb.getQuaternionFromEuler(DOWN))).reshape(3, 3)


def flange_for_grip(
    point: NDArray[np.float64], tip_z: float, config: HandConfiguration
) -> NDArray[np.float64]:
    """Flange position putting the grip centre over ``point`` with fingertips at ``tip_z``."""
    tips = config.fingertips(config.preshape_flex_rad)
    centre_hand = np.array([tips[:, 0].mean(), tips[:, 1].mean(), config.tip_depth_m()])
    offset = _hand_rotation() @ centre_hand  # hand frame → world
    return np.array([point[0], point[1], tip_z]) - offset


def path_fractions(length_m: float, speed: float, dt: float, accel: float | None) -> NDArray:
    """``(n,)`` the fraction of a straight path covered after each of its ``n`` steps.

    Without ``accel``: constant ``speed`` (m/s) from the first step to the last.
    With it: a trapezoidal speed profile, speeding up and slowing down at ``accel``
    (m/s²) with at most ``speed`` in between (a triangle when the path is too short
    to reach it).  The last fraction is 1.
    """
    if length_m <= 0.0:
        return np.ones(1)
    if accel is None:
        n = max(1, int(np.ceil(length_m / (speed * dt))))
        return np.arange(1, n + 1) / n
    top = min(speed, float(np.sqrt(accel * length_m)))
    ramp_s = top / accel
    cruise_s = (length_m - top * ramp_s) / top
    total_s = 2 * ramp_s + cruise_s
    t = np.arange(1, max(1, int(np.ceil(total_s / dt))) + 1) * dt
    t = np.minimum(t, total_s)
    up = 0.5 * accel * np.minimum(t, ramp_s) ** 2
    cruise = top * np.clip(t - ramp_s, 0.0, cruise_s)
    down_t = np.clip(t - ramp_s - cruise_s, 0.0, ramp_s)
    down = top * down_t - 0.5 * accel * down_t**2
    out: NDArray = np.minimum((up + cruise + down) / length_m, 1.0)
    out[-1] = 1.0
    return out


def _move(
    twin: Twin, goal: NDArray[np.float64], speed: float, accel: float | None = None
) -> Generator[None, None, None]:
    """Move the flange in a straight line to ``goal``, one step per yield: at ``speed``
    (m/s), or with ``accel`` (m/s²) up to it and down from it (:func:`path_fractions`)."""
    assert twin.arm is not None
    arm = twin.arm
    start = arm.flange()
    length = float(np.linalg.norm(goal - start))
    for fraction in path_fractions(length, speed, twin.dt, accel):
        arm.track(start + (goal - start) * fraction)
        twin.step()
        yield
    while float(np.linalg.norm(arm.flange() - goal)) > ARRIVED_M:
        arm.track(goal)
        twin.step()
        yield


def _travel(
    twin: Twin, goal: NDArray[np.float64], speed: float, accel: float | None = None
) -> Generator[None, None, None]:
    """:func:`_move`, except that a hand holding no cloth is put at ``goal`` at once
    (:meth:`twin.arm.Arm.teleport`, no physics step): the hand has no collision
    shapes, so its travel moves nothing, and the steps it took were only time in
    which cloth at rest lay still or released cloth fell (a settle steps that)."""
    assert twin.arm is not None
    if twin.holds_cloth() or not twin.arm.teleport(goal, ARRIVED_M):
        yield from _move(twin, goal, speed, accel)


def _fingers(twin: Twin, config: HandConfiguration, flex: float) -> Generator[None, None, None]:
    assert twin.arm is not None
    twin.arm.set_fingers(config, flex)
    while not twin.arm.fingers_settled():
        twin.step()
        yield


def _unreachable(twin: Twin, goals: dict[str, NDArray[np.float64]]) -> str:
    """'' if every goal is reachable, else the reason naming the first one that is not."""
    assert twin.arm is not None
    for label, goal in goals.items():
        residual = twin.arm.reach_residual(goal)
        if residual > REACH_TOLERANCE_M:
            where = ", ".join(f"{v:.3f}" for v in goal)
            return f"unreachable: {label} flange ({where}) m, IK leaves {residual:.3f} m"
    return ""


def _configuration(name: str) -> HandConfiguration:
    if name not in CONFIGURATIONS:
        raise TwinInputError(
            f"options: hand_configuration: expected one of {sorted(CONFIGURATIONS)}, found {name!r}"
        )
    return CONFIGURATIONS[name]


def _grasp_body(
    twin: Twin,
    point: NDArray[np.float64],
    below_m: float | None,
    config: HandConfiguration,
    remove: bool = False,
) -> Body:
    """Grasp with fingertips ``below_m`` under the point (None: deep, near the table).

    The depths, and whether fingertips that end down at the table sweep the
    cloth lying flat there, come from the world's ``twin.config.grasps``
    (:class:`twin.grasp_physics.GraspPhysics`)."""
    physics = twin.config.grasps
    table = layout.TABLE_TOP_Z
    floor = table + physics.deep_clearance_m
    tip_z = floor if below_m is None else max(float(point[2]) - below_m, floor)
    at_table = tip_z <= floor + 1e-9
    sweeps = below_m is None or physics.sweeps_table(remove)
    # fingertips down at the table sweep up what lies flat on it: the grip reaches the top
    reach = physics.deep_clearance_m + physics.pad_reach_m if at_table and sweeps else None
    grip_below = physics.pad_reach_m if reach is None else reach
    down = flange_for_grip(point, tip_z, config)
    reason = _unreachable(twin, {"at grasp depth": down})
    if reason:
        return False, reason
    # approach from APPROACH_ABOVE_M over the point, or lower where that is out of reach
    for rise in (APPROACH_ABOVE_M, 0.04, 0.03):
        above = flange_for_grip(point, float(point[2]) + rise, config)
        reason = _unreachable(twin, {"above the grasp point": above})
        if not reason:
            break
    if reason:
        return False, reason
    assert twin.arm is not None
    twin.release()
    twin.carried = ()  # the last grasp is this one now
    twin.arm.set_fingers(config, config.preshape_flex_rad)
    yield from _phase(twin, "travel to grasp", _travel(twin, above, EMPTY_SPEED_M_S))
    yield from _phase(twin, "preshape", _fingers(twin, config, config.preshape_flex_rad))
    yield from _phase(twin, "approach", _move(twin, down, APPROACH_SPEED_M_S))
    # the grip rule: nodes inside the closing fingers (a deep grasp: all of them)
    shallow = below_m is not None and not remove
    held = twin.grip(config, grip_below, top_layer_only=below_m is not None, shallow=shallow)
    twin.held_configuration = config
    yield from _phase(twin, "close", _fingers(twin, config, CLOSED_FLEX_RAD))
    return True, f"hand closed ({'holding cloth' if held else 'empty'})"


def grasp(twin: Twin, point: NDArray[np.float64], depth: GraspDepth, configuration: str) -> Motion:
    """Approach ``point`` from above, descend to ``depth``, close the hand."""
    if point.shape != (3,) or not np.all(np.isfinite(point)):
        raise TwinInputError(f"options: point: expected 3 finite numbers, found {point}")
    config = _configuration(configuration)
    below = None if depth is GraspDepth.DEEP else twin.config.grasps.shallow_below_m
    return Motion("grasp", twin, _grasp_body(twin, point, below, config), GRASP_BUDGET)


def remove_grasp(twin: Twin, point: NDArray[np.float64]) -> Motion:
    """The remove actions' specialised grasp: a narrow opposed pinch with the fingertips
    ``grasps.remove_below_m`` under ``point`` (between shallow and deep: into a lone
    garment's folds, without reaching under a pile's lower layers)."""
    if point.shape != (3,) or not np.all(np.isfinite(point)):
        raise TwinInputError(f"options: point: expected 3 finite numbers, found {point}")
    config = CONFIGURATIONS[REMOVE_CONFIGURATION]
    body = _grasp_body(twin, point, twin.config.grasps.remove_below_m, config, remove=True)
    return Motion("remove grasp", twin, body, GRASP_BUDGET)


def _lift_body(twin: Twin) -> Body:
    assert twin.arm is not None
    goal = twin.arm.flange().copy()
    config = twin.held_configuration
    reason = ""
    # the carrying height, or the highest reachable one below it (the areas' far
    # corners are out of reach at the full height)
    for height in np.arange(layout.CARRY_HEIGHT_M, MIN_LIFT_HEIGHT_M - 1e-9, -0.02):
        goal[2] = layout.TABLE_TOP_Z + float(height) + config.tip_depth_m()
        reason = _unreachable(twin, {"at carrying height": goal})
        if not reason:
            break
    if reason:
        return False, reason
    if not twin.holds_cloth():  # an empty hand lifts nothing: no time passes
        yield from _phase(twin, "lift", _travel(twin, goal, FREE_SPEED_M_S))
        twin.record_carried()
        return True, "lifted (empty hand)"
    peel = twin.arm.flange().copy()
    peel[2] = min(float(goal[2]), float(peel[2]) + PEEL_M)
    yield from _phase(twin, "peel", _move(twin, peel, APPROACH_SPEED_M_S))
    yield from _phase(twin, "lift", _move(twin, goal, FREE_SPEED_M_S))
    # cloth that only hangs on the gripped garment by a fold slides off here, not on
    # the way across the table (where it fell on the border between the areas)
    hold = _hold(twin, goal, HOLD_AFTER_LIFT_STEPS, untangle=UNTANGLE_IN_AIR)
    yield from _phase(twin, "hold after lift", hold)
    twin.record_carried()
    return True, "lifted"


def lift(twin: Twin) -> Motion:
    """Raise the hand straight up to the carrying height (or the highest reachable
    one down to MIN_LIFT_HEIGHT_M); record what it carries."""
    return Motion("lift", twin, _lift_body(twin), LIFT_BUDGET)


def _hold(
    twin: Twin, flange: NDArray[np.float64], steps: int, untangle: bool = False
) -> Generator[None, None, None]:
    """Keep the flange at ``flange`` for ``steps`` physics steps (``untangle``: undo
    the crossings between held and free cloth before each step)."""
    assert twin.arm is not None
    for _ in range(steps):
        if untangle:
            twin.untangle_held()
        twin.arm.track(flange)
        twin.step()
        yield


def drop_spot(target: Target, offset_m: Sequence[float]) -> NDArray[np.float64]:
    """``(3,)`` where the grip centre lets go over ``target``: the basket's centre, or
    the area's centre moved by ``offset_m`` (each axis bounded by MAX_DROP_OFFSET_M)."""
    if target is Target.BASKET:
        return np.asarray(layout.BASKET.centre, dtype=np.float64)
    bounds = layout.LEFT_AREA if target is Target.LEFT else layout.RIGHT_AREA
    spot = np.array(layout.area_centre(bounds), dtype=np.float64)
    spot[:2] += np.clip(
        np.asarray(offset_m, dtype=np.float64), -MAX_DROP_OFFSET_M, MAX_DROP_OFFSET_M
    )
    return spot


def _leave_body(twin: Twin, target: Target, offset_m: Sequence[float]) -> Body:
    assert twin.arm is not None
    config = twin.held_configuration
    if target is Target.BASKET:
        drop_tip_z = layout.BASKET.floor_z + layout.BASKET_DROP_HEIGHT_M
    else:
        drop_tip_z = layout.TABLE_TOP_Z + layout.DROP_HEIGHT_M
    carry_tip_z = layout.TABLE_TOP_Z + layout.CARRY_HEIGHT_M
    reason = ""
    for spot in (drop_spot(target, offset_m), drop_spot(target, (0.0, 0.0))):
        over = flange_for_grip(spot, carry_tip_z, config)
        drop = flange_for_grip(spot, drop_tip_z, config)
        reason = _unreachable(twin, {f"over the {target.value}": over, "at drop height": drop})
        if not reason:
            break
    if reason:
        return False, reason
    if not twin.holds_cloth():  # an empty hand carries nothing: no time passes
        twin.release()
        twin.arm.set_fingers(config, config.preshape_flex_rad)
        yield from _phase(twin, "return home", _travel(twin, layout.HOME_FLANGE, EMPTY_SPEED_M_S))
        return True, f"left at the {target.value} (empty hand)"
    try:
        return (yield from _loaded_leave(twin, target, over, drop))
    finally:
        twin.unpark()


def _loaded_leave(
    twin: Twin, target: Target, over: NDArray[np.float64], drop: NDArray[np.float64]
) -> Body:
    """The leave with cloth in the hand: carry, (hold over the basket), descend, land,
    hold, release, return home.  Resting cloth may leave the solve during the carry
    (``TwinConfig.park_resting``); it comes back before the load comes down on the table."""
    assert twin.arm is not None
    config = twin.held_configuration
    accel = twin.config.grasps.transit_accel_m_s2
    yield from _phase(twin, "carry", _parking(twin, _move(twin, over, TRANSIT_SPEED_M_S, accel)))
    if target is Target.BASKET:
        # a garment still swinging from the transit catches on the rim on the way down
        hold = _hold(twin, over, HOLD_OVER_BASKET_STEPS)
        yield from _phase(twin, "hold over basket", _parking(twin, hold))
    else:
        twin.unpark()  # the load comes down on the table's cloth
    land = drop.copy()
    land[2] = min(float(over[2]), float(drop[2]) + LAND_M)
    yield from _phase(twin, "descend", _move(twin, land, FREE_SPEED_M_S))
    yield from _phase(twin, "land", _move(twin, drop, APPROACH_SPEED_M_S))
    # let the hanging cloth stop swinging
    yield from _phase(twin, "hold before release", _hold(twin, drop, HOLD_BEFORE_RELEASE_STEPS))
    twin.release()
    # the hand has no collision shapes, so the empty hand leaves the released cloth
    # at once (the settle that follows steps the cloth's fall)
    twin.arm.set_fingers(config, config.preshape_flex_rad)
    if target is Target.BASKET:  # up out of the basket first
        yield from _phase(twin, "return home", _travel(twin, over, TRANSIT_SPEED_M_S))
    yield from _phase(twin, "return home", _travel(twin, layout.HOME_FLANGE, EMPTY_SPEED_M_S))
    return True, f"left at the {target.value}"


def _parking(twin: Twin, steps: Generator[None, None, None]) -> Generator[None, None, None]:
    """``steps``, taking the resting cloth out of the solve every PARK_EVERY_STEPS
    (``Twin.park_resting``: nothing unless the twin parks)."""
    for count, _ in enumerate(steps, start=1):
        twin.park_resting(look=count % PARK_EVERY_STEPS == 0)
        yield


def leave(twin: Twin, target: Target, offset_m: Sequence[float] = (0.0, 0.0)) -> Motion:
    """Carry to the other area or the basket, let go above it, return home (on an
    area, let go ``offset_m`` from its centre: :func:`drop_spot`)."""
    return Motion("leave", twin, _leave_body(twin, target, offset_m), LEAVE_BUDGET)


def _settle_body(twin: Twin, budget: int, centroid_speed_m_s: float, phase: str) -> Body:
    twin.ledger.phase = phase
    calm = 0
    for _ in range(budget):
        twin.step()
        yield
        twin.retire_in_basket()  # the settle waits only for the table's cloth
        dog = twin.watchdog
        # the centres first: the nodes' percentile is computed only when asked for
        slow = dog.centroid_speed_m_s < centroid_speed_m_s
        calm = calm + 1 if slow and dog.p95_speed_m_s < pile.REST_SPEED_M_S else 0
        if calm >= pile.REST_STEPS:
            return True, "at rest"
    return False, (
        f"not at rest within {budget} steps "
        f"(95th-percentile node speed {twin.watchdog.p95_speed_m_s:.3f} m/s, "
        f"fastest garment centre {twin.watchdog.centroid_speed_m_s:.4f} m/s)"
    )


def settle(
    twin: Twin,
    budget: int = pile.SETTLE_BUDGET_STEPS,
    centroid_speed_m_s: float = pile.REST_CENTROID_SPEED_M_S,
    phase: str = "settle",
) -> Motion:
    """Step until the pile is at rest (twin/pile.py): nodes' 95th-percentile speed below
    REST_SPEED_M_S and every garment's centre slower than ``centroid_speed_m_s``, for
    REST_STEPS steps in a row, within ``budget`` steps (booked to ``phase``)."""
    body = _settle_body(twin, budget, centroid_speed_m_s, phase)
    return Motion("settle", twin, body, budget + 1)
