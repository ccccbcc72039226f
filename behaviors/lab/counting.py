"""``clothsep bench counting``: how well perception counts the garments of the twin's piles.

Issue #11, point 1.  For each of ``--piles`` seeded piles of 1–6 garments
(1–``--largest``, up to ten: issue #13) built on the right area
(:meth:`twin.scene.Twin.make_pile`, as episodes and calibration build
theirs), one camera frame goes through the real
perception, the call the executive counts garments with
(:class:`behaviors.episodes.wiring.PerceptionAdapter`), and the twin gives
two truths per area: the garments *present* (:meth:`Twin.ground_truth`: most
of a garment's nodes lie there) and the garments *visible* (at least
:data:`VISIBLE_MIN_AREA_M2` of the garment seen on the area in the camera's
segmentation, :mod:`twin.visibility`).  Each pile gives two samples, one per
area (the empty left area fills row 0, as in calibration).

Piles: pile ``k`` holds ``n = 1 + k % L`` garments (``L`` = ``--largest``,
6 by default), and piles of 2 or more alternate partial and total occlusion
from one round of ``L`` to the next (total when ``n + k // L`` is even: 1
partial, 2 total, 3 partial, … then 2 partial, 3 total, …), so every ``2 L``
piles hold each size of 2–``L`` once in each mode; a pile of one is always
partial.  Its garments are drawn from :data:`GARMENT_SCENARIO`'s five, plus
:data:`SIXTH_GARMENT` for piles of six (for ``L`` > 6, from
:data:`LARGE_GARMENT_SCENARIO`'s ten), with the scenario's camera noise; a
totally occluded pile holds the pool's smallest garment (the one
the others can hide), as in calibration.  Every pile runs in its own fresh
process (the twin reproduces a run bit for bit only for the first world of a
process); the same ``--piles`` and ``--seed`` give the same figures.  A pile
whose build faults (no accepted draw, physics) is counted as discarded.

The matrices bucket the counts as a model of count cap ``--cap`` K does (0 …
K, >K; 3 by default, the paper's, and only then is the paper's Table II
printed beside them).

Worlds (``--world``): ``clean`` (the default) draws the piles as above;
``laundry`` (or any :data:`twin.world.WORLDS` name) draws each pile's ``n``
garments with that world's own draw (:meth:`twin.world.World.garments`:
prints, stripes, shared colours), from the pile's seed, and builds it with
the world's grasps and camera (a Kinect v1 for ``laundry``, depth noise then
comes from the camera alone); piles of 2 or more alternate partial and total
occlusion as above, the twin choosing which garment a total pile hides.

Perception modes (``--perception``): every frame is counted by the project's
count (``project``), by the paper's colour histogram (``colour-histogram``,
:mod:`perception.histogram`), or by both (``both``, the default: their
matrices side by side, on the same frames).  Each mode perceives with a fresh
copy of the pile's perception stream, so both fit the same table plane and
the project's figures are those a run of that mode alone gives.
"""

from __future__ import annotations

import dataclasses
import json
import os
import sys
from collections.abc import Sequence
from dataclasses import asdict, dataclass, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from behaviors.episodes.paper import PAPER_TABLE_II_RIGHT_PERCENT
from behaviors.episodes.scenario import SCENARIO_DIR, Garment, Scenario, load_scenario
from behaviors.errors import ExecutiveInputError
from behaviors.executive.ports import Percept
from behaviors.lab import counting_report
from behaviors.lab.batch import run_batch
from behaviors.lab.confusion import confusion, row_accuracy
from behaviors.lab.counting_piles import MAX_PILE
from behaviors.lab.progress import Progress
from perception.errors import PerceptionInputError
from perception.files import write_text_atomic
from perception.frame import Frame, load_frame, save_frame
from perception.params import PERCEPTION_MODES, CountParams, PerceptionMode
from planning.buckets import PAPER_BUCKETS, PAPER_COUNT_CAP, CountBuckets
from planning.statistics import MAX_COUNT_CAP
from twin.config import MAX_GARMENTS, GarmentSpec
from twin.errors import TwinInputError
from twin.world import WORLDS, world_named

if TYPE_CHECKING:
    from twin.config import TwinConfig

#: The scenario whose garments and camera noise the piles use (calibration's default).
GARMENT_SCENARIO = SCENARIO_DIR / "paper-5-partial.yaml"
#: The sixth garment, for piles of six (the scenario has five): cyan, hue 180°, at
#: least 49° from every hue of the five (red 0°, yellow 53°, green 129°, blue 229°,
#: magenta 300°), so perception's hue histogram keeps it a class of its own; it is
#: the sixth colour of perception's synthetic palette too.  The twin's own sixth
#: colour, orange (30°), lies 23° from the yellow.
SIXTH_GARMENT = Garment(width_m=0.16, length_m=0.15, colour=(30, 180, 190))
#: The scenario whose ten garments piles of more than :data:`MAX_PILE` are drawn from.
LARGE_GARMENT_SCENARIO = SCENARIO_DIR / "twin-10-partial.yaml"
#: A garment is *visible* in an area when at least this much of it is seen there, m²:
#: perception's own floor (``CountParams.min_area_m2``, 10 cm²: a smaller patch of a
#: colour is not counted as a garment), so the matrix against visible garments shows
#: perception's own errors (colours merged, pieces split) apart from the occlusion no
#: counter with that floor could see through.
VISIBLE_MIN_AREA_M2 = CountParams().min_area_m2
#: Piles when ``--piles`` is not given (the issue's measurement asks for >= 200).
DEFAULT_PILES = 12
#: The occlusion groups the bench reports, in order.
GROUPS = ("partial", "total", "all")
#: ``--perception`` choices: one mode, or ``both`` (every mode, the default).
PERCEPTION_CHOICES = (*PERCEPTION_MODES, "both")
#: The :class:`PileResult` fields holding each mode's ``(left, right)`` counts.
SEEN_FIELDS: dict[PerceptionMode, tuple[str, str]] = {
    "project": ("seen_left", "seen_right"),
    "colour-histogram": ("histogram_left", "histogram_right"),
}
_ALL_SEEN = frozenset(name for pair in SEEN_FIELDS.values() for name in pair)


@dataclass(frozen=True)
class PileSpec:
    """One pile to build and count (picklable: it crosses into a worker process).

    Attributes:
        index: position in the batch.
        garments: the pile's garments, in drop order.
        occlusion: ``partial`` or ``total``.
        seed: the pile's seed (the twin's and perception's streams spawn from it).
        depth_noise_m: camera depth noise, standard deviation at 1 m, metres.
        frames: "" or a folder to keep the pile's frame and truths in
            (:func:`pile_files`), for :func:`rescore_pile` to count again.
        handled: the robot first carries the pile to the left area (calibration's
            deep grasps, :func:`behaviors.lab.calibration.carry_pile_left`), and
            the frame is taken then: a pile as the robot's own drops leave it.
        perception: the modes its frame is counted in.
        world: "" (the clean world, ``garments``) or the name of the
            :data:`twin.world.WORLDS` world whose draw gave ``world_garments``
            and whose grasps and camera the pile is built with.
        world_garments: the pile's garments drawn in ``world`` (drop order);
            () with ``world`` "".
    """

    index: int
    garments: tuple[Garment, ...]
    occlusion: str
    seed: int
    depth_noise_m: float
    frames: str = ""
    handled: bool = False
    perception: tuple[PerceptionMode, ...] = ("project",)
    world: str = ""
    world_garments: tuple[GarmentSpec, ...] = ()

    @property
    def size(self) -> int:
        """Garments in the pile."""
        return len(self.world_garments) if self.world else len(self.garments)


@dataclass(frozen=True)
class PileResult:
    """What one pile's frame showed, per area.

    Attributes:
        index, occlusion, seed: from the spec.
        garments: garments in the pile.
        present_left, present_right: garments there (ground truth, node majority).
        visible_left, visible_right: garments with >= VISIBLE_MIN_AREA_M2 seen there.
        seen_left, seen_right: garments perception counted there (raw, before bucketing),
            in the ``project`` mode; -1 where not counted in it.
        visible_right_m2: per garment (drop order), m² seen on the right area.
        visible_left_m2: the same on the left area (empty in piles kept before it
            was recorded).
        note: "" or what went wrong (a discarded pile, garments stray or lost).
        discarded: the pile was not built (its counts are -1 and count nowhere).
        handled: the frame shows the pile after the robot carried it (``PileSpec``).
        histogram_left, histogram_right: the same counted in the ``colour-histogram``
            mode (the paper's count); -1 where not counted in it.
    """

    index: int
    occlusion: str
    seed: int
    garments: int
    present_left: int
    present_right: int
    visible_left: int
    visible_right: int
    seen_left: int
    seen_right: int
    visible_right_m2: tuple[float, ...]
    note: str = ""
    discarded: bool = False
    handled: bool = False
    visible_left_m2: tuple[float, ...] = ()
    histogram_left: int = -1
    histogram_right: int = -1

    def samples(
        self, mode: PerceptionMode = "project"
    ) -> tuple[tuple[int, int, int], tuple[int, int, int]]:
        """``((present, visible, seen), …)`` for the left and the right area, seen in ``mode``."""
        left, right = (getattr(self, name) for name in SEEN_FIELDS[mode])
        return (
            (self.present_left, self.visible_left, left),
            (self.present_right, self.visible_right, right),
        )


def garment_pool(scenario: Scenario) -> tuple[Garment, ...]:
    """The six garments piles are drawn from: the scenario's five and :data:`SIXTH_GARMENT`."""
    return (*scenario.garments, SIXTH_GARMENT)


def pool_for(largest: int) -> tuple[tuple[Garment, ...], Scenario]:
    """The garments piles of up to ``largest`` are drawn from, and the scenario they come
    from (its camera noise is the piles')."""
    if largest <= MAX_PILE:
        scenario = load_scenario(GARMENT_SCENARIO)
        return garment_pool(scenario), scenario
    scenario = load_scenario(LARGE_GARMENT_SCENARIO)
    return scenario.garments, scenario


def plan_piles(
    piles: int,
    seed: int,
    pool: Sequence[Garment],
    depth_noise_m: float,
    largest: int = MAX_PILE,
    world: str = "",
) -> list[PileSpec]:
    """The batch's piles of 1..``largest`` garments (see the module docstring); seeded by
    ``seed`` alone.  With ``world`` (a :data:`twin.world.WORLDS` name), each pile's
    garments are drawn in that world instead of from ``pool``.

    Raises:
        ValueError: ``piles < 1``, ``largest < 1`` or a pool of fewer than ``largest``
            garments.
    """
    if piles < 1:
        raise ValueError(f"piles must be >= 1, got {piles}")
    if largest < 1:
        raise ValueError(f"largest must be >= 1, got {largest}")
    if len(pool) < largest:
        raise ValueError(f"the garment pool needs {largest} garments, has {len(pool)}")
    smallest = min(range(len(pool)), key=lambda i: pool[i].width_m * pool[i].length_m)
    specs = []
    for k, child in enumerate(np.random.SeedSequence(seed).spawn(piles)):
        n = 1 + k % largest
        occlusion = "total" if n >= 2 and (n + k // largest) % 2 == 0 else "partial"
        rng = np.random.default_rng(child)
        pile_seed = int(child.generate_state(1, np.uint64)[0] >> np.uint64(2))
        if world:
            drawn = world_named(world, "bench counting: --world").garments(n, rng)
            specs.append(
                PileSpec(k, (), occlusion, pile_seed, 0.0, world=world, world_garments=drawn)
            )
            continue
        picked = rng.permutation(len(pool))[:n]
        if occlusion == "total" and smallest not in picked:
            picked[0] = smallest  # a total pile hides its smallest garment
        specs.append(
            PileSpec(
                index=k,
                garments=tuple(pool[int(i)] for i in picked),
                occlusion=occlusion,
                seed=pile_seed,
                depth_noise_m=depth_noise_m,
            )
        )
    return specs


def pile_files(folder: Path, index: int) -> tuple[Path, Path]:
    """Where pile ``index``'s frame (``.npz``) and its result without the counts (``.json``)
    are kept in ``folder``."""
    return folder / f"pile-{index:04d}.npz", folder / f"pile-{index:04d}.json"


def _streams(spec: PileSpec) -> tuple[TwinConfig, np.random.Generator]:
    """The pile's twin configuration and perception noise stream, both from its seed."""
    from behaviors.episodes.wiring import seeded_pile

    if spec.world:
        from twin.config import Occlusion, TwinConfig

        # The seeds as seeded_pile draws them; the world's garments, grasps and camera.
        w = WORLDS[spec.world]
        twin_seq, perception_seq = np.random.SeedSequence(spec.seed).spawn(2)
        return TwinConfig(
            garments=spec.world_garments,
            occlusion=Occlusion(spec.occlusion),
            seed=int(twin_seq.generate_state(1, np.uint64)[0] >> np.uint64(2)),
            depth_noise_m=0.0,
            grasps=w.grasps,
            camera=w.camera,
            rim_height_m=w.rim_height_m,
            source=f"counting pile {spec.index}",
        ), np.random.default_rng(perception_seq)
    return seeded_pile(
        spec.garments, spec.occlusion, spec.seed, spec.depth_noise_m, f"counting pile {spec.index}"
    )


def _perceive(frame: Frame, rng: np.random.Generator, mode: PerceptionMode = "project") -> Percept:
    """The executive's perception call on a pile's frame, counting in ``mode``."""
    from behaviors.episodes.wiring import PerceptionAdapter

    return PerceptionAdapter(rng, mode).perceive(frame)


def _seen(spec: PileSpec, frame: Frame) -> dict[str, Any]:
    """The :data:`SEEN_FIELDS` of every mode of ``spec`` (the others -1) for ``frame``;
    each mode perceives with a fresh copy of the pile's perception stream."""
    out: dict[str, Any] = dict.fromkeys(sorted(_ALL_SEEN), -1)
    for mode in spec.perception:
        percept = _perceive(frame, _streams(spec)[1], mode)
        left, right = SEEN_FIELDS[mode]
        out[left], out[right] = percept.seen_left, percept.seen_right
    return out


def run_pile(spec: PileSpec) -> PileResult:
    """Build the pile, perceive one frame, read both truths (run it in a fresh process)."""
    from behaviors.episodes.wiring import TwinAdapter
    from behaviors.executive.ports import PhysicsFault
    from twin.visibility import twin_visibility

    config, _ = _streams(spec)
    n = spec.size
    try:
        adapter = TwinAdapter(config)
    except PhysicsFault as fault:
        result = _discarded(spec, n, f"discarded: {fault}")
        _keep(spec, None, result)
        return result
    try:
        if spec.handled:
            from behaviors.episodes.wiring import PerceptionAdapter
            from behaviors.lab.calibration import carry_pile_left

            carry_pile_left(adapter, PerceptionAdapter(_streams(spec)[1]))
        frame = adapter.capture()
        seen_by_mode = _seen(spec, frame)
        truth = adapter.twin.ground_truth()
        seen = twin_visibility(adapter.twin)
    except PhysicsFault as fault:
        result = _discarded(spec, n, f"discarded: handling: {fault}")
        _keep(spec, None, result)
        return result
    finally:
        adapter.close()
    astray = sorted(truth.stray + truth.elsewhere)
    result = PileResult(
        spec.index,
        spec.occlusion,
        spec.seed,
        n,
        present_left=len(truth.left),
        present_right=len(truth.right),
        visible_left=len(seen.visible("left", VISIBLE_MIN_AREA_M2)),
        visible_right=len(seen.visible("right", VISIBLE_MIN_AREA_M2)),
        visible_right_m2=tuple(round(a, 6) for a in seen.right_m2),
        note=f"garments in no area: {astray}" if astray else "",
        handled=spec.handled,
        visible_left_m2=tuple(round(a, 6) for a in seen.left_m2),
        **seen_by_mode,
    )
    _keep(spec, frame, result)
    return result


def _discarded(spec: PileSpec, garments: int, note: str) -> PileResult:
    """The result of a pile whose build or handling faulted (counts -1, counted nowhere)."""
    return PileResult(
        spec.index,
        spec.occlusion,
        spec.seed,
        garments,
        present_left=-1,
        present_right=-1,
        visible_left=-1,
        visible_right=-1,
        seen_left=-1,
        seen_right=-1,
        visible_right_m2=(),
        note=note,
        discarded=True,
        handled=spec.handled,
    )


def _keep(spec: PileSpec, frame: Frame | None, result: PileResult) -> None:
    """With ``spec.frames``: write the pile's frame and its truths (atomically)."""
    if not spec.frames:
        return
    frame_path, truth_path = pile_files(Path(spec.frames), spec.index)
    if frame is not None:
        save_frame(frame_path, frame)
    truths = {k: v for k, v in asdict(result).items() if k not in _ALL_SEEN}
    write_text_atomic(truth_path, json.dumps(truths, sort_keys=True) + "\n", make_parents=True)


def rescore_pile(spec: PileSpec, folder: Path) -> PileResult:
    """Count pile ``spec`` again from the frame and truths kept in ``folder`` (no physics).

    Raises:
        ExecutiveInputError: the pile's files are missing, unreadable or of another pile.
    """
    frame_path, truth_path = pile_files(folder, spec.index)
    try:
        truths = json.loads(truth_path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise ExecutiveInputError(
            f"{truth_path}: no such file (was the batch run with --frames {folder} "
            "and the same --piles and --seed?)"
        ) from None
    except json.JSONDecodeError:
        raise ExecutiveInputError(f"{truth_path}: expected a JSON object") from None
    if not isinstance(truths, dict) or truths.get("seed") != spec.seed:
        found = truths.get("seed") if isinstance(truths, dict) else truths
        raise ExecutiveInputError(
            f"{truth_path}: seed: expected {spec.seed} (pile {spec.index} of this --seed), "
            f"found {found}"
        )
    if truths.get("garments") != spec.size:
        raise ExecutiveInputError(
            f"{truth_path}: garments: expected {spec.size} (pile {spec.index} of "
            f"this --largest), found {truths.get('garments')}"
        )
    fields = {f.name for f in dataclasses.fields(PileResult)} - _ALL_SEEN
    truths.setdefault("handled", False)  # folders kept before handled piles existed
    truths.setdefault("visible_left_m2", [])  # ... or the left area's visible areas
    if truths["handled"] != spec.handled:
        raise ExecutiveInputError(
            f"{truth_path}: handled: expected {str(spec.handled).lower()} "
            f"(the batch's --handled), found {str(truths['handled']).lower()}"
        )
    if set(truths) != fields:
        raise ExecutiveInputError(
            f"{truth_path}: expected the fields {', '.join(sorted(fields))}, "
            f"found {', '.join(sorted(truths))}"
        )
    truths["visible_right_m2"] = tuple(truths["visible_right_m2"])
    truths["visible_left_m2"] = tuple(truths["visible_left_m2"])
    if truths["discarded"]:
        unseen: dict[str, Any] = dict.fromkeys(_ALL_SEEN, -1)
        return PileResult(**truths, **unseen)
    _visible_again(truths)
    try:
        frame = load_frame(frame_path)
    except PerceptionInputError as error:
        raise ExecutiveInputError(str(error)) from None
    return PileResult(**truths, **_seen(spec, frame))


def _visible_again(truths: dict[str, Any]) -> None:
    """Recount the visible garments of kept truths at today's VISIBLE_MIN_AREA_M2.

    From the per-garment areas kept; the left area of a pile kept without its
    list keeps its stored count unless nothing is present there (then 0).
    """
    truths["visible_right"] = sum(a >= VISIBLE_MIN_AREA_M2 for a in truths["visible_right_m2"])
    if truths["visible_left_m2"]:
        truths["visible_left"] = sum(a >= VISIBLE_MIN_AREA_M2 for a in truths["visible_left_m2"])
    elif truths["present_left"] == 0:
        truths["visible_left"] = 0


def _group(
    results: Sequence[PileResult], buckets: CountBuckets, mode: PerceptionMode = "project"
) -> dict[str, Any]:
    """One occlusion group's matrices and per-row accuracy (against present and visible)
    of the counts in ``mode``; the paper's Table II beside the rows against present when
    ``buckets`` are the paper's."""
    samples = [s for r in results for s in r.samples(mode)]
    figures: dict[str, Any] = {"piles": len(results), "samples": len(samples)}
    paper = buckets.cap == PAPER_COUNT_CAP
    for truth, column in (("present", 0), ("visible", 1)):
        table = confusion(((s[column], s[2]) for s in samples), buckets)
        figures[f"seen_x_{truth}"] = table.tolist()
        rows = []
        for i, row in enumerate(row_accuracy(table, buckets)):
            entry = {**asdict(row), "share": row.share}
            if truth == "present" and paper:
                entry["paper_percent"] = PAPER_TABLE_II_RIGHT_PERCENT[i]
            rows.append(entry)
        figures[f"right_vs_{truth}"] = rows
    return figures


def summarise(
    results: Sequence[PileResult],
    seed: int,
    buckets: CountBuckets = PAPER_BUCKETS,
    largest: int = MAX_PILE,
    modes: Sequence[PerceptionMode] = ("project",),
) -> dict[str, Any]:
    """The bench's figures (JSON-ready) from pile results in batch order, bucketed by
    ``buckets`` (piles of 1..``largest`` garments), for the counts of each of ``modes``.

    ``groups`` holds the first mode's matrices (as before there were modes),
    ``groups_by_mode`` every mode's, ``perception`` the modes in order."""
    if not modes:
        raise ValueError("summarise: at least one perception mode")
    kept = [r for r in results if not r.discarded]
    groups = {
        "partial": [r for r in kept if r.occlusion == "partial"],
        "total": [r for r in kept if r.occlusion == "total"],
        "all": kept,
    }
    by_mode = {
        mode: {name: _group(group, buckets, mode) for name, group in groups.items()}
        for mode in modes
    }
    return {
        "piles": len(results),
        "seed": seed,
        "largest": largest,
        "count_cap": buckets.cap,
        "bucket_labels": list(buckets.labels),
        "handled": any(r.handled for r in results),
        "discarded": len(results) - len(kept),
        "visible_min_area_m2": VISIBLE_MIN_AREA_M2,
        "perception": list(modes),
        "groups": by_mode[modes[0]],
        "groups_by_mode": by_mode,
        "pile_results": [asdict(r) for r in results],
    }


def run(
    *,
    piles: int | None = None,
    seed: int | None = None,
    workers: int | None = None,
    png: Path | None = None,
    frames: Path | None = None,
    from_frames: Path | None = None,
    handled: bool = False,
    largest: int | None = None,
    cap: int | None = None,
    perception: str | None = None,
    world: str | None = None,
) -> dict[str, Any]:
    """``clothsep bench counting``: build, perceive and score the piles; the figures.

    Args:
        piles: piles to build (>= 1; default :data:`DEFAULT_PILES`).
        seed: the batch's one seed (>= 0; default 1).
        workers: processes at a time (>= 1; default the CPU count).
        png: also draw the matrices into this PNG file.
        frames: also keep every pile's frame and truths in this folder.
        from_frames: build no pile: count again from the frames and truths a batch
            of the same ``piles`` and ``seed`` kept (``frames``), with today's
            perception — the quick way to measure a change to the count.
        handled: every pile is first carried to the left area by the robot
            (:attr:`PileSpec.handled`); the same piles otherwise.
        largest: piles of 1..``largest`` garments (1..``twin.config.MAX_GARMENTS``;
            default :data:`MAX_PILE`).
        cap: the count cap K the matrices bucket by (1..``MAX_COUNT_CAP``; default 3,
            the paper's).
        perception: ``project``, ``colour-histogram`` (the paper's count) or ``both``
            (the default): the modes every frame is counted in.
        world: ``clean`` (the default: the scenario's garments, as before there were
            worlds) or ``laundry`` (:data:`twin.world.WORLDS`): what the piles'
            garments look like and the camera that sees them.

    Raises:
        ExecutiveInputError: an option out of range (names it and what was expected).
    """
    piles = DEFAULT_PILES if piles is None else piles
    seed = 1 if seed is None else seed
    workers = (os.cpu_count() or 1) if workers is None else workers
    largest = MAX_PILE if largest is None else largest
    cap = PAPER_COUNT_CAP if cap is None else cap
    for option, value, low in (
        ("--piles", piles, 1),
        ("--seed", seed, 0),
        ("--workers", workers, 1),
    ):
        if value < low:
            raise ExecutiveInputError(f"bench counting: {option}: expected >= {low}, found {value}")
    for option, value, low, high in (
        ("--largest", largest, 1, MAX_GARMENTS),
        ("--cap", cap, 1, MAX_COUNT_CAP),
    ):
        if not low <= value <= high:
            raise ExecutiveInputError(
                f"bench counting: {option}: expected {low}..{high}, found {value}"
            )
    modes = _modes(perception)
    world = "clean" if world is None else world
    try:
        world_named(world, "bench counting: --world")
    except TwinInputError as error:
        raise ExecutiveInputError(str(error)) from None
    if png is not None:
        _check_writable(png)
    if frames is not None and from_frames is not None:
        raise ExecutiveInputError("bench counting: --frames: not with --from-frames")
    pool, scenario = pool_for(largest)
    drawn_in = "" if world == "clean" else world
    specs = plan_piles(piles, seed, pool, scenario.camera_noise.depth_std_m, largest, drawn_in)
    specs = [replace(spec, perception=modes) for spec in specs]
    if handled:
        specs = [replace(spec, handled=True) for spec in specs]
    if from_frames is not None:
        results = [rescore_pile(spec, from_frames) for spec in specs]
    else:
        kept: dict[int, PileResult] = {}
        if frames is not None:
            specs = [replace(spec, frames=str(frames)) for spec in specs]
            kept = {s.index: rescore_pile(s, frames) for s in specs if _is_kept(s, frames)}
            if kept:
                print(
                    f"bench counting: {len(kept)} piles kept in {frames}: counted again "
                    "from their frames, the rest built",
                    file=sys.stderr,
                )
        todo = [spec for spec in specs if spec.index not in kept]
        progress = Progress(len(todo), counted="", unit="piles")
        built = run_batch(
            run_pile, todo, workers=workers, on_result=lambda _, __: progress.finished()
        )
        by_index = kept | {spec.index: result for spec, result in zip(todo, built, strict=True)}
        results = [by_index[spec.index] for spec in specs]
    figures = summarise(results, seed, CountBuckets(cap), largest, modes)
    figures["world"] = world
    if png is not None:
        counting_report.write_png(figures, png)
    return figures


def _is_kept(spec: PileSpec, folder: Path) -> bool:
    """Are pile ``spec``'s frame and truths in ``folder`` (a batch resumed)?"""
    return all(path.exists() for path in pile_files(folder, spec.index))


def _modes(perception: str | None) -> tuple[PerceptionMode, ...]:
    """The modes of a ``--perception`` choice (None: ``both``)."""
    choice = "both" if perception is None else perception
    if choice == "both":
        return PERCEPTION_MODES
    for mode in PERCEPTION_MODES:
        if choice == mode:
            return (mode,)
    raise ExecutiveInputError(
        f"bench counting: --perception: expected {', '.join(PERCEPTION_CHOICES)}, found {choice}"
    )


def _check_writable(png: Path) -> None:
    """Refuse a ``--png`` path that could not be written, before the batch runs."""
    if png.is_dir():
        raise ExecutiveInputError(
            f"bench counting: --png: expected a file name, found a folder {png}"
        )
    folder = next((p for p in png.absolute().parents if p.exists()), Path("/"))
    if not folder.is_dir() or not os.access(folder, os.W_OK):
        raise ExecutiveInputError(f"bench counting: --png: expected a writable place, found {png}")


def render_text(figures: dict[str, Any]) -> str:
    """The figures as the bench prints them (see :mod:`behaviors.lab.counting_report`)."""
    return counting_report.text(figures)
