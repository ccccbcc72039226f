"""One batch of episode jobs into one folder: resumed, run on a pool or Ray, summarised.

``clothsep experiment`` and each round of ``clothsep improve`` run their
episodes through :func:`run_episode_batch`: it keeps the rows of episodes whose
complete log is already in the folder (when resuming), runs the others, and
writes ``FOLDER/episodes.jsonl`` line by line in job order as results arrive,
so a killed batch leaves a valid prefix behind.

Wall time is kept apart, in ``FOLDER/walls.jsonl`` (appended, one line per
episode finished: scenario, seed, wall seconds, workers side by side): the
same seeds give the same ``episodes.jsonl`` byte for byte, and the wall
clock never does.  A resumed batch keeps the earlier runs' lines, so the
wall times cover every episode run in the folder (the latest run of each).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from behaviors.lab.experiments import EpisodeJob


@dataclass(frozen=True)
class BatchResult:
    """Every job's summary row (job order), and per scenario name the wall times (s) of
    its episodes, from ``walls.jsonl`` (every run into the folder, resumed ones too)."""

    rows: list[dict[str, Any]]
    walls_s: dict[str, list[float]]


def episode_line(row: dict[str, Any], wall_s: float | None = None) -> str:
    """One finished episode in a line: scenario, seed, outcome, actions, garments removed
    and, given its wall seconds, those and the real-time factor (simulated s per wall s)."""
    line = (
        f"{row['scenario']} seed {row['seed']}: {row['outcome']}, "
        f"{row['actions']} actions, {row['garments_removed']} of "
        f"{row['garments_total']} removed"
    )
    if wall_s is None:
        return line
    return f"{line}, {wall_s:.0f} s wall, real-time factor {row['sim_time_s'] / wall_s:.2f}"


def real_time_factors(
    rows: Sequence[dict[str, Any]], walls_s: dict[str, list[float]]
) -> dict[str, float]:
    """Per scenario whose every episode has a wall time, simulated seconds over wall
    seconds summed over its episodes (each worker's own: workers ran side by side)."""
    simulated: dict[str, list[float]] = {}
    for row in rows:
        simulated.setdefault(str(row["scenario"]), []).append(float(row["sim_time_s"]))
    return {
        name: sum(sims) / sum(walls_s[name])
        for name, sims in simulated.items()
        if len(walls_s.get(name, ())) == len(sims) and sum(walls_s[name]) > 0
    }


def run_episode_batch(
    jobs: Sequence[EpisodeJob],
    out: Path,
    *,
    resume: bool,
    workers: int,
    cluster: str | None,
    quiet: bool,
    on_row: Callable[[dict[str, Any], float], None] | None = None,
) -> BatchResult:
    """Run ``jobs`` (their logs inside ``out``) and write ``out/episodes.jsonl``.

    ``on_row`` sees each newly finished episode's row and wall seconds; ``quiet`` hides the
    progress line on stderr.
    """
    from behaviors.episodes.episode_log import EpisodeLogWriter, package_version
    from behaviors.lab.batch import run_batch
    from behaviors.lab.experiments import WALL_KEY, run_episode_job
    from behaviors.lab.progress import Progress
    from behaviors.lab.resume import finished_row

    rows: dict[int, dict[str, Any]] = {}
    if resume:
        found = {index: finished_row(job) for index, job in enumerate(jobs)}
        rows.update(timed_rows(found, out))
    todo = [i for i in range(len(jobs)) if i not in rows]
    progress = Progress(len(jobs), quiet=quiet)
    progress.resumed(bool(row["separated"]) for row in rows.values())
    written = 0
    out.mkdir(parents=True, exist_ok=True)
    with (
        (out / "episodes.jsonl").open("w", encoding="utf-8") as stream,
        (out / WALLS_FILE).open("a", encoding="utf-8") as walls_stream,
    ):
        walls_log = EpisodeLogWriter(walls_stream)
        log = EpisodeLogWriter(stream)
        log.write({"type": "header", "package_version": package_version(), "jobs": len(jobs)})

        def write_ready() -> None:
            nonlocal written
            while written in rows:  # episodes.jsonl keeps job order
                log.write({"type": "episode", **rows[written]})
                written += 1

        def on_result(position: int, row: dict[str, Any]) -> None:
            wall_s = float(row.pop(WALL_KEY))
            walls_log.write(
                {
                    "scenario": row["scenario"],
                    "seed": row["seed"],
                    "type": "wall",
                    "wall_s": wall_s,
                    "workers": workers,
                }
            )
            rows[todo[position]] = row
            if on_row is not None:
                on_row(row, wall_s)
            progress.finished(bool(row["separated"]))
            write_ready()

        write_ready()
        run_batch(
            run_episode_job,
            [jobs[i] for i in todo],
            workers=workers,
            on_result=on_result,
            cluster=cluster,
        )
    table_rows = [rows[i] for i in range(len(jobs))]
    return BatchResult(table_rows, wall_times(out, table_rows))


#: The file beside ``episodes.jsonl`` that keeps each episode's wall time.
WALLS_FILE = "walls.jsonl"


def wall_records(path: Path) -> list[tuple[str, int, int, float]]:
    """The lines of a ``walls.jsonl`` as (scenario, seed, workers, wall seconds), in file
    order; unreadable lines are skipped (a batch killed mid-line leaves one), and so is a
    missing file."""
    import json

    records: list[tuple[str, int, int, float]] = []
    if not path.is_file():
        return records
    for line in path.read_text(encoding="utf-8").splitlines():
        try:
            obj = json.loads(line)
            records.append(
                (str(obj["scenario"]), int(obj["seed"]), int(obj["workers"]), float(obj["wall_s"]))
            )
        except (ValueError, KeyError, TypeError):
            continue
    return records


def timed_rows(found: dict[int, dict[str, Any] | None], out: Path) -> dict[int, dict[str, Any]]:
    """The resumed rows of a batch: ``found`` (job index → the row of its complete log,
    or None) kept where ``out/walls.jsonl`` holds the episode's wall time.

    A worker writes its episode's log before the batch records the episode's wall time,
    so a batch killed in between leaves a complete log with no wall time: that episode
    runs again (the same log, byte for byte, and now its wall time).  A folder without
    ``walls.jsonl`` (a batch from before wall times were kept) keeps every complete log.
    """
    complete = {index: row for index, row in found.items() if row is not None}
    if not (out / WALLS_FILE).is_file():
        return complete
    timed = {(name, seed) for name, seed, _, _ in wall_records(out / WALLS_FILE)}
    return {
        index: row
        for index, row in complete.items()
        if (str(row["scenario"]), int(row["seed"])) in timed
    }


def wall_times(out: Path, rows: Sequence[dict[str, Any]]) -> dict[str, list[float]]:
    """Per scenario, the wall seconds of the episodes of ``rows`` recorded in
    ``out/walls.jsonl`` (the latest line of each; :func:`wall_records`)."""
    latest = {(name, seed): wall_s for name, seed, _, wall_s in wall_records(out / WALLS_FILE)}
    walls: dict[str, list[float]] = {}
    for row in rows:
        key = (str(row["scenario"]), int(row["seed"]))
        if key in latest:
            walls.setdefault(key[0], []).append(latest[key])
    return walls
