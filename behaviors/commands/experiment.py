"""``clothsep experiment``: episode batches over scenarios × seeds, and Table III from them."""

from __future__ import annotations

import argparse
import os
import statistics
from pathlib import Path
from typing import TYPE_CHECKING, Any

from behaviors.errors import ExecutiveInputError
from behaviors.lab.batch import add_batch_options

if TYPE_CHECKING:
    from behaviors.lab.experiments import EpisodeJob


def register(subparsers: argparse._SubParsersAction[Any]) -> None:
    """Add ``experiment``."""
    p = subparsers.add_parser(
        "experiment",
        help="run episode batches (scenarios x seeds, one process each) and print Table III",
    )
    p.add_argument("scenarios", nargs="+", metavar="SCENARIO", help="scenario YAML files")
    p.add_argument("--episodes", type=int, default=5, help="episodes per scenario")
    p.add_argument("--first-seed", type=int, default=1, help="seeds first-seed, first-seed+1, ...")
    add_batch_options(p)
    p.add_argument(
        "--out", type=Path, default=Path("runs") / "experiment", help="folder for the logs"
    )
    p.add_argument(
        "--resume",
        action="store_true",
        help="keep the episodes whose complete log is already in --out; run the others",
    )
    p.add_argument(
        "--estimate",
        action="store_true",
        help="print the batch's expected wall time on --workers and run nothing (from "
        "recorded walls.jsonl files, else a few probe episodes)",
    )
    p.add_argument(
        "--walls",
        type=Path,
        action="append",
        default=[],
        metavar="PATH",
        help="with --estimate: more walls.jsonl files or folders of them (besides --out's "
        "and results/walls/)",
    )
    p.add_argument(
        "--probes",
        type=int,
        metavar="N",
        help="with --estimate: episodes to probe a scenario with no recorded wall times "
        "(default: --workers)",
    )
    p.add_argument("--json", action="store_true", help="print the table as JSON")
    p.add_argument("--quiet", action="store_true", help="no per-episode lines, no progress")
    p.set_defaults(func=_experiment)


def _experiment(args: argparse.Namespace) -> int:
    from behaviors.episodes.scenario import load_scenario
    from behaviors.lab.experiments import EpisodeJob
    from behaviors.lab.folder_lock import hold_folder

    if args.episodes < 1:
        raise ExecutiveInputError(f"experiment: --episodes: expected >= 1, found {args.episodes}")
    if args.workers < 1:
        raise ExecutiveInputError(f"experiment: --workers: expected >= 1, found {args.workers}")
    if (args.walls or args.probes is not None) and not args.estimate:
        raise ExecutiveInputError("experiment: --walls, --probes: expected --estimate as well")
    if args.estimate and args.cluster:
        raise ExecutiveInputError(
            "experiment: --estimate: expected the local pool, not --cluster (the estimate "
            "is for this machine's workers)"
        )
    if args.probes is not None and args.probes < 1:
        raise ExecutiveInputError(f"experiment: --probes: expected >= 1, found {args.probes}")
    names = [load_scenario(path).name for path in args.scenarios]  # bad files fail here, first
    jobs = [
        EpisodeJob(str(path), seed, str(args.out / f"{name}-seed{seed}.jsonl"), os.getcwd())
        for path, name in zip(args.scenarios, names, strict=True)
        for seed in range(args.first_seed, args.first_seed + args.episodes)
    ]
    if args.estimate:
        return _estimate(args, jobs, names)
    with hold_folder(args.out):
        return _run_jobs(args, jobs)


def _estimate(args: argparse.Namespace, jobs: list[EpisodeJob], names: list[str]) -> int:
    from behaviors.lab.episode_batch import WALLS_FILE
    from behaviors.lab.estimate import (
        COMMITTED_WALLS,
        estimate_scenario,
        printed,
        probe_episodes,
        read_walls,
    )
    from behaviors.lab.resume import finished_row

    walls = read_walls([args.out / WALLS_FILE, COMMITTED_WALLS, *args.walls])
    probes = args.probes if args.probes is not None else args.workers
    estimates = []
    for path, name in zip(args.scenarios, names, strict=True):
        own = [job for job in jobs if job.scenario == str(path)]
        done = [job for job in own if args.resume and finished_row(job) is not None]
        to_run = [job.seed for job in own if job not in done]
        estimates.append(
            estimate_scenario(
                name, str(path), to_run, len(done), walls, args.workers, probes, probe_episodes
            )
        )
    print(printed(estimates, args.workers, args.json))
    return 0


def _run_jobs(args: argparse.Namespace, jobs: list[EpisodeJob]) -> int:
    from behaviors.lab.episode_batch import episode_line, real_time_factors, run_episode_batch
    from behaviors.lab.experiments import render_table, table_iii, table_json

    def print_row(row: dict[str, Any], wall_s: float) -> None:
        if not (args.json or args.quiet):
            print(episode_line(row, wall_s), flush=True)

    result = run_episode_batch(
        jobs,
        args.out,
        resume=args.resume,
        workers=args.workers,
        cluster=args.cluster,
        quiet=args.quiet or args.json,
        on_row=print_row,
    )
    table = table_iii(result.rows)
    factors = real_time_factors(result.rows, result.walls_s)
    if args.json:
        print(table_json(table, result.walls_s, factors))
        return 0
    print(render_table(table))
    for name, walls in result.walls_s.items():
        factor = f", real-time factor {factors[name]:.2f}" if name in factors else ""
        print(
            f"{name}: wall time per episode: median {statistics.median(walls):.1f} s over "
            f"{len(walls)}{factor} (walls.jsonl; workers side by side)"
        )
    print(f"episode logs and episodes.jsonl in {args.out}")
    return 0
