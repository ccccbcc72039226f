"""Calibration trials → count tables → a statistics file the planning package reads.

The file has the format of ``planning/statistics.py`` with ``units: counts``
tables (the planning package smooths them when it builds the model); the
action set, count cap, discount, rewards, initial belief and the ``>K``
distribution (``more_than_cap`` or ``more_than_three``) are copied from a
base statistics file (``models/paper.yaml`` by default), so the calibrated
model differs from the base only in what was measured.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import yaml
from numpy.typing import NDArray

from behaviors.lab.calibration import TrialResult, grasp_kind
from perception.files import write_text_atomic
from planning.buckets import PAPER_BUCKETS, CountBuckets
from planning.clothes_actions import ActionSpec

IntTable = NDArray[np.int64]


@dataclass(frozen=True)
class CountTables:
    """Counts of what the trials measured.

    Attributes:
        grasp: per grasp kind name, ``(K + 2, K + 2)`` counts ``[present bucket, taken bucket]``.
        observe: ``(K + 2, K + 2)`` counts ``[present bucket, seen bucket]`` (both areas).
        used: trials counted.
        discarded: trials that measured nothing (physics faults).
    """

    grasp: Mapping[str, IntTable]
    observe: IntTable
    used: int
    discarded: int


def count(
    results: Sequence[TrialResult],
    kind_names: Sequence[str],
    buckets: CountBuckets = PAPER_BUCKETS,
    mode: str = "",
    occlusion: str = "",
    piles: str = "",
) -> CountTables:
    """Tally the trials into count tables of the model's ``buckets`` (discarded trials left
    out); the observation table from perception ``mode``'s counts ("": the trials' own).

    ``occlusion`` (``partial`` or ``total``; "": every trial): the observation table
    counts only the trials whose pile was built in that occlusion mode, and those of
    fewer than two garments (which no garment can hide); the grasp tables count every
    trial.  ``piles`` (``fresh`` or ``handled``; "": both): the grasp tables count only
    the trials on that kind of pile (``used`` counts those); the observation table
    counts every pile.

    Raises:
        KeyError: a trial used holds no counts of ``mode``.
    """
    size, bucket = buckets.size, buckets.bucket
    grasp = {name: np.zeros((size, size), dtype=np.int64) for name in kind_names}
    observe = np.zeros((size, size), dtype=np.int64)
    used = discarded = 0
    for r in results:
        if r.taken is None:
            discarded += 1
            continue
        if not piles or r.handled == (piles == "handled"):
            used += 1
            grasp[r.kind][bucket(int(r.present)), bucket(int(r.taken))] += 1
        if occlusion and r.occlusion != occlusion and r.present >= 2:
            continue
        for present, seen in r.observation_samples(mode):
            if seen >= 0:  # -1: recounted without its frame, no observation
                observe[bucket(int(present)), bucket(int(seen))] += 1
    return CountTables(grasp, observe, used, discarded)


def _table(counts: IntTable, source: str) -> dict[str, Any]:
    return {
        "units": "counts",
        "source": source,
        "trials": int(counts.sum()),
        "table": [[int(c) for c in row] for row in counts],
    }


def statistics_document(
    tables: CountTables,
    actions: Sequence[ActionSpec],
    base: Mapping[str, Any],
    *,
    name: str,
    provenance: str,
) -> dict[str, Any]:
    """The statistics file as data: ``base``'s settings with the measured tables."""
    doc: dict[str, Any] = {"format": "clothsep-statistics/1", "name": name}
    doc["provenance"] = provenance
    copied = ("count_cap", "discount", "rewards", "initial_belief", "more_than_cap")
    for key in (*copied, "more_than_three", "actions"):
        if key in base:
            doc[key] = base[key]
    doc["smoothing"] = {"alpha": 1.0}
    observe = _table(
        tables.observe,
        "twin calibration: one sample per area and trial (garments there against seen there)",
    )
    doc["observe"] = {"left": observe, "right": observe}
    grasp: dict[str, Any] = {}
    for action in actions:
        kind = grasp_kind(action).name
        grasp[action.name] = _table(
            tables.grasp[kind],
            f"twin calibration: grasp kind {kind!r}, fresh piles (right) and robot-made (left)",
        )
    doc["grasp"] = grasp
    return doc


class _FlowRowsDumper(yaml.SafeDumper):
    """Lists of numbers in flow style (one table row per line), everything else block style."""


def _represent_list(dumper: yaml.SafeDumper, data: list[Any]) -> yaml.Node:
    flow = all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in data)
    return dumper.represent_sequence("tag:yaml.org,2002:seq", data, flow_style=flow)


def _represent_str(dumper: yaml.SafeDumper, data: str) -> yaml.Node:
    style = "|" if "\n" in data else None  # several lines (a learned provenance) as a block
    return dumper.represent_scalar("tag:yaml.org,2002:str", data, style=style)


_FlowRowsDumper.add_representer(list, _represent_list)
_FlowRowsDumper.add_representer(str, _represent_str)


def render_statistics(doc: Mapping[str, Any], comment: str) -> str:
    """The statistics file's text: ``comment`` as its header (``# `` lines), then ``doc``."""
    header = "".join(f"# {line}".rstrip() + "\n" for line in comment.splitlines())
    return header + yaml.dump(dict(doc), Dumper=_FlowRowsDumper, sort_keys=False, width=100)


def write_statistics(path: str | Path, doc: Mapping[str, Any], comment: str) -> None:
    """Write the statistics file atomically, ``comment`` as its header (``# `` lines)."""
    write_text_atomic(path, render_statistics(doc, comment), make_parents=True)
