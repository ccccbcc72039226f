"""The twin: one PyBullet world with table, basket, arm and hand, garments and camera.

Public API (what the behaviour tree and calibration call)::

    twin = Twin(config)              # connects its own physics client (DIRECT, or GUI)
    report = twin.make_pile()        # drop the garments, step until at rest
    frame = twin.capture()           # perception.frame.Frame from the Kinect-like camera
    motion = twin.grasp(point, GraspDepth.DEEP, "tripod-wide")
    while (status := motion.step()).state is Status.RUNNING:   # one physics step per call
        ...                          # (tick the tree)
    twin.lift(), twin.leave(Target.LEFT), twin.remove_grasp(point), twin.settle()
    twin.step()                      # idle one physics step (arm holds its targets)
    twin.steps, twin.dt              # the simulation clock: steps taken, seconds per step
    truth = twin.ground_truth()      # scoring / calibration only
    twin.close()

A motion that cannot reach its target returns FAILURE from its first
``step()`` without stepping the world; a motion past its step budget raises
:class:`twin.errors.HandStuckFault`.  Every physics call passes
``twin.client`` explicitly; several twins can live in one process.
:meth:`Twin.step` is the only place the world advances: it steps the
physics, puts the hand on the arm, and runs the watchdog, which raises a
:class:`twin.errors.TwinFault` (the caller ends the episode as aborted).
Same config and seed → the same node positions, bit for bit, for a twin
built in a fresh process (PyBullet's soft-body solver keeps process-wide
state: a second identical world in the same process drifts by millimetres).
"""

from __future__ import annotations

import os
import time
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from perception.frame import Frame
from twin import layout, pile
from twin._pybullet import pb
from twin.arm import EE_LINK, Arm
from twin.camera import KINECT, RgbdCapture, render
from twin.config import SoftWorld, TwinConfig
from twin.errors import PileFault, TwinInputError
from twin.garments import FRICTION, Garment, load_garment
from twin.hand import (
    CONFIGURATIONS,
    GRIP_BELOW_M,
    REMOVE_CONFIGURATION,
    HandConfiguration,
    grip_mask,
    heights_above_tips,
)
from twin.motions import GraspDepth, Motion, Target, grasp, leave, lift, remove_grasp, settle
from twin.penetration import max_penetration
from twin.step_ledger import StepLedger
from twin.truth import GroundTruth, ground_truth, in_basket
from twin.untangle import untangle
from twin.watchdog import Watchdog

#: Steps an action's settle may take (3 s): after a drop most piles rest within a
#: second; a jittering heap would otherwise hold the episode for 10 s per action.
ACTION_SETTLE_STEPS = 720
#: Cloth held by nothing that moves lower than this above the table top brings the
#: parked garments back into the solve (``Twin.park_resting``), metres.
PARK_CLEAR_M = 0.15

#: After an action the pile counts as at rest once no garment's centre moves faster
#: than this (with the nodes' 95th-percentile speed below pile.REST_SPEED_M_S), m/s.
#: Dropped cloth creeps at 4-10 mm/s for seconds on end (the deformable solver's
#: contacts have no true static friction); waiting for pile.REST_CENTROID_SPEED_M_S
#: (4 mm/s, the pile build's rule) made the settle half of an episode's steps
#: (default scenario, seed 7: 4,693 of 8,892) for a creep of a few millimetres.
ACTION_REST_CENTROID_SPEED_M_S = 0.01

#: A flap of cloth moved back through the garment it had crossed ends this far on
#: its own side of that garment, metres (the garments' collision margin).
UNTANGLE_CLEARANCE_M = 0.006
#: No node moves further than this in one step's untangling, metres (2.4 m/s): a
#: flap moved 15 cm at once (its far nodes lay far from the pierced cloth's plane)
#: once set a node off at 36 m/s (oracle, 5 garments, seed 609).
UNTANGLE_MAX_SHIFT_M = 0.01

#: Internal physics substeps per ``Twin.step`` (each of ``time_step_s / PHYSICS_SUBSTEPS``).
PHYSICS_SUBSTEPS = 2


def _boxes_overlap(nodes_a: NDArray[np.float64], nodes_b: NDArray[np.float64]) -> bool:
    """Whether two (N, 3) node sets' axis-aligned bounding boxes overlap."""
    return bool(
        np.all(nodes_a.min(axis=0) <= nodes_b.max(axis=0))
        and np.all(nodes_b.min(axis=0) <= nodes_a.max(axis=0))
    )


@dataclass(frozen=True)
class PileReport:
    """How building the pile went.

    Attributes:
        attempts: pile draws tried until the occlusion mode held.
        settle_steps: steps the accepted pile needed to come to rest.
        max_speed_m_s: fastest node speed at the last step, m/s.
        hidden: garment index that must be hidden (-1: none).
    """

    attempts: int
    settle_steps: int
    max_speed_m_s: float
    hidden: int


class Twin:
    """The simulated workcell; see the module docstring for the API."""

    def __init__(self, config: TwinConfig) -> None:
        self.config = config
        seeds = np.random.SeedSequence(config.seed).spawn(3)
        self._pile_rng = np.random.default_rng(seeds[0])
        self._noise_rng = np.random.default_rng(seeds[1])
        if config.gui and not os.environ.get("DISPLAY"):
            # PyBullet's GUI ends the whole process when it finds no X display
            raise TwinInputError(f"{config.source}: gui: needs a display, but DISPLAY is not set")
        self.client = pb.connect(pb.GUI if config.gui else pb.DIRECT)
        self.dt = config.time_step_s
        self.steps = 0
        self.garments: list[Garment] = []
        self.carried: tuple[int, ...] = ()
        #: Garments with nodes anchored by the last grip.
        self.held: tuple[int, ...] = ()
        #: The last grip's diagnostic: garment index -> (its mesh cell's area, m²; the
        #: heights above the fingertips, m, of its nodes in the fingers' triangle).
        self.last_grip: dict[int, tuple[float, tuple[float, ...]]] = {}
        self.held_configuration: HandConfiguration = CONFIGURATIONS[REMOVE_CONFIGURATION]
        self.watchdog = Watchdog(self.dt, pile.REST_SPEED_M_S)
        #: where the steps went (measured only: twin/step_ledger.py)
        self.ledger = StepLedger()
        #: the step count and the node positions its watchdog read (config order)
        self._stepped: tuple[int, list[NDArray[np.float64]]] = (-1, [])
        self.arm: Arm | None = None
        self._build_static()

    # -- world -----------------------------------------------------------------
    def _build_static(self) -> None:
        c = self.client
        if self.arm is not None:
            self.arm.close()
        if self.config.world is SoftWorld.DEFORMABLE:
            pb.resetSimulation(pb.RESET_USE_DEFORMABLE_WORLD, physicsClientId=c)
        else:
            pb.resetSimulation(physicsClientId=c)
        pb.setGravity(0, 0, -9.81, physicsClientId=c)
        pb.setTimeStep(self.dt, physicsClientId=c)
        # two internal substeps per step: with one, heaps of garments push nodes up to
        # 4 cm into the table; with two, about 1.5 cm (twin/worlds.py, docs/twin.md)
        pb.setPhysicsEngineParameter(numSubSteps=PHYSICS_SUBSTEPS, physicsClientId=c)
        if self.config.gui:
            pb.configureDebugVisualizer(pb.COV_ENABLE_GUI, 0, physicsClientId=c)
        self._add_floor()
        self._add_table()
        self._add_rim()
        self._add_basket()
        self.arm = Arm(c, self.dt)
        self._keep_cloth_on_rigid_friction()
        self.steps = 0
        self._stepped = (-1, [])
        self.garments = []
        self.carried = ()
        self.watchdog.reset()

    def _keep_cloth_on_rigid_friction(self) -> None:
        """Scale every rigid link's lateral friction by ``FRICTION / cloth_friction``: the
        solver multiplies the cloth's coefficient by the rigid body's, so cloth on the
        table, hand and basket keeps its default friction whatever cloth on cloth has."""
        scale = FRICTION / self.config.grasps.cloth_friction
        if scale == 1.0:
            return
        c = self.client
        for i in range(pb.getNumBodies(physicsClientId=c)):
            body = pb.getBodyUniqueId(i, physicsClientId=c)
            for link in range(-1, pb.getNumJoints(body, physicsClientId=c)):
                friction = pb.getDynamicsInfo(body, link, physicsClientId=c)[1]
                pb.changeDynamics(body, link, lateralFriction=friction * scale, physicsClientId=c)

    def _box(self, half: Sequence[float], pos: Sequence[float], rgba: Sequence[float]) -> int:
        c = self.client
        col = pb.createCollisionShape(pb.GEOM_BOX, halfExtents=list(half), physicsClientId=c)
        vis = pb.createVisualShape(
            pb.GEOM_BOX, halfExtents=list(half), rgbaColor=list(rgba), physicsClientId=c
        )
        return int(pb.createMultiBody(0, col, vis, basePosition=list(pos), physicsClientId=c))

    def _add_table(self) -> None:
        x0, x1, y0, y1 = layout.TABLE_EXTENT
        t = layout.TABLE_THICKNESS
        self.table = self._box(
            [(x1 - x0) / 2, (y1 - y0) / 2, t / 2],
            [(x0 + x1) / 2, (y0 + y1) / 2, layout.TABLE_TOP_Z - t / 2],
            [0.82, 0.80, 0.76, 1],
        )
        for area in (layout.LEFT_AREA, layout.RIGHT_AREA):  # flat visual marks, no collision
            vis = pb.createVisualShape(
                pb.GEOM_BOX,
                halfExtents=[(area.x_max - area.x_min) / 2, (area.y_max - area.y_min) / 2, 0.0005],
                rgbaColor=[0.70, 0.68, 0.64, 1],
                physicsClientId=self.client,
            )
            centre = layout.area_centre(area)
            pb.createMultiBody(
                0,
                -1,
                vis,
                basePosition=[centre[0], centre[1], layout.TABLE_TOP_Z - 0.0004],
                physicsClientId=self.client,
            )

    def _add_rim(self) -> None:
        # an upstand round the table top, RIM_GAP_M outside the areas: cloth pushed
        # or dragged to the table's edge, or sliding off a carried heap, stays on the table
        x0, x1, y0, y1 = layout.TABLE_EXTENT
        h, t = self.config.rim_height_m, layout.RIM_THICKNESS_M
        z = layout.TABLE_TOP_Z + h / 2
        grey = [0.55, 0.53, 0.50, 1]
        cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
        self._box([(x1 - x0) / 2 + t, t / 2, h / 2], [cx, y0 - t / 2, z], grey)
        self._box([(x1 - x0) / 2 + t, t / 2, h / 2], [cx, y1 + t / 2, z], grey)
        self._box([t / 2, (y1 - y0) / 2, h / 2], [x0 - t / 2, cy, z], grey)
        self._box([t / 2, (y1 - y0) / 2, h / 2], [x1 + t / 2, cy, z], grey)

    def _add_basket(self) -> None:
        b = layout.BASKET
        w, d, h, t = b.x_max - b.x_min, b.y_max - b.y_min, b.wall_height, 0.01
        cx, cy = (b.x_min + b.x_max) / 2, (b.y_min + b.y_max) / 2
        brown = [0.45, 0.30, 0.15, 1]
        self._box([w / 2 + t, d / 2 + t, t / 2], [cx, cy, b.floor_z - t / 2], brown)
        self._box([t / 2, d / 2 + t, h / 2], [b.x_min - t / 2, cy, b.floor_z + h / 2], brown)
        self._box([t / 2, d / 2 + t, h / 2], [b.x_max + t / 2, cy, b.floor_z + h / 2], brown)
        self._box([w / 2, t / 2, h / 2], [cx, b.y_min - t / 2, b.floor_z + h / 2], brown)
        self._box([w / 2, t / 2, h / 2], [cx, b.y_max + t / 2, b.floor_z + h / 2], brown)
        # stand holding the basket up at the table's side, down to the floor
        half = (b.floor_z - t - layout.FLOOR_Z) / 2
        self._box([w / 2, d / 2, half], [cx, cy, layout.FLOOR_Z + half], [0.3, 0.3, 0.3, 1])

    def _add_floor(self) -> None:
        # a thick box, not a GEOM_PLANE: cloth touching an infinite plane in the
        # deformable world flew off (nodes 5 m away within a second)
        self._box([3.0, 3.0, 0.1], [0.0, 0.0, layout.FLOOR_Z - 0.1], [0.5, 0.5, 0.52, 1])

    def make_pile(self) -> PileReport:
        """Drop the config's garments on the right area and step until the pile is at rest.

        A draw is accepted when the pile comes to rest, meets the occlusion mode
        and no garment crossed another on landing (``pile.MAX_CROSSING_M``; from
        draw ``pile.CROSSING_ATTEMPTS`` on, a crossed pile is accepted too).  Once
        ``pile.MAX_ATTEMPTS`` draws were rejected, up to ``pile.FALLBACK_ATTEMPTS`` more
        are made, at rest by the rule used after an action
        (ACTION_REST_CENTROID_SPEED_M_S).

        Raises:
            PileFault: no draw was accepted; its message gives each draw's reason.
            TwinFault: the watchdog saw the physics fail.
        """
        rejected: list[str] = []
        draws = pile.MAX_ATTEMPTS + pile.FALLBACK_ATTEMPTS
        for attempt in range(1, draws + 1):
            if attempt > 1 or self.garments:
                self._build_static()
            plan = pile.plan_pile(
                self.config.garments,
                self.config.occlusion,
                self._pile_rng,
                self.config.nodes_per_side,
            )
            for i, (spec, pose) in enumerate(zip(self.config.garments, plan.poses, strict=True)):
                self.garments.append(
                    load_garment(
                        self.client,
                        i,
                        spec,
                        self.config.nodes_per_side,
                        self.config.spring_stiffness,
                        pose.position,
                        pose.orientation,
                        pose.heights,
                        friction=self.config.grasps.cloth_friction,
                    )
                )
            self.watchdog.reset()
            fallback = attempt > pile.MAX_ATTEMPTS
            creep = ACTION_REST_CENTROID_SPEED_M_S if fallback else pile.REST_CENTROID_SPEED_M_S
            settled = self.run(settle(self, pile.SETTLE_BUDGET_STEPS, creep, "pile settle"))
            if not settled:
                rule = f" (centres below {creep * 1000:.0f} mm/s)" if fallback else ""
                rejected.append(
                    f"{attempt}: not at rest within {pile.SETTLE_BUDGET_STEPS} steps{rule}"
                )
                continue
            seg = self.capture_rgbd().segmentation
            assert seg is not None
            if not pile.occlusion_holds(plan, [g.body for g in self.garments], seg):
                rejected.append(f"{attempt}: occlusion '{self.config.occlusion.value}' not met")
                continue
            crossing = max_penetration(self.node_positions(), self.config.nodes_per_side)
            if crossing > pile.MAX_CROSSING_M and attempt < pile.CROSSING_ATTEMPTS:
                # garments that landed through each other would move as one from the start
                rejected.append(f"{attempt}: garments crossed ({crossing * 1000:.1f} mm)")
                continue
            return PileReport(attempt, self.steps, self.watchdog.max_speed_m_s, plan.hidden)
        raise PileFault(self.steps, -1, f"no draw accepted in {draws} ({'; '.join(rejected)})")

    def run(self, motion: Motion) -> bool:
        """Step ``motion`` to its end; True on success (a helper for scripts and tests)."""
        while True:
            status = motion.step()
            if status.done:
                return status.succeeded

    # -- stepping ----------------------------------------------------------------
    def step(self) -> None:
        """Advance the world one physics step and run the watchdog (may raise TwinFault);
        book the step in ``ledger``."""
        start = time.perf_counter()
        pb.stepSimulation(physicsClientId=self.client)
        self.steps += 1
        assert self.arm is not None
        self.arm.place_hand()
        dog = self.watchdog
        nodes = self.node_positions()
        dog.check(self.steps, [g.body for g in self.garments], nodes)
        self._stepped = (self.steps, nodes)
        self.ledger.book(time.perf_counter() - start, len(self.garments), dog.garments_at_rest)

    def node_positions(self) -> list[NDArray[np.float64]]:
        """Every garment's (N, 3) node positions, world metres, in config order."""
        return [g.nodes() for g in self.garments]

    # -- camera --------------------------------------------------------------------
    def capture_rgbd(self, segmentation: bool = True) -> RgbdCapture:
        """Render the camera (with the config's seeded depth noise) and its segmentation."""
        return render(
            self.client,
            layout.camera_pose(),
            KINECT,
            self.config.depth_noise_m,
            self._noise_rng,
            segmentation=segmentation,
            kinect=self.config.camera,
        )

    def capture(self) -> Frame:
        """The camera frame for perception (no ground truth, no segmentation rendered)."""
        return self.capture_rgbd(segmentation=False).to_frame(layout.table_geometry())

    # -- gripping (used by the motions) ------------------------------------------
    def grip(
        self,
        configuration: HandConfiguration,
        below_m: float = GRIP_BELOW_M,
        top_layer_only: bool = False,
        shallow: bool = False,
    ) -> tuple[int, ...]:
        """Apply the grip rule (twin/hand.py): anchor nodes inside the grip volume.

        ``below_m``: how far below the fingertips the volume reaches, metres.
        ``shallow``: a shallow ("lifted") grasp: the grip volume's height and the
        least pinched cloth are the world's shallow ones (``GraspPhysics.grip_volume``).
        ``top_layer_only``: a shallow or remove grasp.  In the hard world
        (``config.grasps.top_layer_m`` None) it changes nothing: every garment
        with cloth in the volume is held, whatever layer it lies in.  In the
        clean world the fingertips close on the surface cloth only: of the
        garments with nodes in the volume, those whose highest such node lies
        within ``top_layer_m`` of the highest one (the top layer; two garments
        interleaved at that height are both in it).  A deep grasp closes on
        everything in the volume.
        Returns the indices of the garments with at least one held node.
        """
        assert self.arm is not None
        physics = self.config.grasps
        height_m, min_pinch_m2 = physics.grip_volume(shallow, deep=not top_layer_only)
        origin, rot = self.arm.hand_frame()
        inside: dict[int, NDArray[np.int64]] = {}
        tops: dict[int, float] = {}
        n = self.config.nodes_per_side
        self.last_grip = {}
        for g in self.simulated():
            g.wake()  # what lies on or under the gripped cloth must move with it
            nodes = g.nodes()
            local = (nodes - origin) @ rot
            mask = grip_mask(local, configuration, below_m, height_m)
            ids = np.flatnonzero(mask)
            cell_m2 = g.spec.width_m * g.spec.length_m / (n - 1) ** 2
            column = heights_above_tips(local, configuration)
            self.last_grip[g.index] = (cell_m2, tuple(round(float(h), 4) for h in column))
            if ids.size and ids.size * cell_m2 >= min_pinch_m2:
                inside[g.index] = ids
                tops[g.index] = float(nodes[ids, 2].max())
        top_layer_m = self.config.grasps.top_layer_m
        if top_layer_only and tops and top_layer_m is not None:
            highest = max(tops.values())
            inside = {i: ids for i, ids in inside.items() if tops[i] >= highest - top_layer_m}
        for index, ids in inside.items():
            self.garments[index].anchor(ids, self.arm.body, EE_LINK)
        self.held = tuple(sorted(inside))
        return self.held

    def release(self) -> None:
        """Let go of every held node."""
        for g in self.garments:
            g.release()

    def holds_cloth(self) -> bool:
        """Is any cloth node anchored to the hand?"""
        return any(g.anchors for g in self.garments)

    def untangle_held(self) -> int:
        """Undo the crossings between each held garment and every garment it does not
        hold (twin/untangle.py): a free garment's flaps through a held one go back to
        the free garment's side, a held garment's flaps through a free one (never its
        held nodes) to the held garment's side.  Returns the nodes moved."""
        n = self.config.nodes_per_side
        held = [g for g in self.garments if g.anchors]
        moved = 0
        for a in held:
            fixed = np.asarray(a.anchored, dtype=np.int64)
            nodes_a = a.nodes()
            for b in self.simulated():
                if b.anchors:
                    continue
                nodes_b = b.nodes()
                if not _boxes_overlap(nodes_a, nodes_b):  # cannot cross: skip the test
                    continue
                free = untangle(
                    nodes_b, nodes_a, n, UNTANGLE_CLEARANCE_M, max_shift_m=UNTANGLE_MAX_SHIFT_M
                )
                if free.moved:
                    b.move_nodes(free.nodes)
                own = untangle(
                    nodes_a,
                    free.nodes,
                    n,
                    UNTANGLE_CLEARANCE_M,
                    fixed_b=fixed,
                    max_shift_m=UNTANGLE_MAX_SHIFT_M,
                )
                if own.moved:
                    a.move_nodes(own.nodes)
                    nodes_a = own.nodes
                moved += free.moved + own.moved
        return moved

    def _nodes_now(self) -> list[NDArray[np.float64]]:
        """:meth:`node_positions`, read from what the last step's watchdog read if no
        step came since."""
        step, nodes = self._stepped
        return nodes if step == self.steps else self.node_positions()

    def simulated(self) -> list[Garment]:
        """The garments in the solve (config order): all but the retired and parked."""
        return [g for g in self.garments if g.retired is None and g.parked is None]

    def park_resting(self, look: bool = True) -> tuple[int, ...]:
        """With ``config.park_resting``: take out of the solve every garment held by
        nothing and at rest this step (``Watchdog.resting``; only when ``look``); the
        indices parked now.  Cloth coming down near the table (a garment held by nothing,
        moving, lowest node under ``PARK_CLEAR_M`` above the top: one sliding off the
        load) puts every parked garment back first and parks none."""
        resting = self.watchdog.resting
        if not self.config.park_resting or len(resting) != len(self.garments):
            return ()
        nodes = self._nodes_now()
        free = [g for g in self.simulated() if not g.anchors]
        low = layout.TABLE_TOP_Z + PARK_CLEAR_M
        if any(not resting[g.index] and float(nodes[g.index][:, 2].min()) < low for g in free):
            self.unpark()
            return ()
        if not look:
            return ()
        parked = []
        for g in free:
            if resting[g.index]:
                g.park()
                parked.append(g.index)
        return tuple(parked)

    def unpark(self) -> tuple[int, ...]:
        """Put every parked garment back in the solve; the indices."""
        back = []
        for g in self.garments:
            if g.parked is not None:
                g.unpark()
                back.append(g.index)
        return tuple(back)

    def retire_in_basket(self) -> tuple[int, ...]:
        """With ``config.retire_in_basket``: retire every garment held by nothing whose
        nodes all lie in the basket, at rest or not (``TwinConfig``); the indices
        retired now.  Reads the nodes the last step's watchdog read, if no step came
        since."""
        if not self.config.retire_in_basket:
            return ()
        nodes = self._nodes_now()
        retired = []
        for g in self.simulated():
            if not g.anchors and bool(in_basket(nodes[g.index]).all()):
                g.retire()
                retired.append(g.index)
        return tuple(retired)

    def record_carried(self) -> None:
        """Note what the hand carries now (called at the end of a lift): the garments it
        holds (anchored nodes) and any others lifted clear of the table with them."""
        self.carried = tuple(
            g.index
            for g in self.garments
            if g.anchors or float(g.nodes()[:, 2].min()) > layout.TABLE_TOP_Z + 0.02
        )

    # -- motions -------------------------------------------------------------------
    def grasp(self, point: Sequence[float], depth: GraspDepth, configuration: str) -> Motion:
        """Approach ``point`` (world, m) from above, descend to ``depth``, close the hand."""
        return grasp(self, np.asarray(point, dtype=np.float64), depth, configuration)

    def remove_grasp(self, point: Sequence[float]) -> Motion:
        """The specialised single-garment grasp of the *remove* actions."""
        return remove_grasp(self, np.asarray(point, dtype=np.float64))

    def lift(self) -> Motion:
        """Raise the hand to the carrying height and record what it carries."""
        return lift(self)

    def leave(self, target: Target, offset_m: Sequence[float] = (0.0, 0.0)) -> Motion:
        """Carry to ``target`` (an area or the basket), let go, go back home; on an
        area let go ``offset_m`` (dx, dy metres, bounded) from its centre."""
        return leave(self, target, offset_m)

    def settle(self, budget: int = ACTION_SETTLE_STEPS) -> Motion:
        """Step until every garment is at rest (SUCCESS) or ``budget`` steps have passed
        (FAILURE: still moving; a heap of cloth can jitter for many seconds).  At rest
        here: centres slower than ACTION_REST_CENTROID_SPEED_M_S."""
        return settle(self, budget, ACTION_REST_CENTROID_SPEED_M_S)

    # -- truth -------------------------------------------------------------------------
    def ground_truth(self) -> GroundTruth:
        """Garments per area, in the basket, carried by the last grasp (scoring only)."""
        return ground_truth(self.node_positions(), self.carried)

    def close(self) -> None:
        """Disconnect the physics clients."""
        if self.arm is not None:
            self.arm.close()
        if pb.isConnected(self.client):
            pb.disconnect(self.client)

    def __enter__(self) -> Twin:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
