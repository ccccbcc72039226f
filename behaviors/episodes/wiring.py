"""The composition root: the real twin, perception and planner behind the executive's ports.

``build_real(scenario, seeds)`` is the :data:`behaviors.episodes.session.Builder` that
``clothsep run`` and ``clothsep replay`` use.

Modelling choices made here (the places where two packages meet):

- Hand configurations: the clothes model names the paper's finger
  configurations ``config-1`` … ``config-4`` (Fig. 3); the twin names its
  hand's preshapes.  :data:`HAND_FOR_CONFIG` maps one to the other, ordered
  by how much each grips (the model's note: config-4 takes most, then
  config-2, then config-1): config-4 → ``tripod-wide``, config-2 →
  ``parallel-wide``, config-1 → ``parallel-narrow``, config-3 →
  ``tripod-narrow``; ``pinch`` (the remove grasp) is the same in both.
- Garment mass is not a scenario field: every garment weighs
  :data:`GARMENT_MASS_KG` (the twin's note: 0.05–0.2 kg is stable).
- Camera noise: the scenario's ``depth_std_m`` is the twin's
  ``depth_noise_m`` (standard deviation at 1 m range).
- Seeds: the twin gets one integer seed drawn from the executive's ``twin``
  stream; perception gets the ``perception`` stream (RANSAC draws).
- Perception mode: the scenario's ``perception`` field picks how garments are
  counted (``project``, or the paper's ``colour-histogram``); both modes draw
  the same RANSAC hypotheses from the stream and find the same grasp points.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Sequence

import numpy as np

from behaviors.episodes.scenario import Garment, Scenario
from behaviors.episodes.scenario_world import camera_for, grasps_for, pattern_of
from behaviors.episodes.session import Components, SeedStreams
from behaviors.executive.planners import (
    DeadlinePlanner,
    GreedyPlanner,
    MdpPlanner,
    OraclePlanner,
    PomdpPlanner,
    RandomPlanner,
)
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
    PlannerPort,
    PointKind,
)
from behaviors.executive.task import TaskAction, TaskModel
from perception.frame import Frame
from perception.grasp import GraspPoint as PerceivedPoint
from perception.params import PerceptionMode, PerceptionParams
from perception.perceive import AreaView, perceive
from planning.clothes import ClothesModel, load_clothes_model
from planning.policy_files import read_policy
from planning.solver.baselines import mdp_baseline
from twin.config import GarmentSpec, Occlusion, TwinConfig
from twin.errors import TwinFault
from twin.grasp_physics import grasp_physics_from_mapping
from twin.motions import GraspDepth, Motion, Status, Target
from twin.scene import Twin
from twin.world import world_named

HAND_FOR_CONFIG = {
    "config-1": "parallel-narrow",
    "config-2": "parallel-wide",
    "config-3": "tripod-narrow",
    "config-4": "tripod-wide",
    "pinch": "pinch",
}
GARMENT_MASS_KG = 0.08


# -- planning ----------------------------------------------------------------------------


def task_model(clothes: ClothesModel) -> TaskModel:
    """The executive's view of a clothes model (checks the state indexing agrees)."""
    buckets = clothes.buckets
    if tuple(clothes.pomdp.states) != buckets.state_names:
        raise ValueError(
            f"the clothes model's states are not the {buckets.size}x{buckets.size} "
            "(left, right) grid"
        )
    return TaskModel(
        actions=tuple(
            TaskAction(a.name, a.kind, a.source, a.grasp_point, a.depth, a.hand)
            for a in clothes.actions
        ),
        buckets=buckets,
    )


class _Planner:
    """Any planner, behind the port (keeps the concrete class's name)."""

    def __init__(self, inner: PlannerPort) -> None:
        self.inner = inner
        self.name = inner.name

    def initial_belief(self) -> FloatArray:
        return self.inner.initial_belief()

    def update(self, belief: FloatArray, action: int | None, observation: int) -> BeliefStep:
        return self.inner.update(belief, action, observation)

    def action(self, belief: FloatArray) -> int:
        return self.inner.action(belief)


def load_planner(
    scenario: Scenario,
    truth: Callable[[], GroundTruth] | None = None,
    rng: np.random.Generator | None = None,
) -> tuple[TaskModel, PlannerPort]:
    """The model and the scenario's planner (POMDP policy file, the MDP baseline,
    pomdp-py's POMCP or POUCT, which need ``rng`` (the episode's planner stream), or a
    diagnostic: the oracle, which needs ``truth`` (the twin's ground truth), the
    random planner, which needs ``rng`` too, or the greedy planner, which removes
    whatever it sees))."""
    clothes = load_clothes_model(scenario.model)
    model = task_model(clothes)
    if scenario.planning_budget is not None:  # pomcp, pouct
        if rng is None:
            raise ValueError(f"the {scenario.planner} planner needs the episode's planner stream")
        return model, _Planner(online_planner(clothes, scenario, rng))
    if scenario.planner == "random":
        if rng is None:
            raise ValueError("the random planner needs the episode's planner stream")
        return model, _Planner(RandomPlanner(clothes.pomdp, rng))
    if scenario.planner == "oracle":
        if truth is None:
            raise ValueError("the oracle planner needs the twin's ground truth")
        return model, _Planner(OraclePlanner(clothes.pomdp, model.actions, clothes.grasp, truth))
    if scenario.planner == "greedy":
        return model, _Planner(GreedyPlanner(clothes.pomdp, model.actions))
    if scenario.planner == "mdp":
        return model, _Planner(MdpPlanner(clothes.pomdp, mdp_baseline(clothes.pomdp).q))
    policy = read_policy(scenario.policy, clothes.pomdp)
    if scenario.deadline is not None:
        if rng is None:
            raise ValueError("the deadline planner needs the episode's planner stream")
        planner = DeadlinePlanner(
            clothes,
            policy,
            scenario.step_budget,
            scenario.goal_threshold,
            scenario.deadline.actions_left,
            scenario.deadline.rollouts,
            rng,
        )
        return model, _Planner(planner)
    return model, _Planner(PomdpPlanner(clothes.pomdp, policy))


def online_planner(
    clothes: ClothesModel, scenario: Scenario, rng: np.random.Generator
) -> PlannerPort:
    """The scenario's POMCP or POUCT on the clothes model (imports pomdp-py: ~1.5 s)."""
    from behaviors.executive.online import OnlinePlannerPort
    from planning.online.planner import OnlinePlanner
    from planning.online.settings import OnlineAlgorithm

    assert scenario.planning_budget is not None
    algorithm: OnlineAlgorithm = "pomcp" if scenario.planner == "pomcp" else "pouct"
    return OnlinePlannerPort(OnlinePlanner(clothes.pomdp, algorithm, scenario.planning_budget, rng))


# -- twin ----------------------------------------------------------------------------------


def _fault(fault: TwinFault) -> PhysicsFault:
    return PhysicsFault(type(fault).__name__, str(fault))


class _TwinMotion:
    def __init__(self, motion: Motion) -> None:
        self.motion = motion

    def step(self) -> MotionStatus:
        try:
            status = self.motion.step()
        except TwinFault as fault:
            raise _fault(fault) from fault
        if status.state is Status.RUNNING:
            return MotionStatus("running")
        if status.state is Status.SUCCESS:
            return MotionStatus("success")
        return MotionStatus("failure", status.reason)

    def cancel(self) -> None:
        """Nothing to do: a twin motion moves the arm only when stepped."""


class TwinAdapter:
    """The PyBullet twin behind :class:`behaviors.executive.ports.TwinPort`.

    The pile is built in the constructor (its settling steps are not part of
    the episode's simulated time).
    """

    def __init__(self, config: TwinConfig) -> None:
        self.twin = Twin(config)
        try:
            self.twin.make_pile()
        except TwinFault as fault:
            self.twin.close()
            raise _fault(fault) from fault
        self._start = self.twin.steps

    @property
    def time_step_s(self) -> float:
        return float(self.twin.dt)

    @property
    def steps(self) -> int:
        return int(self.twin.steps - self._start)

    def capture(self) -> Frame:
        return self.twin.capture()

    def start(self, request: MotionRequest) -> _TwinMotion:
        twin = self.twin
        if request.kind in ("grasp", "remove_grasp"):
            assert request.point is not None
            point = (request.point.x, request.point.y, request.point.z)
            if request.kind == "remove_grasp":
                return _TwinMotion(twin.remove_grasp(point))
            hand = HAND_FOR_CONFIG.get(request.hand, request.hand)
            return _TwinMotion(twin.grasp(point, GraspDepth(request.depth), hand))
        if request.kind == "lift":
            return _TwinMotion(twin.lift())
        if request.kind == "leave":
            return _TwinMotion(twin.leave(Target(request.place), request.drop_offset_m))
        return _TwinMotion(twin.settle())

    def step_idle(self) -> None:
        try:
            self.twin.step()
        except TwinFault as fault:
            raise _fault(fault) from fault

    def ground_truth(self) -> GroundTruth:
        truth = self.twin.ground_truth()
        places = ["elsewhere"] * len(self.twin.garments)
        for place in ("left", "right", "basket", "elsewhere", "stray"):
            for index in getattr(truth, place):
                places[index] = place
        return GroundTruth(
            left=len(truth.left),
            right=len(truth.right),
            basket=len(truth.basket),
            elsewhere=len(truth.elsewhere),
            stray=len(truth.stray),
            places=tuple(places),
        )

    def close(self) -> None:
        self.twin.close()


def garment_specs(garments: Sequence[Garment]) -> tuple[GarmentSpec, ...]:
    """The twin's garment specs for scenario garments (mass :data:`GARMENT_MASS_KG`, opaque)."""
    specs = []
    for g in garments:
        r, gr, b = (c / 255.0 for c in g.colour)
        mass = GARMENT_MASS_KG if g.mass_kg is None else g.mass_kg
        pattern = pattern_of(g.pattern, g.colour)
        specs.append(GarmentSpec(g.width_m, g.length_m, mass, (r, gr, b, 1.0), pattern))
    return tuple(specs)


def twin_config(scenario: Scenario, seed: int) -> TwinConfig:
    """The twin's configuration for a scenario (its world's grasps and camera)."""
    src = scenario.source
    depth = scenario.camera_noise.depth_std_m
    camera = camera_for(scenario.world, scenario.camera, depth, src)
    grasps = grasps_for(scenario.world, scenario.grasps, src)
    if scenario.garment_draw:
        drawn = world_named(scenario.world).config(
            scenario.garment_draw, seed, Occlusion(scenario.occlusion)
        )
        return dataclasses.replace(
            drawn,
            depth_noise_m=depth if camera is None else 0.0,
            retire_in_basket=scenario.retire_in_basket,
            park_resting=scenario.park_resting,
            grasps=grasps,
            camera=camera,
            source=src,
        )
    return TwinConfig(
        garments=garment_specs(scenario.garments),
        occlusion=Occlusion(scenario.occlusion),
        seed=seed,
        depth_noise_m=depth if camera is None else 0.0,
        retire_in_basket=scenario.retire_in_basket,
        park_resting=scenario.park_resting,
        grasps=grasps,
        camera=camera,
        rim_height_m=world_named(scenario.world).rim_height_m,
        source=src,
    )


def seeded_pile(
    garments: Sequence[Garment], occlusion: str, seed: int, depth_noise_m: float, source: str
) -> tuple[TwinConfig, np.random.Generator]:
    """A lab pile's twin configuration and its perception noise generator, both drawn
    from one ``seed`` (calibration trials, counting piles)."""
    twin_seq, perception_seq = np.random.SeedSequence(seed).spawn(2)
    config = TwinConfig(
        garments=garment_specs(garments),
        occlusion=Occlusion(occlusion),
        seed=int(twin_seq.generate_state(1, np.uint64)[0] >> np.uint64(2)),
        depth_noise_m=depth_noise_m,
        source=source,
    )
    return config, np.random.default_rng(perception_seq)


def world_pile(
    world: str,
    present: int,
    occlusion: str,
    seed: int,
    source: str,
    grasps: Sequence[tuple[str, float | bool]] = (),
) -> tuple[TwinConfig, np.random.Generator]:
    """A lab pile of ``present`` garments drawn by a named world (twin/world.py), with the
    world's grasps (``grasps``: (field, value) overrides of them, as a scenario's
    ``grasps:`` mapping) and camera, and its perception noise generator, both from
    ``seed`` (calibration trials, fidelity trials); the overrides change no draw."""
    twin_seq, perception_seq = np.random.SeedSequence(seed).spawn(2)
    twin_seed = int(twin_seq.generate_state(1, np.uint64)[0] >> np.uint64(2))
    config = world_named(world).config(present, twin_seed, Occlusion(occlusion), source=source)
    if grasps:
        physics = grasp_physics_from_mapping(dict(grasps), source, config.grasps)
        config = dataclasses.replace(config, grasps=physics)
    return config, np.random.default_rng(perception_seq)


# -- perception ----------------------------------------------------------------------------


def perceive_in_modes(
    frame: Frame, rng: np.random.Generator, modes: Sequence[PerceptionMode]
) -> dict[PerceptionMode, Percept]:
    """``frame`` perceived by each of ``modes`` in turn, each with the same RANSAC draws
    (``rng`` is set back to its state before each); ``rng`` ends as the last mode left it."""
    state = rng.bit_generator.state
    percepts: dict[PerceptionMode, Percept] = {}
    for mode in modes:
        rng.bit_generator.state = state
        percepts[mode] = PerceptionAdapter(rng, mode=mode).perceive(frame)
    return percepts


class PerceptionAdapter:
    """``perception.perceive`` behind :class:`behaviors.executive.ports.PerceptionPort`.

    Args:
        rng: the perception stream (RANSAC draws).
        mode: how garments are counted (``perception.params.PerceptionMode``: the
            project's count, the default, or the paper's colour histogram).
    """

    def __init__(self, rng: np.random.Generator, mode: PerceptionMode = "project") -> None:
        self.rng = rng
        self.mode: PerceptionMode = mode
        self.params = PerceptionParams(mode=mode)

    def perceive(self, frame: object) -> Percept:
        assert isinstance(frame, Frame)
        seen = perceive(frame, self.params, rng=self.rng)
        points: dict[tuple[Area, PointKind], GraspPoint] = {}
        views: list[tuple[Area, AreaView]] = [("left", seen.left), ("right", seen.right)]
        others: dict[tuple[Area, PointKind], tuple[GraspPoint, ...]] = {}
        for area, view in views:
            if view.highest is not None:
                points[(area, "highest")] = GraspPoint(*view.highest.world)
                others[(area, "highest")] = tuple(GraspPoint(*o.world) for o in view.other_highest)
            if view.wrinkled is not None:
                points[(area, "wrinkle")] = GraspPoint(*view.wrinkled.world)
                others[(area, "wrinkle")] = tuple(GraspPoint(*o.world) for o in view.other_wrinkled)
        stray_points: dict[tuple[Area, PointKind], GraspPoint] = {}
        nearer: list[tuple[Area, PerceivedPoint | None]] = [
            ("left", seen.stray_highest[0]),
            ("right", seen.stray_highest[1]),
        ]
        for area, point in nearer:
            if point is not None:
                stray_points[(area, "highest")] = GraspPoint(*point.world)
                stray_points[(area, "wrinkle")] = GraspPoint(*point.world)
        return Percept(
            seen.left.raw_count,
            seen.right.raw_count,
            points,
            stray_seen=seen.stray_seen,
            stray_area_m2=seen.stray_area_m2,
            stray_near=seen.stray_near,
            stray_points=stray_points,
            cloth_masks=(seen.left.mask, seen.right.mask),
            other_grasp_points=others,
            cloth_centres={
                area: view.cloth_centre for area, view in views if view.cloth_centre is not None
            },
        )


#: Makes a planner for an episode from the clothes model and the episode's planner stream.
PlannerFactory = Callable[[ClothesModel, np.random.Generator], PlannerPort]


def build_real(
    scenario: Scenario, seeds: SeedStreams, make_planner: PlannerFactory | None = None
) -> Components:
    """The real parts for a scenario; with ``make_planner``, its planner instead of the
    scenario's (``functools.partial(build_real, make_planner=...)`` is a builder)."""
    twin_seed = int(seeds.twin.integers(0, 2**62))
    twin = TwinAdapter(twin_config(scenario, twin_seed))
    try:
        if make_planner is None:
            model, planner = load_planner(scenario, twin.ground_truth, seeds.planner)
        else:
            clothes = load_clothes_model(scenario.model)
            model, planner = task_model(clothes), make_planner(clothes, seeds.planner)
    except BaseException:
        twin.close()
        raise
    return Components(
        twin=twin,
        perception=PerceptionAdapter(seeds.perception, scenario.perception),
        planner=planner,
        model=model,
    )
