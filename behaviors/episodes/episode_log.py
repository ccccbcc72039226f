"""Episode logs: JSON lines, one header, one line per planning step, one summary.

Format ``clothsep-episode/1``.  Every line is a JSON object with ``"type"``:

- ``header``: ``format``, ``package_version``, ``scenario`` (the scenario as
  plain data, paths relative to the project root), ``seed``, ``seed_streams``
  (the names of the ``SeedSequence(seed).spawn`` children, in spawn order),
  ``model_sha256``, ``policy_sha256``, ``planner``;
- ``start``: ``truth``, the ground truth of the scene as built, before the
  first planning step (absent in older logs and when the build faulted);
- ``step``: the fields of :class:`behaviors.episodes.episode.StepRecord` (``truth`` as
  an object, ``tree`` as a list of ``[depth, kind, name, status, message]``;
  ``stray_seen`` and ``stray_area_m2`` absent in older logs: read as 0);
- ``summary``: the fields of :class:`behaviors.episodes.episode.Summary`.

Lines are written with sorted keys and no wall-clock time or machine path, so
the same scenario and seed give the same file byte for byte.  The writer
appends and flushes after every line (a crash loses at most the line being
written, never an earlier one).
"""

from __future__ import annotations

import contextlib
import dataclasses
import hashlib
import json
import os
from importlib import metadata
from pathlib import Path
from typing import IO, Any

from behaviors.episodes.episode import NodeStatus, StepRecord, Summary
from behaviors.errors import ExecutiveInputError
from behaviors.executive.ports import GroundTruth

FORMAT = "clothsep-episode/1"


def file_sha256(path: Path) -> str | None:
    """SHA-256 of a file's bytes, hex; ``None`` if there is no such file."""
    if not path.is_file():
        return None
    return hashlib.sha256(path.read_bytes()).hexdigest()


def package_version() -> str:
    """The installed clothsep version."""
    try:
        return metadata.version("clothsep")
    except metadata.PackageNotFoundError:
        return "unknown"


def dumps(obj: dict[str, Any]) -> str:
    """One canonical JSON line (sorted keys, no NaN)."""
    return json.dumps(obj, sort_keys=True, separators=(",", ":"), allow_nan=False)


def truth_object(truth: GroundTruth) -> dict[str, Any]:
    """A ground truth as a log object (``places`` as a list)."""
    data = dataclasses.asdict(truth)
    data["places"] = list(truth.places)
    return data


def start_line(truth: GroundTruth) -> dict[str, Any]:
    """The ``start`` line: the scene's ground truth before the first planning step."""
    return {"type": "start", "truth": truth_object(truth)}


def step_line(record: StepRecord) -> dict[str, Any]:
    """A step record as a log object."""
    data = dataclasses.asdict(record)
    data["tree"] = [[n.depth, n.kind, n.name, n.status, n.message] for n in record.tree]
    data["belief"] = list(record.belief)
    data["seen"] = list(record.seen)
    data["truth"] = truth_object(record.truth)
    data["grasp_point"] = None if record.grasp_point is None else list(record.grasp_point)
    data["type"] = "step"
    return data


def summary_line(summary: Summary) -> dict[str, Any]:
    """A summary as a log object."""
    data = dataclasses.asdict(summary)
    data["type"] = "summary"
    return data


class EpisodeLogWriter:
    """Writes one episode log to a text stream, flushing after every line."""

    def __init__(self, stream: IO[str]) -> None:
        self.stream = stream

    def write(self, obj: dict[str, Any]) -> None:
        """Append one line and flush it (and fsync when the stream is a file)."""
        self.stream.write(dumps(obj) + "\n")
        self.stream.flush()
        with contextlib.suppress(OSError, ValueError, AttributeError):
            os.fsync(self.stream.fileno())  # fails harmlessly on in-memory buffers


def read_log(path: Path) -> list[dict[str, Any]]:
    """Read an episode log; raise :class:`ExecutiveInputError` naming the line if it is bad."""
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise ExecutiveInputError(f"{path}: no such episode log") from None
    except (OSError, UnicodeDecodeError) as error:
        raise ExecutiveInputError(f"{path}: cannot read the episode log ({error})") from None
    lines: list[dict[str, Any]] = []
    for number, line in enumerate(text.splitlines(), start=1):
        try:
            obj = json.loads(line)
        except json.JSONDecodeError:
            raise ExecutiveInputError(f"{path}: line {number}: not a JSON object") from None
        if not isinstance(obj, dict) or "type" not in obj:
            raise ExecutiveInputError(f"{path}: line {number}: expected an object with 'type'")
        lines.append(obj)
    if not lines or lines[0].get("type") != "header":
        raise ExecutiveInputError(f"{path}: line 1: expected the header")
    if lines[0].get("format") != FORMAT:
        found = lines[0].get("format")
        raise ExecutiveInputError(f"{path}: format: expected {FORMAT!r}, found {found!r}")
    for key in ("scenario", "seed", "model_sha256", "policy_sha256"):
        if key not in lines[0]:
            raise ExecutiveInputError(f"{path}: header.{key}: missing")
    return lines


def _truth_from(obj: dict[str, Any]) -> GroundTruth:
    """A step's ground truth from its log object (``places`` absent in older logs)."""
    fields = dict(obj)
    fields["places"] = tuple(str(p) for p in fields.get("places", ()))
    return GroundTruth(**fields)


def step_from_line(obj: dict[str, Any]) -> StepRecord:
    """Rebuild a step record from its log object (for ``replay --show``)."""
    point = obj["grasp_point"]
    return StepRecord(
        step=int(obj["step"]),
        sim_steps=int(obj["sim_steps"]),
        sim_time_s=float(obj["sim_time_s"]),
        seen=(int(obj["seen"][0]), int(obj["seen"][1])),
        observation=int(obj["observation"]),
        belief=tuple(float(p) for p in obj["belief"]),
        belief_note=str(obj["belief_note"]),
        action=None if obj["action"] is None else int(obj["action"]),
        action_name=str(obj["action_name"]),
        grasp_point=None if point is None else (float(point[0]), float(point[1]), float(point[2])),
        reward=None if obj["reward"] is None else float(obj["reward"]),
        removed=int(obj["removed"]),
        truth=_truth_from(obj["truth"]),
        tree=tuple(
            NodeStatus(int(d), str(k), str(n), str(s), str(m)) for d, k, n, s, m in obj["tree"]
        ),
        outcome=obj["outcome"],
        reason=str(obj["reason"]),
        stray_seen=int(obj.get("stray_seen", 0)),  # absent in older logs
        stray_area_m2=float(obj.get("stray_area_m2", 0.0)),
    )


def summary_from_line(obj: dict[str, Any]) -> Summary:
    """Rebuild a summary from its log object."""
    fields = {f.name for f in dataclasses.fields(Summary)}
    return Summary(**{k: v for k, v in obj.items() if k in fields})
