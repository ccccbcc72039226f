"""``clothsep bench fidelity``: the paper's robot measured in the twin (Tables I and II).

A *trial* builds a seeded pile of ``present`` garments drawn for the world
(:mod:`twin.world`: the hard ``laundry`` world by default) on the right
area, takes one camera frame, counts the garments per area with each
perception mode on that same frame (the paper's colour histogram and the
project's), and makes one grasp of the trial's kind at its grasp point, as
the paper's robot would: *action 9* (``move R->L wrinkle shallow/config-3``,
the paper's ``{wrinkle}{lifted{finger 3}}``: a shallow grasp at the most
wrinkled point, to the left area) or the *remove* grasp (to the basket).
Garments taken = garments that left the right area (ground truth).

Rows: action 9 on piles of 1, 2, 3 and >3 (alternately 4 and 5) garments,
the remove on piles of 1 and 2; piles of 2 or more alternate partial and
total occlusion (a total pile's first garment is drawn small, so the others
can hide it).  *Look* trials (a frame, no grasp) on partially occluded
piles of 3 and >3 garments fill Table II's rows.  Table II is measured on
the partially occluded frames (every garment partly visible: the paper's
perception test; a fully hidden garment is seen by no camera), each giving
two samples: the right area (present) and the empty left area (row 0, from
every frame); the totally occluded frames are printed as a table of their
own.

Each trial runs in a fresh process (the twin reproduces a run bit for bit
only for the first world of a process); the trials are appended to
``--out`` line by line as they finish, so a batch interrupted resumes where
it stopped (the file's header must match the settings).  A trial whose pile
cannot be built or whose physics faults is *discarded*, counted as such, and
replaced by a spare of its row (:func:`with_spares`).
"""

from __future__ import annotations

import dataclasses
import json
import os
import time
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np

from behaviors.errors import ExecutiveInputError
from behaviors.executive.ports import (
    MotionKind,
    MotionRequest,
    PhysicsFault,
    Place,
    PointKind,
)
from behaviors.lab.batch import run_batch
from behaviors.lab.fidelity_tables import (
    GOAL_GRASP_ROWS,
    GOAL_OBSERVE_ROWS,
    LABELS,
    REMOVE_TWO_GOAL,
    Row,
    correct_rate,
    render_rows,
    rows_to_json,
    table_rows,
)
from behaviors.lab.grasp_overrides import parse_grasp_overrides
from behaviors.lab.stats import wilson_percent
from perception.params import PerceptionMode
from planning.statistics import read_statistics
from twin.config import TwinConfig
from twin.grasp_physics import grasp_physics_from_mapping
from twin.world import World, world_named

#: The paper's model file: its Table I (action 9) and Table II are read from it.
PAPER_MODEL = Path(__file__).resolve().parents[2] / "models" / "paper.yaml"
#: The paper's action 9 as the clothes model names it.
ACTION_9 = "move R->L wrinkle shallow/config-3"
#: Trial kinds: (grasp point, depth, the model's hand) and the rows each is tried on.
KINDS: dict[str, tuple[PointKind, str, str, bool]] = {
    "action-9": ("wrinkle", "shallow", "config-3", False),
    "remove": ("highest", "shallow", "pinch", True),
    "look": ("highest", "shallow", "pinch", False),  # a frame only: no grasp
}
ROWS: dict[str, tuple[int, ...]] = {
    "action-9": (1, 2, 3, 4),
    "remove": (1, 2),
    "look": (3, 4),
}
#: The perception modes every frame is counted with (the paper's first).
MODES: tuple[PerceptionMode, ...] = ("colour-histogram", "project")
FORMAT = "clothsep-fidelity/1"


@dataclass(frozen=True)
class FidelitySpec:
    """One trial (picklable).

    Attributes:
        index: position in the batch.
        kind: a key of :data:`KINDS`.
        present: garments in the pile (1..5; row 4 alternates 4 and 5).
        occlusion: ``partial`` or ``total``.
        seed: the trial's seed (garments, pile, camera and perception streams).
        world: the world's name.
        grasps: the world's grasp settings overridden (field → value; {} = none).
    """

    index: int
    kind: str
    present: int
    occlusion: str
    seed: int
    world: str
    grasps: tuple[tuple[str, float | bool], ...] = ()


@dataclass(frozen=True)
class FidelityResult:
    """What one trial measured.

    Attributes:
        index, kind, present, occlusion, seed: from the spec.
        seen: perception mode → ``[seen_left, seen_right]`` (raw counts), {} if discarded.
        taken: garments that left the right area, None if discarded.
        note: what happened (a failed grasp's reason, a discard's cause), "".
        wall_s: wall-clock seconds the trial took.
        held: the garments the grip rule held (their indices; [] for none or no grasp).
        grip: per garment with nodes under the hand, its mesh cell's area (m²) and the
            heights above the fingertips (m) of its nodes in the fingers' triangle
            when the hand closed (``twin.scene.Twin.last_grip``): what the grip
            volume's height, slack and least pinched cloth decide about.
    """

    index: int
    kind: str
    present: int
    occlusion: str
    seed: int
    seen: dict[str, list[int]]
    taken: int | None
    note: str
    wall_s: float
    held: list[int] = dataclasses.field(default_factory=list)
    grip: dict[str, list[float]] = dataclasses.field(default_factory=dict)


#: Spare trials per row: run, each with a seed of its own, in place of the row's trials
#: that were discarded (a pile the builder could not make, a physics fault), so that
#: a row keeps its ``trials_per_row``.
SPARES_PER_ROW = 5


def _cells() -> list[tuple[str, int]]:
    return [(kind, row) for kind in KINDS for row in ROWS[kind]]


def _trial_seed(seed: int, number: int) -> int:
    """The seed of trial ``number`` of the batch's seed (spares after the planned ones)."""
    child = np.random.SeedSequence(seed, spawn_key=(number,))
    return int(child.generate_state(1, np.uint64)[0] >> np.uint64(2))


def plan(trials_per_row: int, seed: int, world: str, grasps: dict[str, Any]) -> list[FidelitySpec]:
    """The batch's trials: ``trials_per_row`` per kind and row, each with its own seed."""
    cells = _cells()
    seeds = np.random.SeedSequence(seed).spawn(len(cells) * trials_per_row)
    specs: list[FidelitySpec] = []
    overrides = tuple(sorted(grasps.items()))
    for number, (kind, row) in enumerate(cells):
        for t in range(trials_per_row):
            child = seeds[number * trials_per_row + t]
            present = row if row < 4 else 4 + t % 2
            alternate = kind != "look" and present >= 2 and (t // 2) % 2 == 1
            occlusion = "total" if alternate else "partial"
            trial_seed = int(child.generate_state(1, np.uint64)[0] >> np.uint64(2))
            specs.append(
                FidelitySpec(len(specs), kind, present, occlusion, trial_seed, world, overrides)
            )
    return specs


def with_spares(
    specs: Sequence[FidelitySpec],
    results: Sequence[FidelityResult],
    trials_per_row: int,
    seed: int,
    run: Callable[[list[FidelitySpec]], list[FidelityResult]],
) -> list[FidelityResult]:
    """``results`` and, for each discarded trial, a spare of its row run in its place.

    A spare has the discarded trial's kind, garments present and occlusion and a
    seed of its own (:data:`SPARES_PER_ROW` per row at most; a discarded spare is
    replaced too).  ``run`` runs specs and returns their results (resuming: the
    spares are the same on every run of the batch).
    """
    planned = len(_cells()) * trials_per_row
    by_index = {s.index: s for s in specs}
    used: dict[int, int] = {}
    out = list(results)
    pending = [r for r in results if r.note.startswith("discarded")]
    while pending:
        extra = []
        for r in pending:
            spec = by_index[r.index]
            row = (
                spec.index // trials_per_row
                if spec.index < planned
                else ((spec.index - planned) // SPARES_PER_ROW)
            )
            k = used.get(row, 0)
            if k >= SPARES_PER_ROW:
                continue
            used[row] = k + 1
            index = planned + row * SPARES_PER_ROW + k
            spare = dataclasses.replace(spec, index=index, seed=_trial_seed(seed, index))
            by_index[index] = spare
            extra.append(spare)
        if not extra:
            break
        new = run(extra)
        out.extend(new)
        pending = [r for r in new if r.note.startswith("discarded")]
    return out


def trial_config(spec: FidelitySpec, world: World) -> tuple[TwinConfig, np.random.Generator]:
    """The trial's twin configuration (:meth:`twin.world.World.config`) and its perception
    generator, both from the trial's seed."""
    from behaviors.episodes.wiring import world_pile

    source = f"fidelity trial {spec.index}"
    return world_pile(world.name, spec.present, spec.occlusion, spec.seed, source, spec.grasps)


def _run_motion(adapter: Any, request: MotionRequest) -> tuple[bool, str]:
    motion = adapter.start(request)
    while True:
        status = motion.step()
        if status.state != "running":
            return status.state == "success", status.reason


def run_trial(spec: FidelitySpec) -> FidelityResult:
    """Build the pile, count it in every mode, grasp, count what left the right area."""
    from behaviors.episodes.wiring import TwinAdapter, perceive_in_modes

    start = time.perf_counter()
    world = world_named(spec.world)
    config, perception_rng = trial_config(spec, world)

    def result(seen: dict[str, list[int]], taken: int | None, note: str) -> FidelityResult:
        wall = time.perf_counter() - start
        fields = (spec.index, spec.kind, spec.present, spec.occlusion, spec.seed)
        twin = adapter.twin if adapter is not None else None
        held = list(twin.held) if twin is not None else []
        grip = (
            {str(i): [cell, *heights] for i, (cell, heights) in twin.last_grip.items()}
            if twin is not None
            else {}
        )
        return FidelityResult(*fields, seen, taken, note, round(wall, 3), held, grip)

    adapter: TwinAdapter | None = None
    try:
        adapter = TwinAdapter(config)
    except PhysicsFault as fault:
        return result({}, None, f"discarded: pile: {fault}")
    try:
        frame = adapter.capture()
        percepts = perceive_in_modes(frame, perception_rng, MODES)
        seen: dict[str, list[int]] = {m: [p.seen_left, p.seen_right] for m, p in percepts.items()}
        if spec.kind == "look":
            return result(seen, 0, "")
        point_kind, depth, hand, remove = KINDS[spec.kind]
        point = percepts["colour-histogram"].grasp_points.get(("right", point_kind))
        if point is None:
            return result(seen, 0, f"no {point_kind} grasp point in the right area")
        before = set(adapter.twin.ground_truth().right)
        request = MotionRequest(
            kind="remove_grasp" if remove else "grasp",
            place="right",
            point=point,
            depth=depth,
            hand=hand,
        )
        gripped, reason = _run_motion(adapter, request)
        if not gripped:
            return result(seen, 0, reason or "grasp failed")
        target: Place = "basket" if remove else "left"
        kinds: tuple[MotionKind, ...] = ("lift", "leave", "settle")
        for kind in kinds:
            _run_motion(adapter, MotionRequest(kind=kind, place=target))
        after = set(adapter.twin.ground_truth().right)
        return result(seen, len(before - after), "")
    except PhysicsFault as fault:
        return result({}, None, f"discarded: {fault}")
    finally:
        adapter.close()


# -- the batch: resumable, one line per trial ----------------------------------------------


def header(trials_per_row: int, seed: int, world: str, grasps: dict[str, Any]) -> dict[str, Any]:
    """The results file's first line: what the trials were planned from, and the world's
    settings they run on (so a file is not resumed on code whose world has changed)."""
    return {
        "format": FORMAT,
        "world": world,
        "grasps": dict(sorted(grasps.items())),
        "trials_per_row": trials_per_row,
        "seed": seed,
        "settings": world_settings(world, grasps),
    }


def world_settings(world: str, grasps: dict[str, Any]) -> dict[str, Any]:
    """Every value the world's trials depend on: its grasps (with ``grasps`` applied),
    camera and garment draw, as JSON-ready values."""
    from twin.laundry import COLOUR_WEIGHTS, PATTERN_WEIGHTS

    named = world_named(world)
    physics = grasp_physics_from_mapping(dict(grasps), "bench fidelity", named.grasps)
    settings: dict[str, Any] = {
        "grasps": {k: v for k, v in asdict(physics).items() if k != "source"},
        "camera": asdict(named.camera),
    }
    if named.laundry is not None:
        settings["laundry"] = json.loads(json.dumps(asdict(named.laundry)))
        settings["colour_weights"] = dict(COLOUR_WEIGHTS)
        settings["pattern_weights"] = dict(PATTERN_WEIGHTS)
    return settings


def _read_done(path: Path, head: dict[str, Any]) -> dict[int, FidelityResult]:
    """The trials already in ``path`` (its header must be ``head``)."""
    if not path.exists():
        return {}
    lines = path.read_text(encoding="utf-8").splitlines()
    if not lines:
        return {}
    try:
        found = json.loads(lines[0])
    except json.JSONDecodeError:
        raise ExecutiveInputError(
            f"{path}: line 1: expected the JSON header of a fidelity batch"
        ) from None
    if found != head:
        raise ExecutiveInputError(
            f"{path}: header: expected {json.dumps(head, sort_keys=True)}, found "
            f"{json.dumps(found, sort_keys=True)} (another batch's file: give another --out)"
        )
    done = {}
    for number, line in enumerate(lines[1:], start=2):
        try:
            record = FidelityResult(**json.loads(line))
        except (json.JSONDecodeError, TypeError):
            if number == len(lines):  # a last line cut short by an interruption
                continue
            raise ExecutiveInputError(f"{path}: line {number}: expected a trial record") from None
        done[record.index] = record
    return done


def run_trials(
    specs: Sequence[FidelitySpec], out: Path | None, head: dict[str, Any], workers: int
) -> list[FidelityResult]:
    """Run the trials not yet in ``out`` (appending each as it ends); all results, by index."""
    done = _read_done(out, head) if out is not None else {}
    todo = [s for s in specs if s.index not in done]
    if out is not None:
        out.parent.mkdir(parents=True, exist_ok=True)
        if not done:
            with out.open("w", encoding="utf-8") as f:
                f.write(json.dumps(head, sort_keys=True) + "\n")
    handle = out.open("a", encoding="utf-8") if out is not None else None

    def keep(_: int, record: FidelityResult) -> None:
        done[record.index] = record
        if handle is not None:
            handle.write(json.dumps(asdict(record), sort_keys=True) + "\n")
            handle.flush()

    try:
        if todo:
            run_batch(run_trial, todo, workers=workers, on_result=keep)
    finally:
        if handle is not None:
            handle.close()
    return [done[s.index] for s in specs if s.index in done]


# -- the tables ------------------------------------------------------------------------------


def paper_tables() -> tuple[dict[int, list[float]], dict[int, list[float]]]:
    """The paper's Table I (action 9) and Table II, present bucket → five percentages."""
    stats = read_statistics(PAPER_MODEL)
    names = [a.name for a in stats.actions]
    grasp = stats.grasp[names.index(ACTION_9)].probabilities
    observe = stats.observe["right"].probabilities
    table_i = {p: [100.0 * float(v) for v in grasp[p]] for p in range(1, 5)}
    table_ii = {p: [100.0 * float(v) for v in observe[p]] for p in range(5)}
    return table_i, table_ii


def summarise(results: Sequence[FidelityResult], head: dict[str, Any]) -> dict[str, Any]:
    """The bench's figures: both tables, the remove's doubles and the goal checks."""
    table_i, table_ii = paper_tables()
    kept = [r for r in results if r.taken is not None]
    grasp_rows = table_rows(
        [(r.present, r.taken or 0) for r in kept if r.kind == "action-9"], table_i
    )
    observe: dict[str, tuple[Row, ...]] = {}
    observe_total: dict[str, tuple[Row, ...]] = {}
    partial = [r for r in kept if r.occlusion == "partial"]
    total = [r for r in kept if r.occlusion == "total"]
    for mode in MODES:
        observe_total[mode] = table_rows([(r.present, r.seen[mode][1]) for r in total], table_ii)
        samples = [(r.present, r.seen[mode][1]) for r in partial] + [
            (0, r.seen[mode][0]) for r in kept
        ]
        observe[mode] = table_rows(samples, table_ii)
    removes = {
        p: [r.taken or 0 for r in kept if r.kind == "remove" and r.present == p] for p in (1, 2)
    }
    doubles = sum(t >= 2 for t in removes[2])
    low, high = wilson_percent(doubles, len(removes[2]))
    lone_ok = sum(t == 1 for t in removes[1])
    lone_low, lone_high = wilson_percent(lone_ok, len(removes[1]))
    paper_mode = observe["colour-histogram"]
    goal_i = all(r.matches for r in grasp_rows if r.present in GOAL_GRASP_ROWS)
    goal_ii = all(r.matches for r in paper_mode if r.present in GOAL_OBSERVE_ROWS)
    doubles_rate = doubles / max(1, len(removes[2]))
    project_beats = [
        correct_rate(ours).rate_percent >= correct_rate(paper).paper_percent
        for ours, paper in zip(observe["project"], paper_mode, strict=True)
    ]
    enough = all(r.trials >= 30 for r in grasp_rows if r.present in GOAL_GRASP_ROWS)
    return {
        "settings": head,
        "trials": len(results),
        "discarded": len(results) - len(kept),
        "table_i_action_9": rows_to_json(grasp_rows),
        "table_ii": {mode: rows_to_json(rows) for mode, rows in observe.items()},
        "table_ii_total_occlusion": {
            mode: rows_to_json(rows) for mode, rows in observe_total.items()
        },
        "remove_on_two_takes_two_or_more": {
            "count": doubles,
            "trials": len(removes[2]),
            "percent": round(100.0 * doubles_rate, 1),
            "interval": [round(low, 1), round(high, 1)],
        },
        "remove_on_one_takes_it": {
            "count": lone_ok,
            "trials": len(removes[1]),
            "interval": [round(lone_low, 1), round(lone_high, 1)],
        },
        "project_correct_at_least_paper_per_row": project_beats,
        "goal": {
            "table_i_rows_1_2_3_match": goal_i,
            "table_ii_rows_match": goal_ii,
            "remove_on_two_doubles_at_least_25_percent": doubles_rate >= REMOVE_TWO_GOAL,
            "project_perception_at_least_paper_every_row": all(project_beats),
            "at_least_30_trials_per_row": enough,
        },
        "wall_s_median": float(np.median([r.wall_s for r in results])) if results else 0.0,
    }


def render_text(figures: dict[str, Any]) -> str:
    """The side-by-side tables as text."""
    table_i, table_ii = paper_tables()
    lines = [
        f"fidelity: {figures['trials']} trials ({figures['discarded']} discarded), "
        f"settings {json.dumps(figures['settings'], sort_keys=True)}"
    ]
    for title, key, paper, outcome in (
        ("Table I, action 9 (wrinkle, shallow, config 3): garments taken", None, table_i, "taken"),
    ):
        del key
        lines += render_rows(title, outcome, _rows(figures["table_i_action_9"], paper))
    for mode, rows in figures["table_ii"].items():
        title = f"Table II, perception {mode}: garments seen (partial occlusion)"
        lines += render_rows(title, "seen", _rows(rows, table_ii))
    for mode, rows in figures["table_ii_total_occlusion"].items():
        title = f"Beyond Table II, perception {mode}: garments seen (total occlusion)"
        lines += render_rows(title, "seen", _rows(rows, table_ii))
    d = figures["remove_on_two_takes_two_or_more"]
    lines.append(
        f"remove on a pile of two takes two or more: {d['count']} of {d['trials']} "
        f"({d['percent']} %, {d['interval'][0]}-{d['interval'][1]} %; the paper's premise: >= 25 %)"
    )
    lone = figures["remove_on_one_takes_it"]
    lines.append(
        f"remove on a lone garment takes it: {lone['count']} of {lone['trials']} "
        f"({lone['interval'][0]}-{lone['interval'][1]} %)"
    )
    for name, ok in figures["goal"].items():
        lines.append(f"goal {name}: {'met' if ok else 'NOT met'}")
    lines.append(f"trial wall time, median: {figures['wall_s_median']:.1f} s")
    return "\n".join(lines)


def _rows(rows: list[dict[str, Any]], paper: dict[int, list[float]]) -> tuple[Row, ...]:
    """Rows back from their JSON form (for the text)."""
    from behaviors.lab.fidelity_tables import Cell

    out = []
    for r in rows:
        present = LABELS.index(r["present"])
        cells = tuple(
            Cell(c["count"], c["percent"], c["interval"][0], c["interval"][1], c["paper_percent"])
            for c in r["cells"]
        )
        out.append(Row(present, r["trials"], cells, r["distance"]))
    del paper
    return tuple(out)


def run(
    trials: int | None = None,
    seed: int | None = None,
    workers: int | None = None,
    world: str | None = None,
    out: Path | None = None,
    grasps: str | None = None,
    only: Sequence[str] = (),
) -> dict[str, Any]:
    """``clothsep bench fidelity``: the batch (resumed from ``out``) and its figures.

    ``only``: run just the trials of these kinds (``action-9``, ``remove``); the
    trials are those of the whole batch, so a later run without it resumes them.
    """
    unknown = [k for k in only if k not in KINDS]
    if unknown:
        raise ExecutiveInputError(
            f"bench fidelity: --only: expected kinds among {', '.join(KINDS)}, "
            f"found {', '.join(unknown)}"
        )
    per_row = 30 if trials is None else trials
    if per_row < 1:
        raise ExecutiveInputError(f"bench fidelity: --trials: expected >= 1, found {per_row}")
    name = world or "laundry"
    world_named(name, "bench fidelity")
    overrides = parse_grasp_overrides(grasps, "bench fidelity: --grasps")
    head = header(per_row, 1 if seed is None else seed, name, overrides)
    specs = [s for s in plan(per_row, head["seed"], name, overrides) if not only or s.kind in only]
    processes = workers or os.cpu_count() or 1
    results = run_trials(specs, out, head, processes)
    results = with_spares(
        specs, results, per_row, head["seed"], lambda extra: run_trials(extra, out, head, processes)
    )
    return summarise(results, head)
