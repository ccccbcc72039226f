"""``clothsep improve``: experiment → learn → solve → experiment, resumable, one row per round.

The loop is :mod:`behaviors.lab.improve`; here it gets the real parts: the
experiment command's batch (``--resume`` semantics: complete logs in a
round's folder are kept) and the point-based solver with ``--solve-timeout``.
"""

from __future__ import annotations

import argparse
import os
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from behaviors.lab.batch import add_batch_options


def register(subparsers: argparse._SubParsersAction[Any]) -> None:
    """Add ``improve``."""
    p = subparsers.add_parser(
        "improve",
        help="rounds of experiment -> learn -> solve -> experiment (resumable), "
        "printing each round's Table III row",
    )
    p.add_argument("scenario", type=Path, metavar="SCENARIO", help="scenario YAML file")
    p.add_argument("--rounds", type=int, default=3, help="learning rounds after round 0")
    p.add_argument("--episodes", type=int, default=20, help="episodes per round")
    p.add_argument("--first-seed", type=int, default=1, help="round r runs seeds first+r*M ...")
    p.add_argument(
        "--solve-timeout", type=float, default=120.0, help="seconds per solve (default 120)"
    )
    p.add_argument(
        "--prior-weight",
        type=int,
        metavar="N",
        help="a base model in percent or probabilities: each row counts as N trials",
    )
    add_batch_options(p)
    p.add_argument("--out", type=Path, required=True, help="folder for the rounds")
    p.add_argument("--quiet", action="store_true", help="no per-episode lines, no progress")
    p.add_argument(
        "--estimate",
        action="store_true",
        help="run nothing: print the rounds' expected wall time on --workers (episodes not "
        "yet in --out, from recorded wall times or a few probe episodes, and the solves)",
    )
    p.add_argument(
        "--probes",
        type=int,
        help="with --estimate: probe episodes when no wall time is recorded (default: "
        "one per worker)",
    )
    p.add_argument("--json", action="store_true", help="with --estimate: print it as JSON")
    p.set_defaults(func=_improve)


def _experiment(args: argparse.Namespace) -> Any:
    """The real round: the experiment command's batch on the round's folder, resumed."""

    def run(scenario: Path, seeds: Sequence[int], folder: Path) -> list[dict[str, Any]]:
        from behaviors.episodes.scenario import load_scenario
        from behaviors.lab.episode_batch import episode_line, run_episode_batch
        from behaviors.lab.experiments import EpisodeJob

        name = load_scenario(scenario).name
        jobs = [
            EpisodeJob(str(scenario), s, str(folder / f"{name}-seed{s}.jsonl"), os.getcwd())
            for s in seeds
        ]
        return run_episode_batch(
            jobs,
            folder,
            resume=True,
            workers=args.workers,
            cluster=args.cluster,
            quiet=args.quiet,
            on_row=None
            if args.quiet
            else lambda row, wall: print(episode_line(row, wall), flush=True),
        ).rows

    return run


def _solve(timeout: float) -> Any:
    def run(model_path: Path, policy_path: Path) -> None:
        from behaviors.lab.improve_solve import solve_policy

        solve_policy(model_path, policy_path, timeout)

    return run


def _estimate(args: argparse.Namespace) -> int:
    from behaviors.errors import ExecutiveInputError
    from behaviors.lab.estimate import printed, probe_episodes
    from behaviors.lab.improve_estimate import estimate_improve

    if args.cluster:
        raise ExecutiveInputError(
            "improve: --estimate: expected the local pool, not --cluster (the estimate is "
            "for this machine's workers)"
        )
    if args.probes is not None and args.probes < 1:
        raise ExecutiveInputError(f"improve: --probes: expected >= 1, found {args.probes}")
    estimates = estimate_improve(
        args.scenario,
        rounds=args.rounds,
        episodes=args.episodes,
        first_seed=args.first_seed,
        out=args.out,
        workers=args.workers,
        probes=args.probes if args.probes is not None else args.workers,
        solve_timeout_s=args.solve_timeout,
        probe=probe_episodes,
    )
    print(printed(estimates, args.workers, args.json))
    return 0


def _improve(args: argparse.Namespace) -> int:
    from behaviors.errors import ExecutiveInputError
    from behaviors.lab.experiments import render_table, table_iii
    from behaviors.lab.folder_lock import hold_folder
    from behaviors.lab.improve import Round, improve

    if args.workers < 1:
        raise ExecutiveInputError(f"improve: --workers: expected >= 1, found {args.workers}")
    if args.prior_weight is not None and args.prior_weight < 1:
        raise ExecutiveInputError(
            f"improve: --prior-weight: expected >= 1, found {args.prior_weight}"
        )
    if not args.solve_timeout > 0:
        raise ExecutiveInputError(
            f"improve: --solve-timeout: expected a positive number, found {args.solve_timeout}"
        )

    if (args.probes is not None or args.json) and not args.estimate:
        raise ExecutiveInputError("improve: --probes, --json: expected --estimate as well")
    if args.estimate:
        return _estimate(args)

    def on_round(r: Round) -> None:
        if r.learned is not None:
            t = r.learned.total
            kept = "solved" if r.solved else "policy kept (model unchanged)"
            print(
                f"round {r.index}: learned {t.grasp_samples} grasp and {t.observation_samples} "
                f"observation samples from {len(r.learned.logs)} logs; {kept}",
                flush=True,
            )

    with hold_folder(args.out):
        rounds = improve(
            args.scenario,
            rounds=args.rounds,
            episodes=args.episodes,
            out=args.out,
            first_seed=args.first_seed,
            experiment=_experiment(args),
            solve=_solve(args.solve_timeout),
            on_round=on_round,
            prior_weight=args.prior_weight,
        )
    print("rounds:")
    print(render_table(table_iii([row for r in rounds for row in r.rows])))
    return 0
