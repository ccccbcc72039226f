"""Resuming an experiment batch: which episodes already have a complete log.

An episode's log is *complete* when it reads as an episode log
(:func:`behaviors.episodes.episode_log.read_log`) and its last line is the summary;
a log cut short (the batch was killed while the episode ran) is not, and
the episode runs again from the start, overwriting it.  A complete log
written for another scenario, model, policy or package version is an
error rather than a result: the batch would otherwise mix two experiments.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from behaviors.episodes.episode_log import read_log, summary_from_line
from behaviors.episodes.scenario import load_scenario
from behaviors.episodes.session import header
from behaviors.errors import ExecutiveInputError
from behaviors.lab.experiments import EpisodeJob, episode_row


class ForeignLogError(ExecutiveInputError):
    """A complete log in the batch's folder belongs to another experiment."""


def finished_row(job: EpisodeJob) -> dict[str, Any] | None:
    """The batch row of ``job`` read from its complete log; ``None`` if it must run.

    Raises:
        ForeignLogError: the log is complete but its header is not the one this
            job would write (another scenario, model, policy or version).
    """
    path = Path(job.log)
    if not path.is_file():
        return None
    try:
        lines = read_log(path)
    except ExecutiveInputError:
        return None  # torn by a kill, or not a log at all: run the episode again
    if lines[-1].get("type") != "summary":
        return None
    scenario = load_scenario(job.scenario, {"seed": job.seed})
    expected = header(scenario)
    if lines[0] != expected:
        differing = sorted(k for k in expected if lines[0].get(k) != expected[k])
        raise ForeignLogError(
            f"{path}: header: expected the log of scenario {scenario.name} seed {job.seed} "
            f"as this batch would write it, found a different {', '.join(differing)} "
            "(move the folder away or use another --out)"
        )
    return episode_row(job, summary_from_line(lines[-1]), lines)
