"""Calibration: measure the clothes model's grasp and observation tables in the twin.

The paper measured its tables on the real robot; here a *trial* does the
same in the twin: a pile of ``present`` garments, one camera frame through
the real perception (garments seen per area, against the garments there:
the observation samples), then one action of the trial's kind at its grasp
point — grasp, lift, leave on the other area (the basket for the remove
grasp), settle — and the garments that left the grasped area (ground
truth) are the garments *taken*, as the model's transition counts them (a
garment dragged along under the one gripped is taken; one that ends stray
or lost is taken too, and the trial's note names it).  Half the trials measure a fresh
pile on the right area; the other half (*handled*) a pile the robot has
made: the fresh pile is first carried to the left area by deep grasps
(``HANDLING_GRASP``, at most ``HANDLING_MOVES`` of them, each
grasp → lift → leave → settle, until the right area is empty), and the
trial grasps there; its row is the number of garments the left area then
holds (ground truth), which a grasp that dropped one may make smaller than
planned.  A grasp that fails or is refused (no grasp
point, unreachable) takes 0 — in an episode nothing would move either.
A trial whose physics faults measures nothing and is counted as discarded.

In a named world (``world``: ``laundry``, the hard one, twin/world.py) a
trial's pile is drawn by the world from the trial's seed (garments like
laundry, the world's grasps and camera), as in an episode of that world; and
its frame is counted by every perception mode (``MODES``: the project's and
the paper's colour histogram, the same RANSAC draws for each), so that one
batch of trials gives a model for each mode: the grasps are the same (their
points come from the same detectors), only the observation table differs.

Grasp kinds are the model's grasps without their direction: the paper's 20
moves are 2 directions × 10 kinds (grasp point × depth × hand), plus the
remove grasp.  Modelling choices, written into the statistics file:

- the pile is always built on the right; a kind's table measured there is
  used for both directions (the scene is mirror-symmetric about the border);
- the observation table is the same for both areas: its row 0 comes from the
  (empty) left area, rows 1..>K from the right area (K: the base model's
  count cap, 3 in the paper's);
- ``>K`` rows alternate K + 1 and K + 2 garments (the paper model's
  ``more_than_three``: 4 or 5, equally likely); trials with 2 or more
  garments alternate partial and total occlusion.

Trials are independent and run one per fresh process
(:func:`behaviors.lab.batch.run_batch`).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path

import numpy as np

from behaviors.episodes.scenario import Garment
from behaviors.executive.placing import drop_offset
from behaviors.executive.ports import (
    Area,
    GraspPoint,
    MotionKind,
    MotionRequest,
    Percept,
    PhysicsFault,
    Place,
    PointKind,
)
from perception.frame import save_frame
from perception.params import PerceptionMode
from planning.buckets import PAPER_BUCKETS, CountBuckets
from planning.clothes_actions import ActionSpec
from twin.config import TwinConfig

#: The remove grasp's kind name (its point, depth and hand are fixed by the model).
REMOVE_KIND = "remove"

#: The grasp that carries a fresh pile to the left area before a handled trial:
#: (point, depth, the model's hand name).
HANDLING_GRASP: tuple[PointKind, str, str] = ("highest", "deep", "config-4")
#: At most this many moves carry the pile over.
HANDLING_MOVES = 2
#: The perception modes a named world's trial counts its frame with; the first
#: is the one whose grasp points the trial uses (the project's).
MODES: tuple[PerceptionMode, ...] = ("project", "colour-histogram")


@dataclass(frozen=True)
class GraspKind:
    """A grasp without its direction.

    Attributes:
        name: ``"highest deep/config-1"`` …, or ``"remove"``.
        point: grasp point kind, ``highest`` or ``wrinkle``.
        depth: ``deep`` or ``shallow``.
        hand: the model's hand configuration name (``config-1`` …, ``pinch``).
        remove: the specialised single-garment grasp of the remove actions.
    """

    name: str
    point: PointKind
    depth: str
    hand: str
    remove: bool


def grasp_kind(action: ActionSpec) -> GraspKind:
    """The kind of an action's grasp."""
    if action.kind == "remove":
        return GraspKind(REMOVE_KIND, "highest", action.depth, action.hand, True)
    name = f"{action.grasp_point} {action.depth}/{action.hand}"
    return GraspKind(name, action.grasp_point, action.depth, action.hand, False)


def grasp_kinds(actions: Sequence[ActionSpec]) -> tuple[GraspKind, ...]:
    """The distinct grasp kinds of an action set, in first-seen order."""
    seen: dict[str, GraspKind] = {}
    for action in actions:
        kind = grasp_kind(action)
        seen.setdefault(kind.name, kind)
    return tuple(seen.values())


@dataclass(frozen=True)
class TrialSpec:
    """One calibration trial (picklable: it crosses into a worker process).

    Attributes:
        index: position in the batch.
        kind: the grasp to try.
        present: garments in the pile (1..len(garments pool)).
        occlusion: ``partial`` or ``total``.
        garments: the pile's garments, in drop order.
        seed: the trial's seed (twin and perception streams spawn from it).
        depth_noise_m: camera depth noise (standard deviation at 1 m).
        handled: the pile is first carried to the left area by the robot (see the
            module docstring), and the trial grasps there.
        world: a named world (twin/world.py) that draws the pile from ``seed``
            (``garments`` then empty); "": the clean twin with ``garments``.
        frames: "" or a folder to keep the trial's frame in (:func:`frame_file`), so
            that its counts can be made again by another perception, with no physics.
        grasps: with a named world, its grasp settings overridden (field, value)
            pairs (:class:`twin.grasp_physics.GraspPhysics`'s fields), sorted.
    """

    index: int
    kind: GraspKind
    present: int
    occlusion: str
    garments: tuple[Garment, ...]
    seed: int
    depth_noise_m: float
    handled: bool = False
    world: str = ""
    frames: str = ""
    grasps: tuple[tuple[str, float | bool], ...] = ()


def frame_file(folder: Path, index: int) -> Path:
    """Where trial ``index``'s frame (``.npz``, :func:`perception.frame.save_frame`) is kept."""
    return folder / f"trial-{index:04d}.npz"


def recount(result: TrialResult, folder: Path) -> TrialResult:
    """``result`` with its frame (kept in ``folder``) counted again by every mode of
    ``MODES`` with today's perception (RANSAC drawn from the trial's
    seed); a discarded trial, which measured nothing, as it was; a trial whose frame
    was not kept with no observation (seen −1 in every mode: its grasp outcome still
    counts, :func:`behaviors.lab.calibration_tables.count`).

    Raises:
        perception.errors.PerceptionInputError: the trial's frame file is no frame file.
    """
    from behaviors.episodes.wiring import perceive_in_modes
    from perception.frame import load_frame

    if result.taken is None:
        return result
    path = frame_file(folder, result.index)
    if not path.exists():
        unseen: dict[str, list[int]] = {mode: [-1, -1] for mode in MODES}
        return replace(result, seen_left=-1, seen_right=-1, seen_modes=unseen)
    frame = load_frame(path)
    percepts = perceive_in_modes(frame, np.random.default_rng(result.seed), MODES)
    seen_modes: dict[str, list[int]] = {m: [p.seen_left, p.seen_right] for m, p in percepts.items()}
    left, right = seen_modes[MODES[0]]
    return replace(result, seen_left=left, seen_right=right, seen_modes=seen_modes)


@dataclass(frozen=True)
class TrialResult:
    """What one trial measured.

    Attributes:
        index, kind, occlusion, seed: from the spec (``kind`` by name).
        present: garments in the grasped area at the frame (ground truth; the
            spec's count for a fresh pile).
        seen_left, seen_right: garments perception saw per area before the grasp
            (-1 if the trial was discarded before the frame, or was recounted
            without its frame: :func:`recount`).
        taken: garments carried at the end of the lift, ``None`` if discarded.
        note: what happened (the grasp's failure reason, "" if it succeeded) or
            why the trial was discarded.
        area: the area grasped (``right``; ``left`` for a handled pile).
        present_other: garments in the other area at the frame (ground truth).
        handled: the pile was made by the robot's moves.
        seen_modes: in a named world, perception mode → ``[seen_left,
            seen_right]`` on the same frame ({} otherwise, or if discarded first).
    """

    index: int
    kind: str
    present: int
    occlusion: str
    seed: int
    seen_left: int
    seen_right: int
    taken: int | None
    note: str
    area: str = "right"
    present_other: int = 0
    handled: bool = False
    seen_modes: dict[str, list[int]] = field(default_factory=dict)

    def observation_samples(self, mode: str = "") -> tuple[tuple[int, int], tuple[int, int]]:
        """((present, seen), (present, seen)): the grasped area's and the other area's,
        seen by perception ``mode`` ("": the mode the trial grasped with).

        Raises:
            KeyError: the trial holds no counts of ``mode``."""
        left, right = self.seen_modes[mode] if mode else (self.seen_left, self.seen_right)
        seen_here = right if self.area == "right" else left
        seen_other = left if self.area == "right" else right
        return (self.present, seen_here), (self.present_other, seen_other)

    def to_dict(self) -> dict[str, object]:
        """JSON-ready fields."""
        return asdict(self)


def plan_trials(
    kinds: Sequence[GraspKind],
    trials_per_cell: int,
    pool: Sequence[Garment],
    seed: int,
    depth_noise_m: float,
    handled: bool = True,
    buckets: CountBuckets = PAPER_BUCKETS,
    rows: Sequence[int] | None = None,
    world: str = "",
    grasps: Mapping[str, float | bool] | None = None,
) -> list[TrialSpec]:
    """Trials for every grasp kind × present bucket 1..K, >K, ``trials_per_cell`` each.

    ``rows``: only these present buckets (``1 .. K + 1``, ``K + 1`` = ``>K``);
    ``None``: all of them.  A trial's seed and pile do not depend on which
    rows are planned (each cell draws from its own seed sequence child), so a
    calibration of some rows holds the same trials as the whole one would.

    K is ``buckets.cap`` (the model's; 3 by default, the paper's).  ``>K``
    alternates K + 1 and K + 2 garments (only K + 1 if the pool has K + 1); the pile's
    garments and their order are drawn from the pool per trial; trials with
    2 or more garments alternate partial and total occlusion (a total pile
    always holds the pool's smallest garment: the one the others can hide); with
    ``handled``, every second trial of a cell is a handled one (fresh and
    handled each meet both occlusion modes).  With a named ``world`` the pool
    is not used: the world draws each trial's garments from its seed (a total
    pile's first garment drawn small), and ``grasps`` overrides its grasp
    settings (the piles and seeds stay those of the world without it).

    Raises:
        ValueError: ``trials_per_cell < 1``, a pool of fewer than K + 1 garments
            (without a world), or a row outside ``1 .. K + 1``.
    """
    over = buckets.cap + 1  # the first count in >K
    if trials_per_cell < 1:
        raise ValueError(f"trials per cell must be >= 1, got {trials_per_cell}")
    if world:
        pool = ()
    elif len(pool) < over:
        raise ValueError(f"the garment pool needs at least {over} garments, has {len(pool)}")
    all_rows = range(1, over + 1)
    if rows is not None and any(r not in all_rows for r in rows):
        raise ValueError(f"rows are present buckets 1..{over}, got {sorted(rows)}")
    cells = [(kind, row) for kind in kinds for row in all_rows]
    areas = [g.width_m * g.length_m for g in pool]
    smallest = min(range(len(pool)), key=areas.__getitem__) if pool else -1
    seeds = np.random.SeedSequence(seed).spawn(len(cells) * trials_per_cell)
    specs: list[TrialSpec] = []
    for number, (kind, row) in enumerate(cells):
        if rows is not None and row not in rows:
            continue
        for t in range(trials_per_cell):
            child = seeds[number * trials_per_cell + t]
            rng = np.random.default_rng(child)
            one_more = world or len(pool) > over  # >K alternates K + 1 and K + 2
            present = row if row < over else (over + 1 if t % 2 == 1 and one_more else over)
            occlusion = "partial" if present < 2 or (t // 2) % 2 == 0 else "total"
            picked = rng.permutation(len(pool))[:present] if pool else np.zeros(0, int)
            if pool and occlusion == "total" and smallest not in picked:
                picked[0] = smallest  # a total pile hides its smallest garment
            specs.append(
                TrialSpec(
                    index=len(specs),
                    kind=kind,
                    present=present,
                    occlusion=occlusion,
                    garments=tuple(pool[int(i)] for i in picked),
                    seed=int(child.generate_state(1, np.uint64)[0] >> np.uint64(2)),
                    depth_noise_m=depth_noise_m,
                    handled=handled and t % 2 == 1,
                    world=world,
                    grasps=tuple(sorted((grasps or {}).items())) if world else (),
                )
            )
    return specs


def _run_motion(adapter: object, request: MotionRequest) -> tuple[bool, str]:
    from behaviors.episodes.wiring import TwinAdapter

    assert isinstance(adapter, TwinAdapter)
    motion = adapter.start(request)
    while True:
        status = motion.step()
        if status.state != "running":
            return status.state == "success", status.reason


def trial_pile(spec: TrialSpec, label: str) -> tuple[TwinConfig, np.random.Generator]:
    """The trial's twin config (its world's, with ``spec.grasps`` applied, or the clean
    twin's of ``spec.garments``) and its perception noise generator, both from its seed."""
    from behaviors.episodes.wiring import seeded_pile, world_pile

    if not spec.world:
        return seeded_pile(spec.garments, spec.occlusion, spec.seed, spec.depth_noise_m, label)
    return world_pile(spec.world, spec.present, spec.occlusion, spec.seed, label, spec.grasps)


def run_trial(spec: TrialSpec) -> TrialResult:
    """Build the pile, perceive, grasp, lift, count what the hand carries (real twin)."""
    from behaviors.episodes.wiring import PerceptionAdapter, TwinAdapter, perceive_in_modes

    label = f"calibration trial {spec.index}"
    config, perception_rng = trial_pile(spec, label)
    seen_modes: dict[str, list[int]] = {}

    area: Area = "left" if spec.handled else "right"
    counts = {"present": spec.present, "other": 0}

    def result(seen: tuple[int, int], taken: int | None, note: str) -> TrialResult:
        return TrialResult(
            spec.index,
            spec.kind.name,
            counts["present"],
            spec.occlusion,
            spec.seed,
            *seen,
            taken,
            note,
            area=area,
            present_other=counts["other"],
            handled=spec.handled,
            seen_modes=seen_modes if seen[0] >= 0 else {},
        )

    try:
        adapter = TwinAdapter(config)
    except PhysicsFault as fault:
        return result((-1, -1), None, f"discarded: pile: {fault}")
    try:
        perception = PerceptionAdapter(perception_rng)
        if spec.handled:
            carry_pile_left(adapter, perception)
            truth = adapter.ground_truth()
            counts["present"], counts["other"] = truth.left, truth.right
            if truth.left == 0:
                return result((-1, -1), None, "discarded: handling left no garment on the left")
        frame = adapter.capture()
        if spec.frames:
            save_frame(frame_file(Path(spec.frames), spec.index), frame)
        if spec.world:  # MODES[0] last: the stream goes on from the mode grasped with
            percepts = perceive_in_modes(frame, perception_rng, MODES[::-1])
            seen_modes.update({m: [p.seen_left, p.seen_right] for m, p in percepts.items()})
            percept = percepts[MODES[0]]
        else:
            percept = perception.perceive(frame)
        seen = (percept.seen_left, percept.seen_right)
        point = percept.grasp_points.get((area, spec.kind.point))
        if point is None:
            return result(seen, 0, f"no {spec.kind.point} grasp point in the {area} area")
        request = MotionRequest(
            kind="remove_grasp" if spec.kind.remove else "grasp",
            place=area,
            point=point,
            depth=spec.kind.depth,
            hand=spec.kind.hand,
        )
        before = adapter.twin.ground_truth()
        source = set(before.right if area == "right" else before.left)
        gripped, reason = _run_motion(adapter, request)
        if not gripped:
            return result(seen, 0, reason or "grasp failed")
        target: Place = "basket" if spec.kind.remove else ("left" if area == "right" else "right")
        _lift_leave_settle(adapter, percept, area, point, target)
        after = adapter.twin.ground_truth()
        still = set(after.right if area == "right" else after.left)
        astray = sorted((source - still) & set(after.stray + after.elsewhere))
        note = f"ended stray or lost: {astray}" if astray else ""
        return result(seen, len(source - still), note)
    except PhysicsFault as fault:
        return result((-1, -1), None, f"discarded: {fault}")
    finally:
        adapter.close()


def carry_pile_left(adapter: object, perception: object) -> None:
    """Carry the right area's pile to the left area by deep grasps (a handled trial)."""
    from behaviors.episodes.wiring import PerceptionAdapter, TwinAdapter

    assert isinstance(adapter, TwinAdapter) and isinstance(perception, PerceptionAdapter)
    point_kind, depth, hand = HANDLING_GRASP
    for _ in range(HANDLING_MOVES):
        if adapter.ground_truth().right == 0:
            return
        percept = perception.perceive(adapter.capture())
        point = percept.grasp_points.get(("right", point_kind))
        if point is None:
            return
        grasp = MotionRequest(kind="grasp", place="right", point=point, depth=depth, hand=hand)
        if not _run_motion(adapter, grasp)[0]:
            return
        _lift_leave_settle(adapter, percept, "right", point, "left")


def _lift_leave_settle(
    adapter: object, percept: Percept, area: Area, point: GraspPoint, target: Place
) -> None:
    """After a grasp at ``point`` in ``area``: lift, leave on ``target`` (on an area, let
    go where the executive would: ``behaviors.executive.placing``), settle."""
    centre = percept.cloth_centres.get(area)
    offset = (0.0, 0.0) if target == "basket" else drop_offset(point, centre)
    kinds: tuple[MotionKind, ...] = ("lift", "leave", "settle")
    for kind in kinds:
        _run_motion(adapter, MotionRequest(kind=kind, place=target, drop_offset_m=offset))
