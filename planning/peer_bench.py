"""The solver against C++ SARSOP (``clothsep bench solver --peer POMDPSOL``).

Both tools solve the same ``.pomdp`` file with the same time limit — CPU
seconds, as ``pomdpsol --timeout`` counts them — and the same target
precision, one after the other in the same run, each in a child process of
its own (:mod:`planning.child_run`: wall time, peak resident
memory measured alike).  ``pomdpsol`` is built by the user from SARSOP's
sources (``docs/planning.md``); the project neither ships nor links it.

For each model and each budget ``T`` (default :data:`DEFAULT_BUDGETS`):

- ``pomdpsol FILE --timeout T --precision P -o OUT``: the bounds at b0 of the
  last row it prints (:mod:`planning.pomdpsol_output`); its limit is CPU
  time (``std::clock``) and counts its initialisation (its own bounds), not
  the file's parsing;
- ``python -m planning.solve_child FILE T P``: the project's solver, its
  set-up (blind and fast informed bounds) counted inside ``T`` the same way,
  in CPU time (:mod:`planning.solve_child`).

Each figure is the median over ``repeats`` runs; ``ratio`` is our gap over
SARSOP's (below 1: ours is ahead).  The models, by name (``--only``): the
four SARSOP examples (``models/benchmarks/``, else ``$CLOTHSEP_POMDP_DIR``),
the paper's model, the K = 8 learned model and it widened to K = 10
(:mod:`planning.widen`); any other ``--only`` entry is read as a model file.
Statistics files are exported to ``.pomdp`` (:mod:`planning.cassandra`) in a
temporary directory and both tools read that export.
"""

from __future__ import annotations

import json
import math
import os
import shutil
import statistics
import sys
import tempfile
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from planning.cassandra import write_pomdp
from planning.child_run import ChildRun, run_child
from planning.clothes import build_clothes_model
from planning.errors import PlanningInputError
from planning.loading import load_model
from planning.model import POMDP
from planning.pomdpsol_output import parse_pomdpsol_output
from planning.statistics import parse_statistics
from planning.widen import widen_statistics

_ROOT = Path(__file__).resolve().parent.parent
#: Default budgets, seconds.
DEFAULT_BUDGETS = (10.0, 60.0)
#: Target precision of both tools (``pomdpsol``'s default).
PRECISION = 1e-3
#: The K = 8 model, and the K = 10 model widened from it.
K8_MODEL = "models/twin-k8-learned.yaml"
#: SARSOP's example files, by name.
EXAMPLES = {
    "tiger": "Tiger.pomdp",
    "hallway": "Hallway.pomdp",
    "hallway2": "Hallway2.pomdp",
    "tagavoid": "TagAvoid.pomdp",
}
#: Every model the bench knows by name, in its order.
MODELS = (*EXAMPLES, "paper", "k8", "k10")


@dataclass(frozen=True)
class BenchModel:
    """A model the two tools solve.

    Attributes:
        name: its short name (``--only``).
        label: what the table calls it (a file name, no machine path).
        path: the ``.pomdp`` file ``pomdpsol`` reads.
        source: the file our solver reads: ``path``, or the statistics file
            ``path`` was exported from (the same model, bit for bit: the
            export's import has the same digest; its parsing is not timed).
        states: number of states.
    """

    name: str
    label: str
    path: Path
    source: Path
    states: int


def check_peer(peer: str) -> str:
    """The peer's executable path, or one clear error.

    Raises:
        PlanningInputError: ``peer`` is neither an executable file nor a program on PATH.
    """
    found = shutil.which(peer) if os.sep not in peer else None
    path = found or peer
    if not (os.path.isfile(path) and os.access(path, os.X_OK)):
        raise PlanningInputError(
            f"bench solver: --peer: {peer}: not an executable file (expected C++ SARSOP's "
            "pomdpsol, built from its sources: docs/planning.md)"
        )
    return os.path.abspath(path)


def _example(file_name: str) -> Path | None:
    folders = [_ROOT / "models" / "benchmarks"]
    if os.environ.get("CLOTHSEP_POMDP_DIR"):
        folders.append(Path(os.environ["CLOTHSEP_POMDP_DIR"]))
    for folder in folders:
        if (folder / file_name).is_file():
            return folder / file_name
    return None


def _export(model: POMDP, label: str, workdir: Path) -> Path:
    path = workdir / (label.replace("/", "_").replace(" ", "_") + ".pomdp")
    write_pomdp(model, path)
    return path


def _states(path: Path) -> int:
    return len(load_model(path).states)


def resolve_models(names: Sequence[str], workdir: Path) -> tuple[list[BenchModel], list[str]]:
    """The models to solve, and a note for each named one not found.

    Statistics files and the widened K = 10 model are exported into ``workdir``.

    Raises:
        PlanningInputError: an entry that is neither a known name nor a file.
    """
    found: list[BenchModel] = []
    skipped: list[str] = []
    for name in names:
        if name in EXAMPLES:
            path = _example(EXAMPLES[name])
            if path is None:
                skipped.append(
                    f"{name}: {EXAMPLES[name]} in neither models/benchmarks nor $CLOTHSEP_POMDP_DIR"
                )
                continue
            found.append(BenchModel(name, EXAMPLES[name], path, path, _states(path)))
            continue
        if name == "k10":
            data = widen_statistics(_ROOT / K8_MODEL, 10)
            model = build_clothes_model(parse_statistics(data, f"{K8_MODEL} widened")).pomdp
            label = f"{K8_MODEL} widened to K = 10"
            path = workdir / "k10.yaml"
            path.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
        else:
            file = {"paper": _ROOT / "models" / "paper.yaml", "k8": _ROOT / K8_MODEL}.get(name)
            path = file or Path(name)
            if not path.is_file():
                raise PlanningInputError(
                    f"bench solver: --only: {name}: expected one of {', '.join(MODELS)} "
                    "or a model file"
                )
            label = f"models/{path.name}" if file is not None else path.name
            if path.suffix == ".pomdp":
                found.append(BenchModel(name, label, path, path, _states(path)))
                continue
            model = load_model(path)
        exported = _export(model, name, workdir)
        found.append(BenchModel(name, label, exported, path, len(model.states)))
    return found, skipped


def _failure(run: ChildRun) -> dict[str, Any]:
    """A run that did not end well: what happened, its wall time and peak memory."""
    tail = (run.stderr.strip().splitlines() or run.stdout.strip().splitlines() or [""])[-1]
    how = f"killed after {run.seconds:.0f} s" if run.killed else f"exit status {run.returncode}"
    return {
        "failed": f"{how}: {tail}" if tail else how,
        "wall_s": run.seconds,
        "peak_mb": run.peak_mb,
    }


def kill_after(budget: float) -> float:
    """Wall seconds after which a run of ``budget`` CPU seconds is killed (counted as failed).

    Generous: on a busy machine a CPU second can take many wall seconds.
    """
    return 20 * budget + 900


def run_ours(model: BenchModel, budget: float) -> dict[str, Any]:
    """Our solver on ``model`` within ``budget`` seconds, in a child process.

    A run that fails or outlives :func:`kill_after` gives ``failed`` (what happened).
    """
    argv = [sys.executable, "-m", "planning.solve_child", str(model.source), repr(budget)]
    run = run_child([*argv, repr(PRECISION)], kill_after(budget), cwd=str(_ROOT))
    if run.returncode != 0 or run.killed:
        return _failure(run)
    figures: dict[str, Any] = json.loads(run.stdout.strip().splitlines()[-1])
    return {**figures, "wall_s": run.seconds, "peak_mb": run.peak_mb}


def run_peer(peer: str, model: BenchModel, budget: float, workdir: Path) -> dict[str, Any]:
    """``pomdpsol`` on ``model`` within ``budget`` seconds; its last row's bounds.

    A run that fails, prints no table or outlives :func:`kill_after` gives ``failed``.
    """
    argv = [peer, str(model.path), "--timeout", repr(budget), "--precision", repr(PRECISION)]
    out = workdir / f"{model.name}-{budget:g}.policy"
    run = run_child([*argv, "-o", str(out)], kill_after(budget), cwd=str(workdir))
    if run.returncode != 0 or run.killed:
        return _failure(run)
    try:
        report = parse_pomdpsol_output(run.stdout, f"pomdpsol on {model.label}")
    except PlanningInputError as error:
        return {"failed": str(error), "wall_s": run.seconds, "peak_mb": run.peak_mb}
    final = report.final
    return {
        "lower": final.lower,
        "upper": final.upper,
        "gap": final.gap,
        "init_s": report.init_seconds,
        "search_s": final.seconds,
        "trials": final.trials,
        "backups": final.backups,
        "vectors": final.alphas,
        "stopped": report.reason,
        "wall_s": run.seconds,
        "peak_mb": run.peak_mb,
    }


def _median(runs: list[dict[str, Any]]) -> dict[str, Any]:
    """Medians over the runs that did not fail (None where none did); every run kept."""
    good = [r for r in runs if "failed" not in r]
    keys = [k for k, v in (good or [{}])[0].items() if isinstance(v, int | float)]
    medians: dict[str, Any] = {k: float(statistics.median(r[k] for r in good)) for k in keys}
    if not good:
        medians = dict.fromkeys(("lower", "upper", "gap", "peak_mb"))
    peaks = [r["peak_mb"] for r in runs if not math.isnan(r["peak_mb"])]
    medians["peak_mb_max"] = max(peaks) if peaks else None
    medians["failed"] = len(runs) - len(good)
    medians["runs"] = runs
    return medians


def _ratio(ours: float | None, peer: float | None) -> float | None:
    if ours is None or peer is None:
        return None
    if peer > 0:
        return ours / peer
    return 1.0 if ours <= 0 else math.inf


def _shown(run: dict[str, Any]) -> str:
    if "failed" in run:
        return f"failed ({run['failed']})"
    bounds = f"lower {run['lower']:.5g} upper {run['upper']:.5g} gap {run['gap']:.4g}"
    return f"{bounds}, {run['peak_mb']:.0f} MB"


def run(
    peer: str,
    repeats: int,
    only: Sequence[str] | None = None,
    budgets: Sequence[float] = DEFAULT_BUDGETS,
    say: Callable[[str], None] | None = None,
) -> dict[str, Any]:
    """Both tools on every model and budget, ``repeats`` times; the module docstring's figures.

    Args:
        peer: the ``pomdpsol`` executable.
        repeats: runs per tool, model and budget (medians taken).
        only: model names or files (default :data:`MODELS`).
        budgets: seconds.
        say: progress lines (default: stderr).

    Raises:
        PlanningInputError: ``peer`` not an executable, an unknown model.
    """
    say = say or (lambda line: print(line, file=sys.stderr, flush=True))
    executable = check_peer(peer)
    with tempfile.TemporaryDirectory(prefix="clothsep-peer-") as tmp:
        workdir = Path(tmp)
        models, skipped = resolve_models(list(only) if only else list(MODELS), workdir)
        for note in skipped:
            say(f"bench solver: skipped {note}")
        raw: dict[tuple[str, float], dict[str, list[dict[str, Any]]]] = {}
        loads: dict[str, list[float]] = {}
        for repeat in range(repeats):
            for model in models:
                loads.setdefault(model.name, []).append(os.getloadavg()[0])
                for budget in budgets:
                    cell = raw.setdefault((model.name, budget), {"ours": [], "peer": []})
                    ours = run_ours(model, budget)
                    theirs = run_peer(executable, model, budget, workdir)
                    cell["ours"].append(ours)
                    cell["peer"].append(theirs)
                    say(
                        f"bench solver: run {repeat + 1}/{repeats} {model.label} {budget:g} s: "
                        f"ours {_shown(ours)}; pomdpsol {_shown(theirs)}"
                    )
    rows = []
    for model in models:
        for budget in budgets:
            cell = raw[(model.name, budget)]
            ours, theirs = _median(cell["ours"]), _median(cell["peer"])
            ratio = _ratio(ours["gap"], theirs["gap"])
            rows.append(
                {
                    "model": model.label,
                    "name": model.name,
                    "states": model.states,
                    "budget_s": budget,
                    "load_1min": statistics.median(loads[model.name]),
                    "ours": ours,
                    "pomdpsol": theirs,
                    "gap_ratio": ratio,
                    "ours_ahead": None if ratio is None else ratio <= 1,
                }
            )
    return {
        "peer": Path(executable).name,
        "repeats": repeats,
        "precision": PRECISION,
        "budgets_s": list(budgets),
        "rows": rows,
        "skipped": skipped,
    }


def _cells(tool: dict[str, Any], first: int) -> str:
    if tool["gap"] is None:
        return f"{'failed':>{first}} {'':>9} {'':>8} {'':>6}"
    return (
        f"{tool['lower']:>{first}.4f} {tool['upper']:>9.4f} {tool['gap']:>8.4f} "
        f"{tool['peak_mb']:>6.0f}"
    )


def render_text(figures: dict[str, Any]) -> str:
    """The figures of :func:`run` as a table, one line per model and budget."""
    head = (
        f"{'model':<44} {'T s':>4} {'load':>5} | {'ours lower':>10} {'upper':>9} {'gap':>8} "
        f"{'MB':>6} | {'SARSOP lower':>12} {'upper':>9} {'gap':>8} {'MB':>6} | {'ratio':>6}"
    )
    lines = [head, "-" * len(head)]
    for row in figures["rows"]:
        o, p = row["ours"], row["pomdpsol"]
        ratio = "-" if row["gap_ratio"] is None else f"{row['gap_ratio']:.3g}"
        lines.append(
            f"{row['model']:<44} {row['budget_s']:>4g} {row['load_1min']:>5.1f} | "
            f"{_cells(o, 10)} | {_cells(p, 12)} | {ratio:>6}"
        )
        for tool, runs in (("ours", o), ("pomdpsol", p)):
            if runs["failed"]:
                lines.append(f"    {tool}: {runs['failed']} of {len(runs['runs'])} runs failed")
    lines.append(
        f"medians of {figures['repeats']} runs per tool; precision {figures['precision']:g}; "
        "ratio = our gap / SARSOP's (below 1: ours ahead); MB = peak resident memory"
    )
    lines += [f"skipped {note}" for note in figures["skipped"]]
    return "\n".join(lines)
