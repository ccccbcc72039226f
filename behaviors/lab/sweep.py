"""A difficulty sweep: one knob of the world's grasps, the planners' rows at each value.

A sweep file (YAML) names a base scenario, one knob (grasp settings of
:class:`twin.grasp_physics.GraspPhysics` set together to each value), the
values, the planners and the batch sizes.  At each value (a *point*) the
sweep calibrates a model in that world, solves its policy and runs every
planner's episodes on the same seeds (``clothsep sweep``,
behaviors/commands/sweep.py); this module holds the plan, the point's
scenario files, the summary of what has run (``sweep.jsonl``: one row per
point and planner, with its Wilson interval) and the figure drawn from it.

A point's folder (``OUT/point-<i>/``) holds ``calibration.jsonl`` (the trial
log), ``model.yaml`` and ``model.policy``, a scenario per planner
(``<planner>.yaml``) and that planner's episode logs (``<planner>/``).

The grasp kinds the knob does not shape (:func:`kinds_split`; a knob of
shallow and remove settings leaves the deep grasps, which also make the
handled piles, as they are) are calibrated once, in
``OUT/shared-calibration.jsonl``, and every point's model counts those
trials with its own of the kinds the knob shapes: the same trials as a
point would run itself, in a world that is the same for them at every point.
"""

from __future__ import annotations

import json
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

import yaml

from behaviors.episodes.episode_log import file_sha256, package_version
from behaviors.episodes.figures import plt, write_figure_png
from behaviors.episodes.scenario import load_scenario
from behaviors.errors import ExecutiveInputError
from behaviors.lab.stats import wilson_percent
from perception.files import write_text_atomic
from twin.grasp_physics import FIELD_GRASPS, FIELDS, grasp_physics_from_mapping

if TYPE_CHECKING:
    from behaviors.lab.calibration import TrialSpec
    from behaviors.lab.estimate import Estimate

#: The planners a sweep may run (the scenario's ``planner`` field).
PLANNERS = ("pomdp", "mdp", "greedy", "oracle")
#: The summary's first line's type, and its rows'.
HEADER_TYPE = "sweep-header"
ROW_TYPE = "sweep-point"
#: The trial log of the kinds the knob does not shape, in the sweep's --out.
SHARED_LOG = "shared-calibration.jsonl"
#: Line colour per planner in the figure.
COLOURS = {"pomdp": "tab:blue", "mdp": "tab:orange", "greedy": "tab:gray", "oracle": "tab:green"}


@dataclass(frozen=True)
class SweepSpec:
    """One sweep.

    Attributes:
        path: the sweep file.
        name: the sweep's name (its summary's and figure's).
        description: one line on what the knob stands for.
        scenario: the base scenario each point's scenarios copy (its world, pile,
            occlusion, step budget; ``planner``, ``model``, ``policy`` replaced).
        knob: the grasp settings set to each value (``GraspPhysics`` fields).
        label: the knob's axis label (with its unit).
        values: the knob's values, one point each, in the settings' units.
        planners: the planners run at every point.
        episodes: episodes per point and planner.
        first_seed: the episodes' seeds first_seed, first_seed + 1, ... (the
            same piles at every point and for every planner).
        trials: calibration trials per (grasp kind, present) cell at every point.
        calibration_seed: the calibrations' seed (the same piles at every point).
        base_model: the statistics file whose actions and settings each
            point's calibrated model keeps.
        solve_timeout_s: ``clothsep solve --timeout`` for each point's policy, seconds.
        base: the base scenario file's mapping, as read (each point's scenarios copy it).
        world: the base scenario's named world.
        base_name, base_planner: the base scenario's name and planner.
    """

    path: Path
    name: str
    description: str
    scenario: Path
    knob: tuple[str, ...]
    label: str
    values: tuple[float, ...]
    planners: tuple[str, ...]
    episodes: int
    first_seed: int
    trials: int
    calibration_seed: int
    base_model: Path
    solve_timeout_s: float
    base: dict[str, Any]
    world: str
    base_name: str
    base_planner: str


def load_sweep(path: Path) -> SweepSpec:
    """Read and check a sweep file (paths in it are relative to it).

    Raises:
        ExecutiveInputError: an unreadable file, a missing or wrong field (named).
    """
    try:
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise ExecutiveInputError(f"{path}: no such sweep file") from None
    except (OSError, UnicodeDecodeError, yaml.YAMLError) as error:
        raise ExecutiveInputError(f"{path}: cannot read the sweep ({error})") from None
    if not isinstance(data, dict):
        raise ExecutiveInputError(f"{path}: expected a mapping of sweep fields")
    here = path.resolve().parent

    def field(name: str, kind: type | tuple[type, ...], what: str) -> Any:
        value = data.get(name)
        if not isinstance(value, kind) or isinstance(value, bool):
            raise ExecutiveInputError(f"{path}: {name}: expected {what}, found {value!r}")
        return value

    def positive(name: str, what: str) -> int:
        value = field(name, int, what)
        if value < 1:
            raise ExecutiveInputError(f"{path}: {name}: expected {what}, found {value}")
        return int(value)

    knob = field("knob", list, f"a list of grasp settings ({', '.join(FIELDS)})")
    if not knob or any(k not in FIELDS for k in knob):
        raise ExecutiveInputError(
            f"{path}: knob: expected a list of grasp settings ({', '.join(FIELDS)}), found {knob!r}"
        )
    values = field("values", list, "a list of at least two numbers")
    numbers = [v for v in values if isinstance(v, int | float) and not isinstance(v, bool)]
    if len(values) < 2 or len(numbers) < len(values):
        raise ExecutiveInputError(
            f"{path}: values: expected a list of at least two numbers, found {values!r}"
        )
    planners = field("planners", list, f"a list of planners ({', '.join(PLANNERS)})")
    known = [p for p in planners if p in PLANNERS]
    if not planners or len(set(known)) < len(planners):
        raise ExecutiveInputError(
            f"{path}: planners: expected distinct planners of {', '.join(PLANNERS)}, "
            f"found {planners!r}"
        )
    calibration = field("calibration", dict, "a mapping of trials, seed and base")
    for key in ("trials", "seed", "base"):
        if key not in calibration:
            raise ExecutiveInputError(f"{path}: calibration.{key}: expected a value, found none")
    trials, seed, base = calibration["trials"], calibration["seed"], calibration["base"]
    if not isinstance(trials, int) or isinstance(trials, bool) or trials < 1:
        raise ExecutiveInputError(f"{path}: calibration.trials: expected >= 1, found {trials!r}")
    if not isinstance(seed, int) or isinstance(seed, bool):
        raise ExecutiveInputError(f"{path}: calibration.seed: expected an integer, found {seed!r}")
    if not isinstance(base, str):
        raise ExecutiveInputError(f"{path}: calibration.base: expected a path, found {base!r}")
    timeout = field("solve_timeout_s", (int, float), "seconds (a number > 0)")
    if timeout <= 0:
        raise ExecutiveInputError(f"{path}: solve_timeout_s: expected > 0, found {timeout}")
    scenario_path = here / field("scenario", str, "the base scenario's path")
    scenario = load_scenario(scenario_path)
    spec = SweepSpec(
        path=path,
        name=field("name", str, "a name"),
        description=str(data.get("description", "")),
        scenario=scenario_path,
        knob=tuple(knob),
        label=field("label", str, "the knob's axis label"),
        values=tuple(float(v) for v in values),
        planners=tuple(planners),
        episodes=positive("episodes", "episodes per point and planner (>= 1)"),
        first_seed=field("first_seed", int, "an integer seed"),
        trials=trials,
        calibration_seed=seed,
        base_model=here / base,
        solve_timeout_s=float(timeout),
        base=yaml.safe_load(scenario_path.read_text(encoding="utf-8")),
        world=scenario.world,
        base_name=scenario.name,
        base_planner=scenario.planner,
    )
    if not spec.base_model.is_file():
        raise ExecutiveInputError(
            f"{path}: calibration.base: expected a statistics file, found no {spec.base_model}"
        )
    for value in spec.values:  # each point's world must be one the twin accepts
        point_scenario(spec, 0, value, spec.planners[0])
    return spec


def point_dir(out: Path, index: int) -> Path:
    """Point ``index``'s folder in the sweep's ``out``."""
    return out / f"point-{index}"


def grasps_at(spec: SweepSpec, value: float) -> dict[str, Any]:
    """The base scenario's grasp overrides with the knob's settings at ``value``."""
    grasps = dict(spec.base.get("grasps") or {})
    grasps.update({name: value for name in spec.knob})
    return grasps


def point_scenario(spec: SweepSpec, index: int, value: float, planner: str) -> dict[str, Any]:
    """The scenario (a mapping, as a scenario file holds it) that ``planner`` runs at
    point ``index`` (knob at ``value``): the base scenario with the point's grasps,
    model and policy (files of the point's folder) and ``planner``, checked."""
    data = {k: v for k, v in spec.base.items() if k != "paper_row"}
    data.update(
        name=f"{spec.name}-{index}-{planner}",
        description=f"{spec.description} ({', '.join(spec.knob)} = {value:g}), {planner}",
        planner=planner,
        model="model.yaml",
        policy="model.policy",
        grasps=grasps_at(spec, value),
    )
    grasp_physics_from_mapping(data["grasps"], f"{spec.path}: values: {value:g}")
    return data


def write_point_scenarios(spec: SweepSpec, out: Path, index: int) -> dict[str, Path]:
    """Write point ``index``'s scenario file per planner (atomically); planner → path."""
    folder = point_dir(out, index)
    written = {}
    for planner in spec.planners:
        path = folder / f"{planner}.yaml"
        data = point_scenario(spec, index, spec.values[index], planner)
        text = yaml.safe_dump(data, sort_keys=False)
        write_text_atomic(path, text, make_parents=True)
        written[planner] = path
    return written


def summary_header(spec: SweepSpec) -> dict[str, Any]:
    """The summary's first line: what was swept, over what, with which code."""
    return {
        "type": HEADER_TYPE,
        "sweep": spec.name,
        "description": spec.description,
        "knob": list(spec.knob),
        "label": spec.label,
        "values": list(spec.values),
        "planners": list(spec.planners),
        "episodes": spec.episodes,
        "first_seed": spec.first_seed,
        "calibration_trials_per_cell": spec.trials,
        "calibration_seed": spec.calibration_seed,
        "sweep_sha256": file_sha256(spec.path),
        "package_version": package_version(),
    }


def kinds_split(spec: SweepSpec) -> tuple[tuple[str, ...], tuple[str, ...]]:
    """(the base model's grasp kinds the knob shapes, those it does not), by name, in
    the model's order (:data:`twin.grasp_physics.FIELD_GRASPS`).  A knob that shapes
    the deep grasps shapes every kind: deep grasps make the handled piles."""
    from behaviors.lab.calibration import grasp_kinds
    from planning.clothes import load_clothes_model

    shaped: set[str] = set()
    for name in spec.knob:
        shaped |= FIELD_GRASPS.get(name, frozenset({"deep", "shallow", "remove"}))
    kinds = grasp_kinds(load_clothes_model(spec.base_model).actions)
    if "deep" in shaped:
        return tuple(k.name for k in kinds), ()
    changed = [k for k in kinds if ("remove" if k.remove else k.depth) in shaped]
    return tuple(k.name for k in changed), tuple(k.name for k in kinds if k not in changed)


def point_rows(spec: SweepSpec, out: Path) -> list[dict[str, Any]]:
    """One row per point and planner whose batch has finished episodes, in point order:
    the knob's value, episodes, separated and its Wilson 95 % interval (percent), and
    the calibration behind the point's model (trials used: its own and the shared ones
    it counts, ``calibration_shared_trials`` of them)."""
    rows: list[dict[str, Any]] = []
    shared = _calibration_trials(out / SHARED_LOG) if kinds_split(spec)[1] else 0
    for index, value in enumerate(spec.values):
        folder = point_dir(out, index)
        trials = _calibration_trials(folder / "calibration.jsonl") + shared
        for planner in spec.planners:
            episodes = _episode_rows(folder / planner / "episodes.jsonl")
            if not episodes:
                continue
            separated = sum(1 for r in episodes if r.get("separated"))
            low, high = wilson_percent(separated, len(episodes))
            rows.append(
                {
                    "type": ROW_TYPE,
                    "point": index,
                    "value": value,
                    "planner": planner,
                    "episodes": len(episodes),
                    "separated": separated,
                    "interval_percent": [round(low, 1), round(high, 1)],
                    "seeds": [min(r["seed"] for r in episodes), max(r["seed"] for r in episodes)],
                    "garments_lost": sum(int(r.get("garments_lost", 0)) for r in episodes),
                    "calibration_trials": trials,
                    "calibration_shared_trials": shared,
                    "model_sha256": file_sha256(folder / "model.yaml"),
                }
            )
    return rows


def _records(path: Path, kind: str) -> list[dict[str, Any]]:
    """The records of type ``kind`` in the JSON-lines file ``path`` ([] if there is none
    yet); a line cut by a kill is skipped (the batch's resume writes it again)."""
    if not path.is_file():
        return []
    found = []
    for line in path.read_text(encoding="utf-8").splitlines():
        try:
            obj = json.loads(line)
        except json.JSONDecodeError:
            continue
        if isinstance(obj, dict) and obj.get("type") == kind:
            found.append(obj)
    return found


def _episode_rows(path: Path) -> list[dict[str, Any]]:
    return _records(path, "episode")


def _calibration_trials(path: Path) -> int:
    return len(_records(path, "trial"))


def write_summary(path: Path, header: dict[str, Any], rows: Sequence[dict[str, Any]]) -> None:
    """The sweep's summary (header line, then a row per point and planner), atomically."""
    lines = [json.dumps(header, sort_keys=True), *(json.dumps(r, sort_keys=True) for r in rows)]
    write_text_atomic(path, "\n".join(lines) + "\n", make_parents=True)


def read_summary(path: Path) -> tuple[dict[str, Any], list[dict[str, Any]]]:
    """A sweep summary's header and rows.

    Raises:
        ExecutiveInputError: not a sweep summary (named), or a bad line.
    """
    try:
        lines = path.read_text(encoding="utf-8").splitlines()
    except FileNotFoundError:
        raise ExecutiveInputError(f"{path}: no such sweep summary") from None
    records = []
    for number, line in enumerate(lines, start=1):
        try:
            records.append(json.loads(line))
        except json.JSONDecodeError:
            raise ExecutiveInputError(f"{path}: line {number}: not a JSON object") from None
    if not records or not isinstance(records[0], dict) or records[0].get("type") != HEADER_TYPE:
        raise ExecutiveInputError(f"{path}: line 1: expected a {HEADER_TYPE} record")
    rows = [r for r in records[1:] if isinstance(r, dict) and r.get("type") == ROW_TYPE]
    return records[0], rows


def is_summary(path: Path) -> bool:
    """Is ``path`` a sweep summary (a file whose first line is a sweep header)?"""
    if not path.is_file():
        return False
    with path.open(encoding="utf-8") as handle:
        first = handle.readline()
    try:
        head = json.loads(first)
    except json.JSONDecodeError:
        return False
    return isinstance(head, dict) and head.get("type") == HEADER_TYPE


def write_figure(header: dict[str, Any], rows: Sequence[dict[str, Any]], path: Path) -> None:
    """Separation rate (percent, with its Wilson 95 % interval as a bar) against the
    knob's value, one line per planner."""
    fig, ax = plt.subplots(figsize=(7.0, 4.2))
    planners = [p for p in header["planners"] if any(r["planner"] == p for r in rows)]
    spread = (max(header["values"]) - min(header["values"])) * 0.008
    for number, planner in enumerate(planners):
        mine = sorted((r for r in rows if r["planner"] == planner), key=lambda r: r["value"])
        shift = (number - (len(planners) - 1) / 2) * spread  # bars side by side, not on top
        xs = [r["value"] + shift for r in mine]
        rates = [100.0 * r["separated"] / r["episodes"] for r in mine]
        below = [rate - r["interval_percent"][0] for rate, r in zip(rates, mine, strict=True)]
        above = [r["interval_percent"][1] - rate for rate, r in zip(rates, mine, strict=True)]
        ax.errorbar(
            xs,
            rates,
            yerr=[below, above],
            marker="o",
            capsize=3,
            color=COLOURS.get(planner),
            label=f"{planner} (diagnostic)" if planner in ("greedy", "oracle") else planner,
        )
    episodes = sorted({r["episodes"] for r in rows})
    ax.set_xlabel(header["label"])
    ax.set_ylabel("separated (%)")
    ax.set_ylim(-3, 103)
    ax.set_title(
        f"{header['sweep']}: {episodes[0] if len(episodes) == 1 else episodes} episodes per "
        f"point and planner, {header['calibration_trials_per_cell']} calibration trials per cell",
        fontsize=9,
    )
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    write_figure_png(fig, path)


def markdown_table(header: dict[str, Any], rows: Sequence[dict[str, Any]]) -> str:
    """The summary as a Markdown table: a row per knob value, a column per planner
    (separated of episodes, and the interval)."""
    planners = list(header["planners"])
    lines = [
        f"| {header['label']} | " + " | ".join(planners) + " |",
        "|---|" + "---|" * len(planners),
    ]
    for index, value in enumerate(header["values"]):
        cells = []
        for planner in planners:
            found = [r for r in rows if r["point"] == index and r["planner"] == planner]
            if not found:
                cells.append("not run")
                continue
            r = found[0]
            low, high = r["interval_percent"]
            cells.append(f"{r['separated']} of {r['episodes']} ({low:.0f}–{high:.0f} %)")
        lines.append(f"| {value:g} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def base_row_name(spec: SweepSpec, planner: str) -> str:
    """The name of the base scenario's own row for ``planner`` (``laundry-3-total`` for its
    planner, ``laundry-3-total-mdp`` for the MDP, ...): whose recorded wall times stand in
    for a point's batch that has none yet."""
    return spec.base_name if planner == spec.base_planner else f"{spec.base_name}-{planner}"


def estimate_sweep(
    spec: SweepSpec,
    out: Path,
    points: Sequence[int],
    workers: int,
    probes: int,
    probe_trials: Callable[[Sequence[TrialSpec], int, int, int], Estimate],
) -> tuple[list[Estimate], list[str]]:
    """What the sweep's ``points`` still cost on ``workers``: the shared calibration of
    the kinds the knob does not shape (once, its trials probed apart), per point its
    calibration (the trials not yet in its log; their wall time probed once, at the
    first point with trials to run, by ``probe_trials``, and taken for every point: the
    plan and its piles are the same at each) and each planner's episodes not yet
    finished (wall times from the sweep's own batches of that planner, else from the
    base scenario's committed rows).  Returns the estimates and the batches no wall
    time is known for."""
    from behaviors.lab.calibration import grasp_kinds, plan_trials
    from behaviors.lab.estimate import (
        COMMITTED_WALLS,
        estimate_from,
        nearest_workers,
        read_walls,
        solve_estimate,
    )
    from planning.clothes import load_clothes_model

    model = load_clothes_model(spec.base_model)
    changed, unchanged = kinds_split(spec)
    kinds = [k for k in grasp_kinds(model.actions) if k.name in changed]
    own = [point_dir(out, i) / p / "walls.jsonl" for i in range(len(spec.values)) for p in PLANNERS]
    walls = read_walls([*own, COMMITTED_WALLS])
    estimates: list[Estimate] = []
    unknown: list[str] = []
    per_trial: Estimate | None = None
    probed_at = -1
    if unchanged and points:
        shared = plan_trials(
            [k for k in grasp_kinds(model.actions) if k.name in unchanged],
            spec.trials,
            (),
            spec.calibration_seed,
            0.0,
            buckets=model.buckets,
            world=spec.world,
        )
        done = min(_calibration_trials(out / SHARED_LOG), len(shared))
        if done < len(shared):
            probed = probe_trials(shared[done:], done, workers, probes)
            estimates.append(replace(probed, scenario="shared calibration"))
    for index in points:
        folder = point_dir(out, index)
        plan = plan_trials(
            kinds,
            spec.trials,
            (),
            spec.calibration_seed,
            0.0,
            buckets=model.buckets,
            world=spec.world,
            grasps=grasps_at(spec, spec.values[index]),
        )
        done = min(_calibration_trials(folder / "calibration.jsonl"), len(plan))
        label = f"point {index} calibration"
        if done < len(plan) and per_trial is None:
            per_trial = probe_trials(plan[done:], done, workers, probes)
            probed_at = index
            estimates.append(replace(per_trial, scenario=label))
        elif done < len(plan) and per_trial is not None:
            left, source = len(plan) - done, f"those of point {probed_at}"
            estimates.append(
                replace(per_trial, scenario=label, to_run=left, done=done, source=source)
            )
        if not (folder / "model.policy").is_file():
            estimates.append(solve_estimate(f"point {index} solve", spec.solve_timeout_s))
        for planner in spec.planners:
            finished = len(_episode_rows(folder / planner / "episodes.jsonl"))
            to_run = max(spec.episodes - finished, 0)
            label = f"point {index} {planner}"
            if to_run == 0:
                continue
            mine = [
                walls[f"{spec.name}-{i}-{planner}"]
                for i in range(len(spec.values))
                if f"{spec.name}-{i}-{planner}" in walls
            ]
            found = mine[0] if mine else walls.get(base_row_name(spec, planner))
            if found is None:
                unknown.append(f"{label} ({to_run} episodes)")
                continue
            by_workers, files = found
            measured = nearest_workers(by_workers, workers)
            estimates.append(
                estimate_from(
                    label, to_run, finished, by_workers[measured], measured, ", ".join(files)
                )
            )
    return estimates, unknown
