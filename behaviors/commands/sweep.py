"""``clothsep sweep``: a difficulty sweep, point by point, resumable (behaviors/lab/sweep.py).

At each point the sweep runs what a user would run by hand, with the same
commands: ``calibrate --world W --grasps ...`` (the point's model),
``solve`` (its policy, once), then ``experiment`` for each planner on the same
seeds; each with ``--resume``, so a killed sweep run again goes on where it
stopped.  After each batch it rewrites ``OUT/sweep.jsonl``, the summary that
``clothsep report`` draws the figure from.
"""

from __future__ import annotations

import argparse
import importlib
import json
from pathlib import Path
from typing import Any

from behaviors.errors import ExecutiveInputError
from behaviors.lab.batch import add_batch_options

#: The summary's file name in the sweep's --out.
SUMMARY_FILE = "sweep.jsonl"


def register(subparsers: argparse._SubParsersAction[Any]) -> None:
    """Add ``sweep``."""
    p = subparsers.add_parser(
        "sweep",
        help="a difficulty sweep: at each value of one grasp knob calibrate a model, solve "
        "it and run every planner's episodes (resumable); writes the summary report draws",
    )
    p.add_argument("sweep", type=Path, metavar="SWEEP", help="sweep file (YAML)")
    p.add_argument("--out", type=Path, required=True, help="folder for the points and summary")
    add_batch_options(p)
    p.add_argument("--points", metavar="I,J,...", help="only these points (0-based, in order)")
    p.add_argument(
        "--summary-only",
        action="store_true",
        help="run nothing: write the summary of the batches already in --out",
    )
    p.add_argument(
        "--estimate",
        action="store_true",
        help="print what the points still cost on --workers and run nothing (a few probe "
        "trials; episodes from recorded wall times)",
    )
    p.add_argument(
        "--probes",
        type=int,
        metavar="N",
        help="with --estimate: probe trials (default: 2 per worker)",
    )
    p.add_argument("--json", action="store_true", help="with --estimate: print it as JSON")
    p.add_argument("--quiet", action="store_true", help="no per-trial or per-episode lines")
    p.set_defaults(func=_sweep)


def _sweep(args: argparse.Namespace) -> int:
    from behaviors.lab import sweep

    spec = sweep.load_sweep(args.sweep)
    if args.workers < 1:
        raise ExecutiveInputError(f"sweep: --workers: expected >= 1, found {args.workers}")
    points = _points(args.points, len(spec.values))
    if (args.probes is not None or args.json) and not args.estimate:
        raise ExecutiveInputError("sweep: --probes, --json: expected --estimate as well")
    if args.estimate:
        return _estimate(args, spec, points)
    summary = args.out / SUMMARY_FILE
    header = sweep.summary_header(spec)
    if not args.summary_only:
        changed, unchanged = sweep.kinds_split(spec)
        if unchanged:
            _calibrate_shared(args, spec, unchanged)
        for index in points:
            _run_point(args, spec, index, summary, header, changed if unchanged else ())
    sweep.write_summary(summary, header, sweep.point_rows(spec, args.out))
    print(summary)
    return 0


def _estimate(args: argparse.Namespace, spec: Any, points: list[int]) -> int:
    from behaviors.lab import sweep
    from behaviors.lab.estimate import as_json, estimate_trials, render

    if args.cluster:
        raise ExecutiveInputError("sweep: --estimate: expected the local pool, not --cluster")
    probes = args.probes if args.probes is not None else 2 * args.workers
    if probes < 1:
        raise ExecutiveInputError(f"sweep: --probes: expected >= 1, found {probes}")
    estimates, unknown = sweep.estimate_sweep(
        spec, args.out, points, args.workers, probes, estimate_trials
    )
    if args.json:
        figures = {**as_json(estimates, args.workers), "not_estimated": unknown}
        print(json.dumps(figures, indent=2, sort_keys=True))
        return 0
    print(render(estimates, args.workers))
    if unknown:
        print(f"  not in the total (no wall times recorded): {'; '.join(unknown)}")
    return 0


def _points(text: str | None, count: int) -> list[int]:
    if not text:
        return list(range(count))
    try:
        points = [int(word) for word in text.split(",") if word.strip()]
    except ValueError:
        raise ExecutiveInputError(
            f"sweep: --points: expected point numbers 0..{count - 1}, found {text!r}"
        ) from None
    if not points or any(not 0 <= p < count for p in points):
        raise ExecutiveInputError(
            f"sweep: --points: expected point numbers 0..{count - 1}, found {text!r}"
        )
    return sorted(set(points))


def _where(args: argparse.Namespace) -> list[str]:
    """The workers (or cluster) and quietness every subcommand of the sweep runs with."""
    cluster = ["--cluster", args.cluster] if args.cluster else []
    return ["--workers", str(args.workers), *cluster, *(["--quiet"] if args.quiet else [])]


def _calibrate_shared(args: argparse.Namespace, spec: Any, kinds: tuple[str, ...]) -> None:
    """Calibrate, once for every point, the grasp kinds the knob does not shape (at the
    world's own settings: those kinds do not read the knob)."""
    from behaviors.lab import sweep

    args.out.mkdir(parents=True, exist_ok=True)
    print(f"sweep {spec.name}: the kinds the knob leaves alone, once: {', '.join(kinds)}")
    _command(
        "behaviors.commands.calibrate",
        [
            "calibrate",
            *("--world", spec.world, "--kinds", *kinds),
            *("--trials", str(spec.trials), "--seed", str(spec.calibration_seed)),
            *("--base", str(spec.base_model), "--log", str(args.out / sweep.SHARED_LOG)),
            *("--out", str(args.out / "shared-model.yaml")),  # never written: kinds lack
            "--resume",
            *_where(args),
        ],
    )


def _run_point(
    args: argparse.Namespace,
    spec: Any,
    index: int,
    summary: Path,
    header: dict[str, Any],
    kinds: tuple[str, ...] = (),
) -> None:
    """Calibrate the point's model (only ``kinds``, adding the shared log, if given),
    solve its policy once, run each planner's batch."""
    from behaviors.lab import sweep

    folder = sweep.point_dir(args.out, index)
    folder.mkdir(parents=True, exist_ok=True)
    value = spec.values[index]
    print(f"sweep {spec.name}: point {index}, {', '.join(spec.knob)} = {value:g}", flush=True)
    where = _where(args)
    shared = ["--kinds", *kinds, "--add", str(args.out / sweep.SHARED_LOG)] if kinds else []
    grasps = ",".join(
        f"{k}={str(v).lower() if isinstance(v, bool) else repr(v)}"
        for k, v in sorted(sweep.grasps_at(spec, value).items())
    )
    model, policy = folder / "model.yaml", folder / "model.policy"
    _command(
        "behaviors.commands.calibrate",
        [
            "calibrate",
            *("--world", spec.world, "--grasps", grasps),
            *("--trials", str(spec.trials), "--seed", str(spec.calibration_seed)),
            *("--base", str(spec.base_model)),
            *("--log", str(folder / "calibration.jsonl"), "--out", str(model)),
            *shared,
            "--resume",
            *where,
        ],
    )
    if not model.is_file():
        raise ExecutiveInputError(
            f"sweep: point {index}: calibrate wrote no model {model} (its last line says why)"
        )
    if not policy.is_file():
        _command(
            "planning.solver_cli",
            ["solve", str(model), "--timeout", str(spec.solve_timeout_s), "-o", str(policy)],
        )
    scenarios = sweep.write_point_scenarios(spec, args.out, index)
    for planner, scenario in scenarios.items():
        _command(
            "behaviors.commands.experiment",
            [
                "experiment",
                str(scenario),
                *("--episodes", str(spec.episodes), "--first-seed", str(spec.first_seed)),
                *("--out", str(folder / planner)),
                "--resume",
                *where,
            ],
        )
        sweep.write_summary(summary, header, sweep.point_rows(spec, args.out))


def _command(module: str, argv: list[str]) -> None:
    """Run one ``clothsep`` subcommand (registered by ``module``) in this process."""
    parser = argparse.ArgumentParser(prog="clothsep")
    importlib.import_module(module).register(parser.add_subparsers(dest="command"))
    args = parser.parse_args(argv)
    status = args.func(args)
    if status != 0:
        raise ExecutiveInputError(f"sweep: {argv[0]} ended with status {status}: {' '.join(argv)}")
