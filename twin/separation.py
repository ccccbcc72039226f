"""``clothsep bench separation``: does the twin's physics let clothes be separated?

Scripted trials, each in a fresh process (the twin is bit-reproducible only
for the first world of a process), each on its own seeded pile of garments
drawn like the bundled scenarios' (:func:`twin.config.make_config`).  The
grasp point of a scripted trial is the highest cloth node in the area (the
twin's own geometry: these trials test the physics, not perception).  Kinds:

- ``remove_lone``: one garment on the right area; the remove grasp, lift,
  leave in the basket → success when it lies in the basket, *wholly* inside;
- ``move_lone``: one garment; a shallow ``parallel-narrow`` grasp, lift,
  leave on the left area → success when every node lies inside the left area
  (in the laundry world a shallow pinch on a lone flat garment often closes
  on nothing: then it fails without a landing to judge);
- ``move_lone_deep``: the same with a deep ``tripod-wide`` grasp (down at the
  table, so it holds the garment): the landing itself;
- ``shallow_fresh_2``: a fresh pile of two; a shallow grasp and lift →
  success when exactly one garment is carried;
- ``shallow_handled_2``: a pile of two the robot has made: both taken by a
  deep grasp and dropped together on the left area (even seeds) or moved
  there one at a time, the second onto the first (odd seeds); then the same
  shallow grasp and lift → exactly one carried;
- ``deep_3``: a fresh pile of three; a deep ``tripod-wide`` grasp and lift →
  two or more carried;
- ``random_5``: a fresh pile of five (partial occlusion on even seeds, total
  on odd ones), then ``RANDOM_ACTIONS`` random actions: from a random area
  that holds a garment, a remove (probability ``RANDOM_REMOVE_P``) into the
  basket, or a move to the other area with a random depth and hand
  configuration → success when no physics fault ends it.  These trials are
  where faults per 1,000 actions come from in earnest (run them alone with
  ``--only random_5``).

Every trial also counts its actions (a grasp with its lift, leave and settle), its
lifts and those that ended carrying a garment the hand did not hold, the
physics faults (a :class:`twin.errors.TwinFault` ends the trial and counts
as its failure) and the deepest garment–garment penetration
(:mod:`twin.penetration`) after each action.  :func:`run` gives each rate as
its counts (successes, trials), faults per 1,000 actions and the deepest
penetration; the command prints each rate with its Wilson 95 % interval
(:mod:`behaviors.lab.separation_bench`: the twin holds no statistics).
"""

from __future__ import annotations

import multiprocessing
import time
from collections.abc import Sequence
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from twin import layout
from twin.config import Occlusion
from twin.errors import TwinFault, TwinInputError
from twin.hand import CONFIGURATIONS, REMOVE_CONFIGURATION
from twin.motions import GraspDepth, Motion, Target
from twin.penetration import max_penetration
from twin.scene import Twin
from twin.truth import place_of, wholly_inside
from twin.world import world_named

#: Trial kinds, in the order the bench prints them, with what success means.
KINDS: dict[str, str] = {
    "remove_lone": "lone garment removed -> in the basket, wholly inside",
    "move_lone": "lone garment moved -> wholly inside the target area",
    "move_lone_deep": "lone garment moved by a deep grasp -> wholly inside the target area",
    "shallow_fresh_2": "shallow grasp, fresh pile of 2 -> exactly one taken",
    "shallow_handled_2": "shallow grasp, pile of 2 made by the robot -> exactly one taken",
    "deep_3": "deep grasp, fresh pile of 3 -> two or more taken",
    "random_5": "random actions on a pile of 5 -> no physics fault",
}
#: Actions of a ``random_5`` trial, and the chance that one is a remove.
RANDOM_ACTIONS = 12
RANDOM_REMOVE_P = 0.25
MOVE_HANDS = tuple(name for name in CONFIGURATIONS if name != REMOVE_CONFIGURATION)
SHALLOW_HAND = "parallel-narrow"
DEEP_HAND = "tripod-wide"
#: First seed of the bench's trials (trial k of a kind uses seed FIRST_SEED + k).
FIRST_SEED = 1000


@dataclass(frozen=True)
class TrialResult:
    """One scripted trial.

    Attributes:
        kind: the trial kind (a key of KINDS).
        seed: its seed.
        success: did it end as the kind's success says?
        detail: what happened (garments carried, places), or the fault.
        actions: actions begun (a grasp with its lift, leave and settle is one).
        faults: physics faults (0 or 1: a fault ends the trial).
        penetration_m: deepest garment-garment crossing seen after any action, metres.
        wall_s: wall-clock seconds the trial took.
        stray: garments on the table but in neither area at the end.
        lost: garments off the table and out of the basket at the end.
        lifts: lifts done.
        lifts_carrying_unheld: lifts that ended carrying a garment the hand did not
            hold (hanging on the held one, lying on it, or locked to it by crossed
            meshes).
        table_dips: nodes pressed more than ``THROUGH_TABLE_M`` into the table for
            a moment, and pushed back out (the watchdog's dips, no fault).
        deepest_table_sink_m: the deepest such dip (or fault), metres under the top.
    """

    kind: str
    seed: int
    success: bool
    detail: str
    actions: int
    faults: int
    penetration_m: float
    wall_s: float
    stray: int = 0
    lost: int = 0
    lifts: int = 0
    lifts_carrying_unheld: int = 0
    table_dips: int = 0
    deepest_table_sink_m: float = 0.0


class NoClothError(Exception):
    """A scripted trial found no cloth where it was to grasp."""


def highest_in(twin: Twin, area: str) -> NDArray[np.float64]:
    """(3,) the highest cloth node over ``area`` ('left' or 'right'), world metres."""
    bounds = layout.LEFT_AREA if area == "left" else layout.RIGHT_AREA
    nodes = np.concatenate(twin.node_positions())
    over = bounds.contains(nodes[:, 0], nodes[:, 1])
    if not np.any(over):
        raise NoClothError(f"no cloth over the {area} area")
    points = nodes[over]
    return points[int(np.argmax(points[:, 2]))]


def cloth_centre_in(twin: Twin, area: str) -> NDArray[np.float64]:
    """(3,) the mean of the cloth nodes over ``area`` (the truth standing for the
    centre of the cloth the executive sees there: ``behaviors.executive.placing``)."""
    bounds = layout.LEFT_AREA if area == "left" else layout.RIGHT_AREA
    nodes = np.concatenate(twin.node_positions())
    over = bounds.contains(nodes[:, 0], nodes[:, 1])
    if not np.any(over):
        raise NoClothError(f"no cloth over the {area} area")
    centre: NDArray[np.float64] = nodes[over].mean(axis=0)
    return centre


class _Run:
    """Runs motions on a twin, counting actions and the deepest penetration."""

    def __init__(self, twin: Twin) -> None:
        self.twin = twin
        self.actions = 0
        self.penetration_m = 0.0
        self.lifts = 0
        self.lifts_carrying_unheld = 0
        self.drop_offset: list[float] = [0.0, 0.0]

    def motions(self, *motions: Motion, action: bool = True) -> bool:
        """Run motions in turn (``action``: they begin an action: grasp ... leave)."""
        self.actions += int(action)
        for motion in motions:
            if not self.twin.run(motion):
                return False
        self._measure()
        return True

    def settle(self) -> None:
        self.twin.run(self.twin.settle())
        self._measure()

    def lifted(self) -> None:
        """Count a lift, and whether it carries a garment the hand does not hold."""
        self.lifts += 1
        self.lifts_carrying_unheld += int(bool(set(self.twin.carried) - set(self.twin.held)))

    def _measure(self) -> None:
        depth = max_penetration(self.twin.node_positions(), self.twin.config.nodes_per_side)
        self.penetration_m = max(self.penetration_m, depth)

    def grasp_lift(self, area: str, depth: GraspDepth, hand: str) -> tuple[int, ...]:
        point = highest_in(self.twin, area)
        self.drop_offset = (point - cloth_centre_in(self.twin, area))[:2].tolist()
        self.motions(self.twin.grasp(point.tolist(), depth, hand), self.twin.lift())
        self.lifted()
        return self.twin.carried

    def remove(self, area: str) -> None:
        """The remove grasp at the area's highest cloth, lift, leave in the basket, settle."""
        point = highest_in(self.twin, area)
        self.motions(self.twin.remove_grasp(point.tolist()), self.twin.lift())
        self.lifted()
        self.motions(self.twin.leave(Target.BASKET), action=False)
        self.settle()

    def move(self, area: str, depth: GraspDepth, hand: str, target: Target) -> tuple[int, ...]:
        carried = self.grasp_lift(area, depth, hand)
        self.motions(self.twin.leave(target, self.drop_offset), action=False)
        self.settle()
        return carried


def _trial_body(run: _Run, kind: str, seed: int) -> tuple[bool, str]:
    twin = run.twin
    if kind == "remove_lone":
        run.remove("right")
        nodes = twin.node_positions()[0]
        place = place_of(nodes)
        inside = wholly_inside(nodes, "basket")
        return place == "basket" and inside, f"place {place}, wholly inside {inside}"
    if kind in ("move_lone", "move_lone_deep"):
        deep = kind == "move_lone_deep"
        depth, hand = (GraspDepth.DEEP, DEEP_HAND) if deep else (GraspDepth.SHALLOW, SHALLOW_HAND)
        carried = run.move("right", depth, hand, Target.LEFT)
        nodes = twin.node_positions()[0]
        inside = wholly_inside(nodes, "left")
        return inside, f"carried {list(carried)}, place {place_of(nodes)}, wholly inside {inside}"
    if kind in ("shallow_fresh_2", "shallow_handled_2"):
        area = "right"
        if kind == "shallow_handled_2":
            area = "left"
            if seed % 2 == 0:
                run.move("right", GraspDepth.DEEP, DEEP_HAND, Target.LEFT)
            else:  # one at a time (if the first move took both, they lie there already)
                for _ in range(2):
                    if twin.ground_truth().right:
                        run.move("right", GraspDepth.SHALLOW, SHALLOW_HAND, Target.LEFT)
            truth = twin.ground_truth()
            if len(truth.left) != 2:
                return False, f"setup: the left area holds {list(truth.left)}, not both"
        carried = run.grasp_lift(area, GraspDepth.SHALLOW, SHALLOW_HAND)
        return len(carried) == 1, f"carried {list(carried)}"
    if kind == "deep_3":
        carried = run.grasp_lift("right", GraspDepth.DEEP, DEEP_HAND)
        return len(carried) >= 2, f"carried {list(carried)}"
    if kind == "random_5":
        return True, _random_actions(run, np.random.default_rng(seed))
    raise ValueError(f"unknown trial kind {kind!r}")


def _random_actions(run: _Run, rng: np.random.Generator) -> str:
    """``RANDOM_ACTIONS`` random actions (fewer if the areas empty); where the garments end."""
    twin = run.twin
    for _ in range(RANDOM_ACTIONS):
        truth = twin.ground_truth()
        areas = [a for a in ("left", "right") if getattr(truth, a)]
        if not areas:
            break
        area = areas[int(rng.integers(len(areas)))]
        if rng.random() < RANDOM_REMOVE_P:
            run.remove(area)
        else:
            depth = GraspDepth.DEEP if rng.random() < 0.5 else GraspDepth.SHALLOW
            hand = MOVE_HANDS[int(rng.integers(len(MOVE_HANDS)))]
            run.move(area, depth, hand, Target.RIGHT if area == "left" else Target.LEFT)
    t = twin.ground_truth()
    return (
        f"{run.actions} actions; left {len(t.left)}, right {len(t.right)}, basket "
        f"{len(t.basket)}, stray {len(t.stray)}, lost {len(t.elsewhere)}"
    )


GARMENTS_FOR = {
    "remove_lone": 1,
    "move_lone": 1,
    "move_lone_deep": 1,
    "shallow_fresh_2": 2,
    "shallow_handled_2": 2,
    "deep_3": 3,
    "random_5": 5,
}


def run_trial(kind: str, seed: int, world: str = "clean") -> TrialResult:
    """One scripted trial of ``kind`` on the pile of ``seed`` in ``world`` (twin/world.py;
    run it in a fresh process)."""
    start = time.perf_counter()
    occlusion = Occlusion.TOTAL if kind == "random_5" and seed % 2 else Occlusion.PARTIAL
    config = world_named(world).config(GARMENTS_FOR[kind], seed, occlusion)
    twin = Twin(config)
    run = _Run(twin)
    faults = stray = lost = 0
    try:
        twin.make_pile()
        success, detail = _trial_body(run, kind, seed)
        truth = twin.ground_truth()
        stray, lost = len(truth.stray), len(truth.elsewhere)
    except TwinFault as fault:
        success, detail, faults = False, f"{type(fault).__name__}: {fault}", 1
    except NoClothError as missing:
        success, detail = False, str(missing)
    finally:
        twin.close()
    return TrialResult(
        kind,
        seed,
        success,
        detail,
        run.actions,
        faults,
        run.penetration_m,
        time.perf_counter() - start,
        stray,
        lost,
        run.lifts,
        run.lifts_carrying_unheld,
        twin.watchdog.dips,
        twin.watchdog.deepest_sink_m,
    )


def _trial_job(job: tuple[str, int, str]) -> TrialResult:
    return run_trial(*job)


def run_trials(
    trials: int,
    workers: int | None = None,
    kinds: Sequence[str] = tuple(KINDS),
    world: str = "clean",
) -> list[TrialResult]:
    """``trials`` of every kind in ``kinds``, each in a fresh process, in job order."""
    jobs = [(kind, FIRST_SEED + k, world) for kind in kinds for k in range(trials)]
    ctx = multiprocessing.get_context("spawn")
    with ctx.Pool(workers, maxtasksperchild=1) as pool:
        return pool.map(_trial_job, jobs, chunksize=1)


def summarise(results: list[TrialResult]) -> dict[str, Any]:
    """The bench's figures from trial results: each kind run → ``(successes, trials)``
    and ``{kind}_means`` (what success means), then the counts and extremes of all."""
    figures: dict[str, Any] = {}
    for kind, meaning in KINDS.items():
        mine = [r for r in results if r.kind == kind]
        if not mine:
            continue
        figures[kind] = (sum(r.success for r in mine), len(mine))
        figures[f"{kind}_means"] = meaning
    actions = sum(r.actions for r in results)
    faults = sum(r.faults for r in results)
    figures["faults_per_1000_actions"] = 1000.0 * faults / max(1, actions)
    figures["faults"] = f"{faults} in {actions} actions"
    figures["garments_stray_at_end"] = sum(r.stray for r in results)
    figures["garments_lost_at_end"] = sum(r.lost for r in results)
    figures["max_penetration_m"] = max((r.penetration_m for r in results), default=0.0)
    figures["table_dips"] = f"{sum(r.table_dips for r in results)} in {actions} actions"
    figures["deepest_table_sink_m"] = max((r.deepest_table_sink_m for r in results), default=0.0)
    lifts = sum(r.lifts for r in results)
    unheld = sum(r.lifts_carrying_unheld for r in results)
    figures["lifts_carrying_unheld"] = f"{unheld} of {lifts} lifts"
    figures["trial_wall_s_median"] = float(np.median([r.wall_s for r in results]))
    figures["failures"] = [f"{r.kind} seed {r.seed}: {r.detail}" for r in results if not r.success]
    return figures


def run(repeats: int, only: Sequence[str] = (), world: str | None = None) -> dict[str, Any]:
    """``clothsep bench separation``: ``repeats`` trials of each kind (the bench's entry);
    ``only``: just these kinds; ``world``: ``clean`` (default) or ``laundry``."""
    name = world or "clean"
    world_named(name, "bench separation")
    unknown = [k for k in only if k not in KINDS]
    if unknown:
        raise TwinInputError(
            f"bench separation: --only: expected kinds among {', '.join(KINDS)}, "
            f"found {', '.join(unknown)}"
        )
    figures = summarise(run_trials(repeats, kinds=tuple(only) or tuple(KINDS), world=name))
    return {"world": name, **figures}


def results_as_dicts(results: list[TrialResult]) -> list[dict[str, Any]]:
    """Trial results as plain dicts (for JSON)."""
    return [asdict(r) for r in results]
