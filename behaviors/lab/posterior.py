"""The learned statistics file: the base file's counts plus the counts the logs attest.

Every table of a statistics file in ``units: counts`` is, with the file's
smoothing ``alpha``, a Dirichlet posterior per row: ``P(j | n) = (c_nj +
alpha) / (sum_j c_nj + alpha * #possible)`` (``planning/statistics.py``).
Adding the counts of new, independent samples to ``c`` is the Bayesian
update of that posterior; the base's counts (and ``alpha``) are its prior.
So learning changes only tables' counts (and their ``trials`` and
``notes``) and the ``provenance``; every other field is the base's.

Grasp tables are per action, so per direction (a ``R->L`` move and its
``L->R`` twin learn apart, though the twin's calibration gave them the same
counts); observation tables are per area.
"""

from __future__ import annotations

import copy
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from behaviors.errors import ExecutiveInputError
from behaviors.lab.learning import IntTable, LogEvidence, Tally
from planning.statistics import Statistics


def check_base_counts(base: Statistics, prior_weight: int | None = None) -> None:
    """Refuse a base whose tables are not counts (a probability table has no prior weight),
    unless ``prior_weight`` says how many trials one of its rows counts as.

    Raises:
        ExecutiveInputError: naming the file and the table.
    """
    if prior_weight is not None:
        return
    tables = [(f"grasp[{a.name}]", t) for a, t in zip(base.actions, base.grasp, strict=True)]
    tables += [(f"observe[{area}]", t) for area, t in base.observe.items()]
    for field, table in tables:
        if table.origin.units != "counts":
            raise ExecutiveInputError(
                f"{base.path}: {field}.units: expected 'counts' (learning adds counts to the "
                f"base's: a Dirichlet posterior), found {table.origin.units!r} "
                "(--prior-weight N counts each of its rows as N trials)"
            )


def as_counts(raw: Mapping[str, Any], prior_weight: int) -> list[list[int]]:
    """A percent or probability table's rows as ``prior_weight`` trials each (rounded)."""
    cells = np.array(raw["table"], dtype=np.float64)
    scale = 100.0 if raw["units"] == "percent" else 1.0
    return _flow(np.rint(cells / scale * prior_weight).astype(np.int64))


def check_not_learned(base: Statistics, logs: Sequence[LogEvidence]) -> None:
    """Refuse a log whose sha256 the base's provenance lists already (it would count twice).

    Raises:
        ExecutiveInputError: naming the log and the base.
    """
    for log in logs:
        if log.sha256 in base.provenance:
            raise ExecutiveInputError(
                f"{log.path}: already learned into {base.path} (its provenance lists "
                f"sha256 {log.sha256})"
            )


def _flow(table: IntTable) -> list[list[int]]:
    return [[int(c) for c in row] for row in table]


def _learned_table(
    raw: Mapping[str, Any], added: IntTable | None, prior_weight: int | None
) -> dict[str, Any]:
    """A copy of a base table (counts, or else counted as ``prior_weight`` trials per row)
    with ``added`` counted in."""
    table = dict(copy.deepcopy(raw))
    if table["units"] != "counts":
        assert prior_weight is not None  # check_base_counts refused it otherwise
        table["table"] = as_counts(raw, prior_weight)
        note = f"{raw['units']} counted as {prior_weight} trials per row (--prior-weight)"
        table["notes"] = f"{table['notes']}; {note}" if table.get("notes") else note
        table["units"] = "counts"
    base = np.array(table["table"], dtype=np.float64).astype(np.int64)
    if added is None or not added.any():
        table["table"] = _flow(base)
        table["trials"] = int(base.sum())
        return table
    total = base + added
    table["table"] = _flow(total)
    table["trials"] = int(total.sum())
    note = f"clothsep learn added {int(added.sum())} samples (the provenance lists them)"
    table["notes"] = f"{table['notes']}; {note}" if table.get("notes") else note
    return table


def provenance(
    base: Statistics, base_sha256: str, logs: Sequence[LogEvidence], total: Tally, version: str
) -> str:
    """The learned file's provenance: the base's, then what was learned and from which logs."""
    lines = [base.provenance.rstrip()] if base.provenance.strip() else []
    kinds = {k: sum(log.kind == k for log in logs) for k in ("episode", "calibration")}
    lines.append(
        f"Learned by clothsep learn (clothsep {version}) on {Path(base.path).name} "
        f"(sha256 {base_sha256}) from {len(logs)} logs ({kinds['episode']} episode, "
        f"{kinds['calibration']} calibration): {total.grasp_samples} grasp samples and "
        f"{total.observation_samples} observation samples added, "
        f"{sum(total.grasp_apart.values())} grasp and "
        f"{sum(total.observe_apart.values())} observation samples set apart."
    )
    for log in logs:
        t = log.tally
        lines.append(
            f"- log sha256 {log.sha256} {log.path.name} ({log.kind}): "
            f"grasp +{t.grasp_samples}, observe +{t.observation_samples}, set apart "
            f"{sum(t.grasp_apart.values())} grasp / {sum(t.observe_apart.values())} observation"
        )
    for name, table in sorted(total.grasp.items()):
        lines.append(f"- added grasp[{name}]: {_flow(table)}")
    for area, table in sorted(total.observe.items()):
        lines.append(f"- added observe[{area}]: {_flow(table)}")
    return "\n".join(lines)


def learned_document(
    base_raw: Mapping[str, Any],
    base: Statistics,
    total: Tally,
    provenance_text: str,
    prior_weight: int | None = None,
) -> dict[str, Any]:
    """The learned statistics file as data (``base_raw``: the base file as loaded;
    ``prior_weight``: trials one row of a base table not in counts stands for)."""
    doc = {k: copy.deepcopy(v) for k, v in base_raw.items() if k not in ("grasp", "observe")}
    doc["provenance"] = provenance_text
    doc["grasp"] = {
        a.name: _learned_table(base_raw["grasp"][a.name], total.grasp.get(a.name), prior_weight)
        for a in base.actions
    }
    doc["observe"] = {
        area: _learned_table(base_raw["observe"][area], total.observe.get(area), prior_weight)
        for area in base.observe
    }
    ordered = ("format", "count_cap", "name", "provenance")
    return {**{k: doc[k] for k in ordered if k in doc}, **doc}
