"""``clothsep improve ... --estimate``: what the rounds still cost on this machine.

Per round, the episodes not yet finished in its folder (``round-R/``), at the wall
time per episode of that round's own batch if it has one, else of the scenario as
given (its committed rows in ``results/walls/``, or round 0's folder), else of a
few probe episodes of the scenario as given, run now; a round's learned model is
not known before its round, so its episodes are taken to cost what round 0's do.
Per round after the first whose policy is not in its folder yet, one solve of
``--solve-timeout`` seconds (one process, whatever the workers).
"""

from __future__ import annotations

import os
from dataclasses import replace
from pathlib import Path

from behaviors.episodes.scenario import load_scenario
from behaviors.lab.episode_batch import WALLS_FILE
from behaviors.lab.estimate import (
    COMMITTED_WALLS,
    Estimate,
    Probe,
    estimate_from,
    estimate_scenario,
    nearest_workers,
    read_walls,
    solve_estimate,
)
from behaviors.lab.experiments import EpisodeJob
from behaviors.lab.improve import round_dir, round_seeds
from behaviors.lab.resume import finished_row


def _finished(scenario: Path, name: str, seeds: list[int], folder: Path) -> int:
    """Episodes of ``seeds`` whose complete log is in ``folder`` (0 before the round's
    scenario file is written)."""
    if not scenario.is_file():
        return 0
    jobs = [
        EpisodeJob(str(scenario), s, str(folder / f"{name}-seed{s}.jsonl"), os.getcwd())
        for s in seeds
    ]
    return sum(1 for job in jobs if finished_row(job) is not None)


def estimate_improve(
    scenario: Path,
    *,
    rounds: int,
    episodes: int,
    first_seed: int,
    out: Path,
    workers: int,
    probes: int,
    solve_timeout_s: float,
    probe: Probe,
) -> list[Estimate]:
    """The estimates of rounds ``0 .. rounds`` of ``improve`` on ``out`` (see the module)."""
    name = load_scenario(scenario).name
    folders = [round_dir(out, r) for r in range(rounds + 1)]
    walls = read_walls([*(f / WALLS_FILE for f in folders), COMMITTED_WALLS])
    first: Estimate | None = None
    estimates: list[Estimate] = []
    for index, folder in enumerate(folders):
        own_name = name if index == 0 else f"{name}-round{index}"
        path = scenario if index == 0 else folder / "scenario.yaml"
        seeds = round_seeds(first_seed, episodes, index)
        done = _finished(path, own_name, seeds, folder)
        to_run = seeds[done:]
        label = f"round {index}"
        if index > 0 and not (folder / "model.policy").is_file():
            estimates.append(solve_estimate(f"round {index} solve", solve_timeout_s))
        if not to_run:
            estimates.append(Estimate(label, 0, done, 0.0, 0.0, 0, workers, "nothing to run"))
            continue
        if own_name in walls:
            by_workers, files = walls[own_name]
            measured = nearest_workers(by_workers, workers)
            seconds = by_workers[measured]
            estimates.append(
                estimate_from(label, len(to_run), done, seconds, measured, ", ".join(files))
            )
            continue
        if first is None:
            first = estimate_scenario(
                name, str(scenario), to_run, done, walls, workers, probes, probe
            )
        source = first.source if index == 0 else f"as round 0's: {first.source}"
        estimates.append(
            replace(first, scenario=label, to_run=len(to_run), done=done, source=source)
        )
    return estimates
