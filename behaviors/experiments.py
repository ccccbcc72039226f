"""Experiment batches: many episodes (scenarios × seeds) and the paper's Table III from them.

Each episode runs in its own fresh process (:func:`behaviors.batch.run_batch`)
with the real parts and writes its own episode log, which ``clothsep
replay`` checks like any other.  Table III's columns, per scenario:

- *goal reached*: episodes in which every garment went into the basket, each
  alone (the summary's ``separated``, scored from ground truth), in percent;
- *actions*: mean actions per episode;
- *action diversity*: mean distinct actions per episode;
- *first removal*: mean 1-based action number of the first removal (over the
  episodes with one).

Outcome counts (goal / truncated / aborted / failed) come with them.
"""

from __future__ import annotations

import dataclasses
import statistics
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from behaviors.episode import Summary
from twin.intervals import wilson


@dataclass(frozen=True)
class EpisodeJob:
    """One episode of a batch (picklable).

    Attributes:
        scenario: scenario file.
        seed: the episode's seed (overrides the scenario's).
        log: where its episode log goes.
    """

    scenario: str
    seed: int
    log: str


def run_episode_job(job: EpisodeJob) -> dict[str, Any]:
    """Run one episode with the real parts; its summary as data, with scenario, seed, log."""
    from behaviors.scenario import load_scenario
    from behaviors.session import run_scenario
    from behaviors.wiring import build_real

    scenario = load_scenario(job.scenario, {"seed": job.seed})
    path = Path(job.log)
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("w", encoding="utf-8") as log:
        summary = run_scenario(scenario, build_real, log=log)
    return episode_row(scenario.name, scenario.planner, job, summary)


def episode_row(scenario: str, planner: str, job: EpisodeJob, summary: Summary) -> dict[str, Any]:
    """A batch's row for one episode: its summary's fields with scenario, planner, seed, log."""
    row: dict[str, Any] = {
        "scenario": scenario,
        "planner": planner,
        "seed": job.seed,
        "log": job.log,
    }
    row.update(dataclasses.asdict(summary))
    return row


@dataclass(frozen=True)
class TableRow:
    """Table III figures for one scenario.

    Attributes:
        scenario: scenario name.
        episodes: episodes run.
        goal_percent: episodes that separated every garment (ground truth), %.
        actions_mean: mean actions per episode.
        diversity_mean: mean distinct actions per episode.
        first_removal_mean: mean first-removal action number, ``None`` if no episode removed.
        outcomes: episodes per outcome (goal, truncated, aborted, failed).
        removed_mean: mean garments in the basket at the end.
        goal_interval: Wilson 95 % interval of the goal rate, percent (low, high).
        lost: garments off the table at the end, summed over the episodes.
        stray: garments on the table but in neither area at the end, summed.
    """

    scenario: str
    episodes: int
    goal_percent: float
    actions_mean: float
    diversity_mean: float
    first_removal_mean: float | None
    outcomes: dict[str, int]
    removed_mean: float
    goal_interval: tuple[float, float] = (0.0, 100.0)
    lost: int = 0
    stray: int = 0


def table_iii(rows: Sequence[dict[str, Any]]) -> list[TableRow]:
    """Group episode summaries by scenario (first-seen order) into Table III rows."""
    groups: dict[str, list[dict[str, Any]]] = {}
    for row in rows:
        groups.setdefault(str(row["scenario"]), []).append(row)
    table = []
    for name, group in groups.items():
        if any(r.get("planner") == "oracle" for r in group):
            name = f"{name} (diagnostic)"
        firsts = [r["first_removal_action"] for r in group if r["first_removal_action"]]
        outcomes = {k: sum(r["outcome"] == k for r in group) for k in OUTCOME_ORDER}
        separated = sum(bool(r["separated"]) for r in group)
        table.append(
            TableRow(
                scenario=name,
                episodes=len(group),
                goal_percent=100.0 * separated / len(group),
                actions_mean=statistics.fmean(r["actions"] for r in group),
                diversity_mean=statistics.fmean(r["distinct_actions"] for r in group),
                first_removal_mean=statistics.fmean(firsts) if firsts else None,
                outcomes=outcomes,
                removed_mean=statistics.fmean(r["garments_removed"] for r in group),
                goal_interval=_percent(wilson(separated, len(group))),
                lost=sum(int(r.get("garments_lost", 0)) for r in group),
                stray=sum(int(r.get("garments_stray", 0)) for r in group),
            )
        )
    return table


OUTCOME_ORDER = ("goal", "truncated", "aborted", "failed")


def _percent(interval: tuple[float, float]) -> tuple[float, float]:
    return 100.0 * interval[0], 100.0 * interval[1]


def render_table(table: Sequence[TableRow]) -> str:
    """Table III as aligned text."""
    head = (
        f"{'scenario':<29} {'episodes':>8} {'goal %':>7} {'95% interval':>12} {'actions':>8} "
        f"{'diversity':>9} {'1st removal':>11} {'removed':>8} {'lost':>5} {'stray':>5}  "
        "outcomes (goal/truncated/aborted/failed)"
    )
    lines = [head]
    for r in table:
        first = "-" if r.first_removal_mean is None else f"{r.first_removal_mean:.1f}"
        counts = "/".join(str(r.outcomes[k]) for k in OUTCOME_ORDER)
        interval = f"{r.goal_interval[0]:.0f}-{r.goal_interval[1]:.0f}"
        lines.append(
            f"{r.scenario:<29} {r.episodes:>8} {r.goal_percent:>7.0f} {interval:>12} "
            f"{r.actions_mean:>8.1f} {r.diversity_mean:>9.1f} {first:>11} {r.removed_mean:>8.2f} "
            f"{r.lost:>5} {r.stray:>5}  {counts}"
        )
    return "\n".join(lines)
