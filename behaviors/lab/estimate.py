"""What a batch will cost before it runs: its expected wall time on this machine.

``clothsep experiment ... --estimate`` prints, per scenario, the episodes still
to run (with ``--resume``, those whose complete log is in ``--out`` are not),
the wall seconds one of its episodes takes, and the batch's expected wall time
on its workers: the mean wall time per episode × episodes to run ÷ workers.

The wall times come from the ``walls.jsonl`` files earlier batches of the same
scenario wrote (``--out``'s own, the committed ones under ``results/walls/``,
any given with ``--walls``), those measured with the same number of workers
side by side first (else the nearest count: contention changes an episode's
wall time, so the estimate says which it used).  A scenario with none is
probed: a few of its episodes run in a scratch folder, are timed and thrown
away.  Nothing is written to ``--out``.
"""

from __future__ import annotations

import dataclasses
import json
import statistics
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from behaviors.lab.calibration import TrialSpec

#: The committed wall-time files (``results/walls/*.jsonl``) of this checkout.
COMMITTED_WALLS = Path(__file__).resolve().parents[2] / "results" / "walls"

#: Wall seconds per episode, per worker count they were measured at.
WallsByWorkers = dict[int, list[float]]


@dataclass(frozen=True)
class Estimate:
    """One scenario's share of a batch.

    Attributes:
        scenario: the scenario's name.
        to_run: episodes the batch would run.
        done: episodes already finished in ``--out`` (resumed, not run again).
        mean_s, median_s: wall seconds per episode over the samples.
        samples: episodes the wall times come from.
        measured_workers: workers side by side when they were measured.
        source: where they come from (file names, or the probes).
        unit: what is run (``episodes``; ``trials`` for a calibration; ``solves``).
        parallel: the workers share the runs (``False``: one process runs them all,
            as a solve does).
    """

    scenario: str
    to_run: int
    done: int
    mean_s: float
    median_s: float
    samples: int
    measured_workers: int
    source: str
    unit: str = "episodes"
    parallel: bool = True

    def seconds(self, workers: int) -> float:
        """Expected wall seconds of the runs still to do on ``workers`` side by side."""
        return self.mean_s * self.to_run / (max(workers, 1) if self.parallel else 1)


def read_walls(paths: Iterable[Path]) -> dict[str, tuple[WallsByWorkers, list[str]]]:
    """Per scenario name, its wall seconds per worker count and the files holding them.

    ``paths`` are ``walls.jsonl`` files or folders of them (``*.jsonl``); a missing
    path is skipped.  Within a file the latest line of each (scenario, seed,
    workers) counts (a resumed batch appends); unreadable lines are skipped.
    """
    from behaviors.lab.episode_batch import wall_records

    walls: dict[str, tuple[WallsByWorkers, list[str]]] = {}
    for path in _files(paths):
        latest = {(name, seed, n): wall_s for name, seed, n, wall_s in wall_records(path)}
        for (name, _, workers), seconds in latest.items():
            by_workers, files = walls.setdefault(name, ({}, []))
            by_workers.setdefault(workers, []).append(seconds)
            if path.name not in files:
                files.append(path.name)
    return walls


def _files(paths: Iterable[Path]) -> list[Path]:
    files: list[Path] = []
    for path in paths:
        if path.is_dir():
            files.extend(sorted(path.glob("*.jsonl")))
        elif path.is_file():
            files.append(path)
    return files


def nearest_workers(by_workers: WallsByWorkers, workers: int) -> int:
    """The worker count of ``by_workers`` closest to ``workers`` (the fewer on a tie)."""
    return min(by_workers, key=lambda w: (abs(w - workers), w))


def estimate_from(
    scenario: str,
    to_run: int,
    done: int,
    seconds: Sequence[float],
    workers: int,
    source: str,
    unit: str = "episodes",
) -> Estimate:
    """An :class:`Estimate` of ``unit`` from wall ``seconds`` measured at ``workers``
    side by side."""
    return Estimate(
        scenario=scenario,
        to_run=to_run,
        done=done,
        mean_s=statistics.fmean(seconds),
        median_s=statistics.median(seconds),
        samples=len(seconds),
        measured_workers=workers,
        source=source,
        unit=unit,
    )


#: Runs a scenario's probe episodes (scenario file, seeds, workers) and returns
#: their wall seconds.
Probe = Callable[[str, Sequence[int], int], list[float]]


def estimate_scenario(
    scenario: str,
    path: str,
    seeds_to_run: Sequence[int],
    done: int,
    walls: dict[str, tuple[WallsByWorkers, list[str]]],
    workers: int,
    probes: int,
    probe: Probe,
) -> Estimate:
    """One scenario's estimate: from ``walls`` if they hold it, else from ``probes``
    episodes (the first seeds to run) that ``probe`` runs on ``workers``."""
    if scenario in walls:
        by_workers, files = walls[scenario]
        measured = nearest_workers(by_workers, workers)
        source = ", ".join(files)
        return estimate_from(
            scenario, len(seeds_to_run), done, by_workers[measured], measured, source
        )
    if not seeds_to_run:
        return Estimate(scenario, 0, done, 0.0, 0.0, 0, workers, "nothing to run")
    count = min(probes, len(seeds_to_run))
    seconds = probe(path, list(seeds_to_run[:count]), workers)
    source = f"{count} probe episode{'s' if count != 1 else ''} just now"
    return estimate_from(scenario, len(seeds_to_run), done, seconds, workers, source)


def solve_estimate(label: str, timeout_s: float) -> Estimate:
    """A solve still to run: ``timeout_s`` seconds (its budget) in one process."""
    return Estimate(
        label,
        to_run=1,
        done=0,
        mean_s=timeout_s,
        median_s=timeout_s,
        samples=1,
        measured_workers=1,
        source="its time budget",
        unit="solves",
        parallel=False,
    )


def duration(seconds: float) -> str:
    """``seconds`` for a reader: ``45 s``, ``12 min``, ``3.4 h``."""
    if seconds < 90:
        return f"{seconds:.0f} s"
    if seconds < 90 * 60:
        return f"{seconds / 60:.0f} min"
    return f"{seconds / 3600:.1f} h"


def render(estimates: Sequence[Estimate], workers: int) -> str:
    """The estimate as the command prints it: a line per scenario and the total."""
    lines = [f"estimate on this machine, {workers} worker{'s' if workers != 1 else ''}:"]
    for e in estimates:
        resumed = f" ({e.done} already in the folder)" if e.done else ""
        if e.samples == 0:
            lines.append(f"  {e.scenario}: nothing to run{resumed}")
            continue
        if not e.parallel:
            what = e.unit.removesuffix("s") if e.to_run == 1 else e.unit
            lines.append(
                f"  {e.scenario}: {e.to_run} {what}, {e.mean_s:.0f} s each, one process "
                f"({e.source}): {duration(e.seconds(workers))}"
            )
            continue
        at = f"{e.measured_workers} side by side"
        one = e.unit.removesuffix("s")
        lines.append(
            f"  {e.scenario}: {e.to_run} {e.unit} to run{resumed}, {e.mean_s:.1f} s per "
            f"{one} (mean; median {e.median_s:.1f} s; {e.samples} {e.unit} at {at}: "
            f"{e.source}): {duration(e.seconds(workers))}"
        )
    total = sum(e.seconds(workers) for e in estimates)
    lines.append(f"  total: {duration(total)} of wall time")
    return "\n".join(lines)


def printed(estimates: Sequence[Estimate], workers: int, as_json_text: bool) -> str:
    """What ``--estimate`` prints: :func:`render`, or :func:`as_json` as indented JSON."""
    if as_json_text:
        return json.dumps(as_json(estimates, workers), indent=2, sort_keys=True)
    return render(estimates, workers)


def as_json(estimates: Sequence[Estimate], workers: int) -> dict[str, object]:
    """The estimate as ``--json`` prints it (seconds)."""
    return {
        "workers": workers,
        "total_wall_s": sum(e.seconds(workers) for e in estimates),
        "scenarios": [
            {
                "scenario": e.scenario,
                f"{e.unit}_to_run": e.to_run,
                f"{e.unit}_done": e.done,
                f"wall_s_per_{e.unit.removesuffix('s')}_mean": e.mean_s,
                f"wall_s_per_{e.unit.removesuffix('s')}_median": e.median_s,
                "samples": e.samples,
                "measured_workers": e.measured_workers,
                "source": e.source,
                "wall_s": e.seconds(workers),
            }
            for e in estimates
        ],
    }


def probe_episodes(path: str, seeds: Sequence[int], workers: int) -> list[float]:
    """Run the scenario file ``path``'s episodes of ``seeds`` on ``workers`` in a scratch
    folder (removed after) and return their wall seconds (:data:`Probe`)."""
    import os
    import tempfile

    from behaviors.lab.batch import run_batch
    from behaviors.lab.experiments import WALL_KEY, EpisodeJob, run_episode_job

    with tempfile.TemporaryDirectory(prefix="clothsep-probe-") as scratch:
        jobs = [
            EpisodeJob(path, seed, str(Path(scratch) / f"probe-seed{seed}.jsonl"), os.getcwd())
            for seed in seeds
        ]
        rows = run_batch(run_episode_job, jobs, workers=workers)
    return [float(row[WALL_KEY]) for row in rows]


def spread(count: int, total: int) -> list[int]:
    """``count`` positions spread evenly over ``range(total)``, first and last included
    (a calibration's plan runs kind by kind, so its first trials are one kind only)."""
    if total <= 0 or count <= 0:
        return []
    if count == 1 or total == 1:
        return [0]
    count = min(count, total)
    return sorted({round(i * (total - 1) / (count - 1)) for i in range(count)})


def timed_trial(spec: TrialSpec) -> float:
    """Run one calibration trial (its frame not kept) and return its wall seconds."""
    import time

    from behaviors.lab.calibration import run_trial

    start = time.perf_counter()
    run_trial(dataclasses.replace(spec, frames=""))
    return time.perf_counter() - start


def estimate_trials(
    specs_to_run: Sequence[TrialSpec], done: int, workers: int, probes: int
) -> Estimate:
    """A calibration's estimate: ``probes`` of its trials to run, spread over the plan,
    run on ``workers`` and timed (a calibration records no wall times)."""
    from behaviors.lab.batch import run_batch

    if not specs_to_run:
        return Estimate("calibration", 0, done, 0.0, 0.0, 0, workers, "nothing to run", "trials")
    chosen = [specs_to_run[i] for i in spread(probes, len(specs_to_run))]
    seconds = run_batch(timed_trial, chosen, workers=workers)
    source = f"{len(chosen)} probe trial{'s' if len(chosen) != 1 else ''} just now, across the plan"
    return estimate_from(
        "calibration", len(specs_to_run), done, seconds, workers, source, unit="trials"
    )
