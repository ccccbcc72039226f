"""Experiment batches: many episodes (scenarios × seeds) and the paper's Table III from them.

Each episode runs in its own fresh process (:func:`behaviors.lab.batch.run_batch`)
with the real parts and writes its own episode log, which ``clothsep
replay`` checks like any other.  Table III's columns, per scenario:

- *goal reached*: episodes in which every garment went into the basket, each
  alone (the summary's ``separated``, scored from ground truth), in percent,
  with its Wilson 95 % interval;
- *actions*: mean actions per episode, with its Student-t 95 % interval;
- *action diversity*: mean distinct actions per episode, and as % of the
  model's actions (the paper's "% of the 22 actions used"), with the
  Student-t 95 % interval of the mean;
- *first removal*: mean 1-based action number of the first removal (over the
  episodes with one), with its Student-t 95 % interval;
- what the paper could not show: garments removed, lost off the table and
  stray (on the table, in no area) at the end; the mean discounted return
  (the step rewards discounted by the model's discount, as the POMDP scores
  an episode); outcome counts (goal / truncated / aborted / failed) and how
  many *goal* episodes the planner ended with garments still out of the
  basket.

A scenario that names a paper row (``paper_row``) gets the paper's figures
printed under its own.  Wall time is not part of the table (it would make
two runs of the same batch differ); the experiment command prints it apart.
"""

from __future__ import annotations

import dataclasses
import os
import statistics
import time
from collections import Counter
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from behaviors.episodes.episode import Summary
from behaviors.episodes.paper import PAPER_TABLE_III
from behaviors.lab.stats import mean_interval, wilson_percent


@dataclass(frozen=True)
class EpisodeJob:
    """One episode of a batch (picklable).

    Attributes:
        scenario: scenario file.
        seed: the episode's seed (overrides the scenario's).
        log: where its episode log goes.
        cwd: the folder relative paths are taken from (the command's working
            folder); "" for the worker's own.  A Ray worker runs elsewhere.
    """

    scenario: str
    seed: int
    log: str
    cwd: str = ""


#: Key of the wall time (s) in a row fresh from a job; not written to episodes.jsonl.
WALL_KEY = "wall_s"


def run_episode_job(job: EpisodeJob) -> dict[str, Any]:
    """Run one episode with the real parts; its batch row (:func:`episode_row`) with
    the episode's wall time under ``WALL_KEY``."""
    from behaviors.episodes.episode_log import read_log
    from behaviors.episodes.scenario import load_scenario
    from behaviors.episodes.session import run_scenario
    from behaviors.episodes.wiring import build_real

    if job.cwd:
        os.chdir(job.cwd)  # a fresh process per job: nothing else runs in this one
    scenario = load_scenario(job.scenario, {"seed": job.seed})
    path = Path(job.log)
    path.parent.mkdir(parents=True, exist_ok=True)
    start = time.perf_counter()
    with path.open("w", encoding="utf-8") as log:
        summary = run_scenario(scenario, build_real, log=log)
    row = episode_row(job, summary, read_log(path))
    row[WALL_KEY] = time.perf_counter() - start
    return row


def episode_row(job: EpisodeJob, summary: Summary, log: Sequence[dict[str, Any]]) -> dict[str, Any]:
    """A batch's row for one episode, from its summary and its log's lines.

    The summary's fields, with ``scenario`` (name), ``planner``, ``paper_row``,
    ``seed``, ``pile`` (the scenario's :meth:`~behaviors.episodes.scenario.Scenario.pile_recipe`:
    rows of two batches with equal ``pile`` met the same pile), ``log``,
    ``model_actions`` (the model's action count),
    ``discounted_return`` (sum of ``discount**t * reward_t`` over the steps) and
    ``action_counts`` (action name → times chosen, names sorted: the paper's Fig. 4
    can be drawn from the batch's rows alone, without its logs).
    """
    from behaviors.episodes.scenario import load_scenario
    from planning.clothes import load_clothes_model

    scenario = load_scenario(job.scenario, {"seed": job.seed})
    model = load_clothes_model(scenario.model).pomdp
    rewards = [
        float(line["reward"])
        for line in log
        if line["type"] == "step" and line.get("reward") is not None
    ]
    chosen = Counter(
        str(line["action_name"])
        for line in log
        if line["type"] == "step" and line.get("action_name")
    )
    row: dict[str, Any] = {
        "action_counts": dict(sorted(chosen.items())),
        "scenario": scenario.name,
        "planner": scenario.planner,
        "paper_row": scenario.paper_row,
        "seed": job.seed,
        "pile": scenario.pile_recipe(),
        "log": Path(job.log).name,  # beside episodes.jsonl: no path of this machine
        "model_actions": len(model.actions),
        "discounted_return": sum(r * model.discount**t for t, r in enumerate(rewards)),
    }
    row.update(dataclasses.asdict(summary))
    return row


@dataclass(frozen=True)
class TableRow:
    """Table III figures for one scenario.

    Attributes:
        scenario: scenario name (with " (diagnostic)" for the oracle, random and greedy
            planners).
        episodes: episodes run.
        goal_percent: episodes that separated every garment (ground truth), %.
        goal_interval: Wilson 95 % interval of the goal rate, percent (low, high).
        actions_mean: mean actions per episode.
        actions_interval: Student-t 95 % interval of that mean.
        diversity_mean: mean distinct actions per episode.
        diversity_interval: Student-t 95 % interval of that mean (distinct actions).
        diversity_percent: that mean as % of the model's actions (None if unknown).
        first_removal_mean: mean first-removal action number, ``None`` if no episode removed.
        first_removal_interval: Student-t 95 % interval of that mean (None likewise).
        first_removal_episodes: episodes with a removal (the mean's n).
        removed_mean: mean garments in the basket at the end.
        lost: garments off the table at the end, summed over the episodes.
        stray: garments on the table but in neither area at the end, summed.
        return_mean: mean discounted return (None if the rows do not carry it).
        outcomes: episodes per outcome (goal, truncated, aborted, failed).
        goal_with_garments_left: *goal* episodes that ended with garments out of the basket.
        moves: move actions, summed over the episodes.
        moves_taking_several: those that took two or more garments from their
            source area (garments travelling as one), summed.
        paper_row: the paper's row this scenario reproduces ("" for none).
    """

    scenario: str
    episodes: int
    goal_percent: float
    goal_interval: tuple[float, float]
    actions_mean: float
    actions_interval: tuple[float, float]
    diversity_mean: float
    diversity_interval: tuple[float, float]
    diversity_percent: float | None
    first_removal_mean: float | None
    first_removal_interval: tuple[float, float] | None
    first_removal_episodes: int
    removed_mean: float
    lost: int
    stray: int
    return_mean: float | None
    outcomes: dict[str, int]
    goal_with_garments_left: int
    moves: int = 0
    moves_taking_several: int = 0
    paper_row: str = ""


OUTCOME_ORDER = ("goal", "truncated", "aborted", "failed")
#: Planners whose rows are labelled "(diagnostic)": they are not planners of the paper.
DIAGNOSTIC_PLANNERS = ("oracle", "random", "greedy")
#: What a diagnostic planner's row adds to its scenario's name.
DIAGNOSTIC_LABEL = " (diagnostic)"


def table_iii(rows: Sequence[dict[str, Any]]) -> list[TableRow]:
    """Group episode rows by scenario (first-seen order) into Table III rows."""
    groups: dict[str, list[dict[str, Any]]] = {}
    for row in rows:
        groups.setdefault(str(row["scenario"]), []).append(row)
    return [_table_row(name, group) for name, group in groups.items()]


def _table_row(name: str, group: list[dict[str, Any]]) -> TableRow:
    if any(r.get("planner") in DIAGNOSTIC_PLANNERS for r in group):
        name = f"{name}{DIAGNOSTIC_LABEL}"
    n = len(group)
    firsts = [r["first_removal_action"] for r in group if r["first_removal_action"]]
    separated = sum(bool(r["separated"]) for r in group)
    actions = [float(r["actions"]) for r in group]
    distinct = [float(r["distinct_actions"]) for r in group]
    diversity = statistics.fmean(distinct)
    sizes = {r.get("model_actions") for r in group}
    size = sizes.pop() if len(sizes) == 1 else None
    returns = [r["discounted_return"] for r in group if "discounted_return" in r]
    return TableRow(
        scenario=name,
        episodes=n,
        goal_percent=100.0 * separated / n,
        goal_interval=wilson_percent(separated, n),
        actions_mean=statistics.fmean(actions),
        actions_interval=mean_interval(actions),
        diversity_mean=diversity,
        diversity_interval=mean_interval(distinct),
        diversity_percent=None if not size else 100.0 * diversity / float(size),
        first_removal_mean=statistics.fmean(firsts) if firsts else None,
        first_removal_interval=mean_interval([float(f) for f in firsts]) if firsts else None,
        first_removal_episodes=len(firsts),
        removed_mean=statistics.fmean(r["garments_removed"] for r in group),
        lost=sum(int(r.get("garments_lost", 0)) for r in group),
        stray=sum(int(r.get("garments_stray", 0)) for r in group),
        return_mean=statistics.fmean(returns) if len(returns) == n else None,
        outcomes={k: sum(r["outcome"] == k for r in group) for k in OUTCOME_ORDER},
        goal_with_garments_left=sum(
            r["outcome"] == "goal" and r["garments_removed"] < r["garments_total"] for r in group
        ),
        moves=sum(int(r.get("moves", 0)) for r in group),
        moves_taking_several=sum(int(r.get("moves_taking_several", 0)) for r in group),
        paper_row=str(group[0].get("paper_row", "")),
    )


HEAD = (
    f"{'scenario':<32} {'n':>4} {'goal %':>6} {'(95%)':>7} {'actions':>7} {'(95%)':>11} "
    f"{'diversity':>9} {'(95%)':>9} {'(% of A)':>8} {'1st rem.':>8} {'(95%)':>9} "
    f"{'removed':>7} {'lost':>4} {'stray':>5} {'return':>6}  outcomes g/t/a/f  goal, left  "
    "moves >=2"
)


def interval_text(
    interval: tuple[float, float] | None, n: int, digits: int = 1, dash: str = "-"
) -> str:
    """``low-high`` of a mean's interval (joined by ``dash``), ``dash`` alone where there
    is none (no value, or n < 2)."""
    if interval is None or n < 2:
        return dash
    return f"{interval[0]:.{digits}f}{dash}{interval[1]:.{digits}f}"


def render_table(table: Sequence[TableRow]) -> str:
    """Table III as aligned text, each scenario's paper row (if it names one) under it."""
    lines = [HEAD]
    for r in table:
        first = "-" if r.first_removal_mean is None else f"{r.first_removal_mean:.1f}"
        first_ci = interval_text(r.first_removal_interval, r.first_removal_episodes)
        counts = "/".join(str(r.outcomes[k]) for k in OUTCOME_ORDER)
        goal_ci = f"{r.goal_interval[0]:.0f}-{r.goal_interval[1]:.0f}"
        actions_ci = interval_text(r.actions_interval, r.episodes)
        diversity_ci = interval_text(r.diversity_interval, r.episodes)
        share = "-" if r.diversity_percent is None else f"{r.diversity_percent:.0f}%"
        ret = "-" if r.return_mean is None else f"{r.return_mean:.2f}"
        lines.append(
            f"{r.scenario:<32} {r.episodes:>4} {r.goal_percent:>6.0f} {goal_ci:>7} "
            f"{r.actions_mean:>7.1f} {actions_ci:>11} {r.diversity_mean:>9.1f} "
            f"{diversity_ci:>9} {share:>8} {first:>8} {first_ci:>9} {r.removed_mean:>7.2f} "
            f"{r.lost:>4} {r.stray:>5} {ret:>6}  {counts:<16}  "
            f"{r.goal_with_garments_left:>10}  {r.moves_taking_several}/{r.moves}"
        )
        if r.paper_row:
            p = PAPER_TABLE_III[r.paper_row]
            lines.append(
                f"{'  paper: ' + r.paper_row:<32} {'':>4} {p.goal_percent:>6.0f} {'':>7} "
                f"{p.actions:>7.2f} {'':>11} {'':>9} {'':>9} {p.diversity_percent:>7.0f}% "
                f"{p.first_removal:>8.2f}"
            )
    return "\n".join(lines)


def table_json(
    table: Sequence[TableRow],
    walls_s: dict[str, list[float]] | None = None,
    real_time_factors: dict[str, float] | None = None,
) -> str:
    """Table III as JSON: each row's fields, ``paper`` (the paper's row it reproduces, or
    null) and, where ``walls_s`` has the scenario's episodes, ``wall_s_median`` and
    ``wall_episodes`` (wall seconds per episode, from the folder's ``walls.jsonl``), and
    where ``real_time_factors`` has it, ``real_time_factor`` (simulated s per wall s)."""
    import json

    out = []
    for r in table:
        entry = dataclasses.asdict(r)
        paper = PAPER_TABLE_III.get(r.paper_row)
        entry["paper"] = None if paper is None else dataclasses.asdict(paper)
        walls = (walls_s or {}).get(r.scenario.removesuffix(DIAGNOSTIC_LABEL), [])
        if walls:
            entry["wall_s_median"] = statistics.median(walls)
            entry["wall_episodes"] = len(walls)
        factor = (real_time_factors or {}).get(r.scenario.removesuffix(DIAGNOSTIC_LABEL))
        if factor is not None:
            entry["real_time_factor"] = factor
        out.append(entry)
    return json.dumps(out, indent=2)
