"""``clothsep replay``: re-run an episode from its log header and compare byte for byte."""

from __future__ import annotations

import io
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from behaviors.episodes.episode_log import file_sha256, read_log
from behaviors.episodes.scenario import PROJECT_ROOT, Scenario, scenario_from_dict
from behaviors.episodes.session import Builder, run_scenario
from behaviors.errors import ExecutiveInputError


@dataclass(frozen=True)
class ReplayResult:
    """Outcome of a replay check.

    Attributes:
        identical: the re-run wrote exactly the same bytes.
        first_difference: where they first differ (``"header"``, ``"step 3"``,
            ``"summary"``, or a line count), ``""`` if identical.
        recorded: the recorded line there (``""`` if none).
        rerun: the re-run's line there (``""`` if none).
    """

    identical: bool
    first_difference: str = ""
    recorded: str = ""
    rerun: str = ""


def scenario_of_log(path: Path, header: dict[str, Any]) -> Scenario:
    """The scenario stored in a log header, with its model and policy files checked."""
    scenario = scenario_from_dict(
        header["scenario"], source=f"{path}: header.scenario", base=PROJECT_ROOT
    )
    for field, file in (("model_sha256", scenario.model), ("policy_sha256", scenario.policy)):
        if file_sha256(file) != header[field]:
            raise ExecutiveInputError(
                f"{path}: header.{field}: expected {header[field]}, found {file_sha256(file)} "
                f"for {file} (the file changed since the run)"
            )
    return scenario


def _where(line: str, number: int) -> str:
    if number == 0:
        return "header"
    if '"type":"summary"' in line:
        return "summary"
    if '"type":"start"' in line:
        return "start (the scene as built)"
    marker = '"step":'
    at = line.find(marker)
    if '"type":"step"' in line and at >= 0:
        return "step " + line[at + len(marker) :].split(",", 1)[0]
    return f"line {number + 1}"


def replay_check(path: Path, build: Builder) -> ReplayResult:
    """Re-run the episode of the log at ``path`` with ``build`` and compare."""
    lines = read_log(path)
    scenario = scenario_of_log(path, lines[0])
    buffer = io.StringIO()
    run_scenario(scenario, build, log=buffer)
    recorded = path.read_text(encoding="utf-8").splitlines(keepends=True)
    rerun = buffer.getvalue().splitlines(keepends=True)
    for number, (old, new) in enumerate(zip(recorded, rerun, strict=False)):
        if old != new:
            shown = new if '"type":"step"' in new or '"type":"start"' in new else old
            where = _where(shown, number)
            return ReplayResult(False, where, old.rstrip("\n"), new.rstrip("\n"))
    if len(recorded) != len(rerun):
        return ReplayResult(
            False,
            f"length: the log has {len(recorded)} lines, the re-run {len(rerun)}",
            recorded[len(rerun)].rstrip("\n") if len(recorded) > len(rerun) else "",
            rerun[len(recorded)].rstrip("\n") if len(rerun) > len(recorded) else "",
        )
    return ReplayResult(True)
