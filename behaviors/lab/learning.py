"""Learning from experience: what a log's steps attest about grasps and observations.

Two kinds of log are read:

- **episode logs** (``clothsep-episode/1``, :mod:`behaviors.episodes.episode_log`).
  Step ``i`` records ``seen`` (garments perception saw per area at the *start*
  of the step), the action planned, and ``truth`` at the *end* of the step
  (after the action and its settle).  So the truth *before* step ``i``'s
  action is step ``i - 1``'s ``truth``, and step 0's is the ``start`` line's
  (the scene as built).  A log without one (older logs) has no truth before
  step 0: its grasp and its observation are set apart, never guessed (the
  pile maker does not promise that every garment lies in the right area).
  A step's **grasp outcome**: the garments that left the action's source
  area, present = the source area's garments before.  With ``truth.places``
  (each garment's place) the garments are followed one by one; older logs
  are read from the per-area counts.  A step's **observation samples**: per
  area, garments seen at its start against garments there (the previous
  step's truth).
- **calibration trial logs** (``clothsep-calibration/1``,
  :mod:`behaviors.lab.calibration`): one grasp sample per trial (the grasp
  kind on its ``area``: ``right`` is the ``R->L`` move or ``remove R``,
  ``left`` the ``L->R`` move or ``remove L``) and two observation samples.

Set apart (counted by reason, reported, never added to a table):

- every step of an episode that was **aborted** (a physics fault) or whose
  log has **no summary** (cut short);
- a step's grasp when a garment went **stray or off the table** (or came back),
  when a garment moved in a way the action cannot (against its direction, out
  of the basket), when the truths do not hold the same garments, on the
  **first step** of a log without a ``start`` line, and when the step planned **no action**
  (the episode's last step);
- a step's observations on that first step and when a garment lay **stray** (on
  the table in neither area: perception may count it in an area) as it was seen;
- a calibration trial that was **discarded** (grasp and observations), and a
  trial's grasp whose garment **ended stray or lost** (its note says so).

Counts are bucketed with the base model's count cap ``K`` (present ``> K``
and taken ``> K`` are the ``>K`` bucket, as calibration counts them).
"""

from __future__ import annotations

import hashlib
import json
from collections import Counter
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from behaviors.episodes.episode_log import FORMAT as EPISODE_FORMAT
from behaviors.episodes.episode_log import read_log
from behaviors.errors import ExecutiveInputError
from behaviors.lab.calibration import grasp_kind
from planning.buckets import CountBuckets
from planning.clothes_actions import AREAS, ActionSpec

CALIBRATION_FORMAT = "clothsep-calibration/1"
LOG_FORMATS = (EPISODE_FORMAT, CALIBRATION_FORMAT)

IntTable = NDArray[np.int64]

# reasons a sample is set apart (the report prints them as written here)
ABORTED = "episode aborted (physics fault)"
CUT_SHORT = "log cut short (no summary line)"
FIRST_STEP = "first step: no start truth in the log (an older log)"
NO_ACTION = "no action (the episode's last step)"
WENT_ASTRAY = "a garment went stray or off the table (or came back)"
AGAINST_ACTION = "a garment moved in a way the action cannot"
TRUTH_MISMATCH = "the truths before and after hold different garments"
STRAY_WHEN_SEEN = "a garment lay stray when perceived"
DISCARDED = "calibration trial discarded"
TRIAL_ASTRAY = "calibration trial: a garment ended stray or lost"

_OFF_AREA = ("stray", "elsewhere")


@dataclass
class Tally:
    """Counts some logs attest, and what was set apart (filled while reading).

    Attributes:
        buckets: the base model's count buckets (tables are ``(K + 2, K + 2)``).
        grasp: per action name, counts ``[present bucket, taken bucket]``.
        observe: per area (``left``, ``right``), counts ``[present bucket, seen bucket]``.
        grasp_apart: grasp samples set apart, per reason.
        observe_apart: observation samples set apart (one per area), per reason.
    """

    buckets: CountBuckets
    grasp: dict[str, IntTable] = field(default_factory=dict)
    observe: dict[str, IntTable] = field(default_factory=dict)
    grasp_apart: Counter[str] = field(default_factory=Counter)
    observe_apart: Counter[str] = field(default_factory=Counter)

    def add_grasp(self, action: str, present: int, taken: int) -> None:
        """One grasp of ``action``: ``taken`` of ``present`` garments left the source area."""
        size, bucket = self.buckets.size, self.buckets.bucket
        table = self.grasp.setdefault(action, np.zeros((size, size), dtype=np.int64))
        table[bucket(present), bucket(taken)] += 1

    def add_observation(self, area: str, present: int, seen: int) -> None:
        """One observation sample: ``seen`` garments perceived where ``present`` lay."""
        size, bucket = self.buckets.size, self.buckets.bucket
        table = self.observe.setdefault(area, np.zeros((size, size), dtype=np.int64))
        table[bucket(present), bucket(seen)] += 1

    def add(self, other: Tally) -> None:
        """Add another tally's counts to this one."""
        for name, table in other.grasp.items():
            self.grasp.setdefault(name, np.zeros_like(table))[...] += table
        for area, table in other.observe.items():
            self.observe.setdefault(area, np.zeros_like(table))[...] += table
        self.grasp_apart.update(other.grasp_apart)
        self.observe_apart.update(other.observe_apart)

    @property
    def grasp_samples(self) -> int:
        """Grasp samples counted."""
        return int(sum(int(t.sum()) for t in self.grasp.values()))

    @property
    def observation_samples(self) -> int:
        """Observation samples counted (one per area and step or trial)."""
        return int(sum(int(t.sum()) for t in self.observe.values()))


@dataclass(frozen=True)
class LogEvidence:
    """What one log attests.

    Attributes:
        path: the log, as given (or found in a folder given).
        sha256: hex digest of its bytes.
        kind: ``episode`` or ``calibration``.
        tally: its counts and what was set apart.
    """

    path: Path
    sha256: str
    kind: str
    tally: Tally


def log_format(path: Path) -> str | None:
    """The ``format`` of the file's first line if it is a JSON header, else ``None``."""
    try:
        with path.open(encoding="utf-8") as stream:
            first = stream.readline()
        header = json.loads(first)
    except (OSError, UnicodeDecodeError, json.JSONDecodeError):
        return None
    if not isinstance(header, dict) or header.get("type") != "header":
        return None
    found = header.get("format")
    return found if isinstance(found, str) else None


def collect_logs(paths: Sequence[Path]) -> tuple[list[Path], list[Path]]:
    """The logs named (files) or under the folders named (``*.jsonl``, sorted).

    A file named that is missing or not a log is an error; a ``.jsonl`` file in
    a folder that is not a log (an experiment's ``episodes.jsonl``) is skipped.

    Returns:
        ``(logs, skipped)`` in the order given, each log once.

    Raises:
        ExecutiveInputError: naming the file.
    """
    logs: list[Path] = []
    skipped: list[Path] = []
    for path in paths:
        if path.is_dir():
            found = sorted(p for p in path.rglob("*.jsonl") if p.is_file())
            for candidate in found:
                (logs if log_format(candidate) in LOG_FORMATS else skipped).append(candidate)
            continue
        if not path.is_file():
            raise ExecutiveInputError(f"{path}: no such log or folder")
        found_format = log_format(path)
        if found_format not in LOG_FORMATS:
            expected = " or ".join(repr(f) for f in LOG_FORMATS)
            raise ExecutiveInputError(
                f"{path}: format: expected a log ({expected} header), found {found_format!r}"
            )
        logs.append(path)
    unique: dict[Path, Path] = {}
    for log in logs:
        unique.setdefault(log.resolve(), log)
    return list(unique.values()), skipped


def read_evidence(path: Path, actions: Sequence[ActionSpec], buckets: CountBuckets) -> LogEvidence:
    """Read one log and tally what it attests (see the module docstring).

    Raises:
        ExecutiveInputError: the log is malformed or names an action ``actions`` lacks.
    """
    data = path.read_bytes()
    sha = hashlib.sha256(data).hexdigest()
    tally = Tally(buckets)
    if log_format(path) == CALIBRATION_FORMAT:
        _calibration(path, data.decode("utf-8"), actions, tally)
        return LogEvidence(path, sha, "calibration", tally)
    _episode(path, read_log(path), {a.name: a for a in actions}, tally)
    return LogEvidence(path, sha, "episode", tally)


# -- episode logs ------------------------------------------------------------------


@dataclass(frozen=True)
class _Truth:
    counts: Mapping[str, int]  # left, right, basket, elsewhere, stray
    places: tuple[str, ...]


@dataclass(frozen=True)
class _Step:
    action: str | None
    seen: tuple[int, int]
    truth: _Truth


def _count(value: Any, where: str) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or value < 0:
        raise ExecutiveInputError(f"{where}: expected a count >= 0, found {value!r}")
    return value


def _parse_step(path: Path, number: int, obj: dict[str, Any]) -> _Step:
    where = f"{path}: line {number}"
    for key in ("action_name", "seen", "truth"):
        if key not in obj:
            raise ExecutiveInputError(f"{where}: {key}: missing")
    action = obj["action_name"]
    if not isinstance(action, str):
        raise ExecutiveInputError(f"{where}: action_name: expected text, found {action!r}")
    seen = obj["seen"]
    if not isinstance(seen, list) or len(seen) != 2:
        raise ExecutiveInputError(f"{where}: seen: expected [left, right], found {seen!r}")
    return _Step(
        action=action or None,
        seen=(_count(seen[0], f"{where}: seen[0]"), _count(seen[1], f"{where}: seen[1]")),
        truth=_parse_truth(where, obj["truth"]),
    )


def _parse_truth(where: str, truth: Any) -> _Truth:
    if not isinstance(truth, dict):
        raise ExecutiveInputError(f"{where}: truth: expected an object, found {truth!r}")
    counts: dict[str, int] = {}
    for key in ("left", "right", "basket", "elsewhere", "stray"):
        if key == "stray" and key not in truth:
            counts[key] = 0  # older logs
            continue
        if key not in truth:
            raise ExecutiveInputError(f"{where}: truth.{key}: missing")
        counts[key] = _count(truth[key], f"{where}: truth.{key}")
    places = truth.get("places", [])
    if not isinstance(places, list) or not all(isinstance(p, str) for p in places):
        raise ExecutiveInputError(f"{where}: truth.places: expected a list of places")
    return _Truth(counts, tuple(places))


def _taken(action: ActionSpec, before: _Truth, after: _Truth) -> int | str:
    """Garments the action took from its source area, or the reason it cannot be told."""
    source = action.source
    target = "basket" if action.kind == "remove" else ("left" if source == "right" else "right")
    if before.places and after.places:
        if len(before.places) != len(after.places):
            return TRUTH_MISMATCH
        moved = [(b, a) for b, a in zip(before.places, after.places, strict=True) if b != a]
        if any(b in _OFF_AREA or a in _OFF_AREA for b, a in moved):
            return WENT_ASTRAY
        if any((b, a) != (source, target) for b, a in moved):
            return AGAINST_ACTION
        return len(moved)
    b, a = before.counts, after.counts
    if sum(b.values()) != sum(a.values()):
        return TRUTH_MISMATCH
    if any(b[k] != a[k] for k in _OFF_AREA):
        return WENT_ASTRAY
    taken = b[source] - a[source]
    others = [k for k in ("left", "right", "basket") if k not in (source, target)]
    if taken < 0 or a[target] - b[target] != taken or any(b[k] != a[k] for k in others):
        return AGAINST_ACTION
    return taken


def _episode(
    path: Path, lines: list[dict[str, Any]], actions: Mapping[str, ActionSpec], tally: Tally
) -> None:
    steps: list[_Step] = []
    start: _Truth | None = None
    for number, obj in enumerate(lines, start=1):
        if obj.get("type") == "start":
            if "truth" not in obj:
                raise ExecutiveInputError(f"{path}: line {number}: truth: missing")
            start = _parse_truth(f"{path}: line {number}", obj["truth"])
        if obj.get("type") != "step":
            continue
        step = _parse_step(path, number, obj)
        if step.action is not None and step.action not in actions:
            raise ExecutiveInputError(
                f"{path}: line {number}: action_name: {step.action!r} is not an action "
                "of the base model"
            )
        steps.append(step)
    summary = lines[-1] if lines[-1].get("type") == "summary" else None
    whole = None
    if summary is None:
        whole = CUT_SHORT
    elif summary.get("outcome") == "aborted":
        whole = ABORTED
    if whole is not None:
        tally.grasp_apart[whole] += sum(s.action is not None for s in steps)
        tally.observe_apart[whole] += len(AREAS) * len(steps)
        return
    previous = start
    for step in steps:
        if previous is None:
            tally.observe_apart[FIRST_STEP] += len(AREAS)
        elif previous.counts["stray"] > 0:
            tally.observe_apart[STRAY_WHEN_SEEN] += len(AREAS)
        else:
            for area, seen in zip(AREAS, step.seen, strict=True):
                tally.add_observation(area, previous.counts[area], seen)
        if step.action is None:
            tally.grasp_apart[NO_ACTION] += 1
        elif previous is None:
            tally.grasp_apart[FIRST_STEP] += 1
        else:
            spec = actions[step.action]
            taken = _taken(spec, previous, step.truth)
            if isinstance(taken, str):
                tally.grasp_apart[taken] += 1
            else:
                tally.add_grasp(spec.name, previous.counts[spec.source], taken)
        previous = step.truth


# -- calibration trial logs ---------------------------------------------------------


def _calibration(path: Path, text: str, actions: Sequence[ActionSpec], tally: Tally) -> None:
    by_kind = {(grasp_kind(a).name, a.source): a.name for a in actions}
    for number, line in enumerate(text.splitlines(), start=1):
        where = f"{path}: line {number}"
        try:
            obj = json.loads(line)
        except json.JSONDecodeError:
            raise ExecutiveInputError(f"{where}: expected a JSON object") from None
        if not isinstance(obj, dict) or obj.get("type") != "trial":
            continue
        for key in ("kind", "area", "present", "present_other", "taken", "note"):
            if key not in obj:
                raise ExecutiveInputError(f"{where}: {key}: missing")
        area = obj["area"]
        if area not in AREAS:
            raise ExecutiveInputError(f"{where}: area: expected 'left' or 'right', found {area!r}")
        action = by_kind.get((obj["kind"], area))
        if action is None:
            raise ExecutiveInputError(
                f"{where}: kind: {obj['kind']!r} on the {area} area is no action of the base model"
            )
        if obj["taken"] is None:
            tally.grasp_apart[DISCARDED] += 1
            tally.observe_apart[DISCARDED] += len(AREAS)
            continue
        present = _count(obj["present"], f"{where}: present")
        other = _count(obj["present_other"], f"{where}: present_other")
        seen = {
            "left": _count(obj.get("seen_left"), f"{where}: seen_left"),
            "right": _count(obj.get("seen_right"), f"{where}: seen_right"),
        }
        other_area = "left" if area == "right" else "right"
        tally.add_observation(area, present, seen[area])
        tally.add_observation(other_area, other, seen[other_area])
        if str(obj["note"]).startswith("ended stray or lost"):
            tally.grasp_apart[TRIAL_ASTRAY] += 1
            continue
        tally.add_grasp(action, present, _count(obj["taken"], f"{where}: taken"))
