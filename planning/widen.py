"""Widen a statistics file to a larger count cap: a prior for piles past its ``>K``.

A file measured with count cap ``K`` (``models/twin.yaml``: K = 3) says nothing
about piles of ``K + 3`` garments, yet its ``>K`` row (piles of ``K + 1`` and
more) says what a grasp or a view does to a pile larger than ``K``.  The
widened file (count cap ``K'`` > ``K``, probability tables of ``(K' + 2)²``)
keeps rows ``0..K`` as they are and gives every row from ``K + 1`` up to
``>K'`` the ``>K`` row, read as follows:

- grasp ``P(k taken | n)``: ``k = 0..K`` keep their probabilities; ``>K``
  taken is read as *all* ``n`` taken (a grasp that took more than ``K`` of a
  pile of ``K + 1`` or ``K + 2`` took it whole);
- observe ``P(j seen | n)``: ``j = 0..K`` keep theirs; ``>K`` seen is read as
  ``n`` seen; in rows ``0..K``, ``>K`` seen becomes ``K + 1`` seen.

These are assumptions, not measurements (each table's ``source`` says so):
the file is a prior for ``clothsep learn --prior-weight N``, whose logs
replace it where they hold trials.  ``>K'`` is ``K' + 1`` or ``K' + 2``
garments, equally likely, as in :mod:`planning.synthetic`; the start belief is
the default; discount, rewards and smoothing are the source's.
"""

from __future__ import annotations

import dataclasses
import hashlib
from pathlib import Path
from typing import Any

import numpy as np

from planning.clothes_actions import PAPER_ACTIONS
from planning.errors import PlanningInputError
from planning.statistics import FORMAT, MAX_COUNT_CAP, Statistics, read_statistics


def _widen_rows(table: np.ndarray, old_cap: int, cap: int) -> list[list[float]]:
    """``table`` (K+2, K+2) probabilities → (cap+2, cap+2), ``>K`` read as ``n``."""
    size = cap + 2
    top = old_cap + 1
    rows = []
    for n in range(size):
        source = table[min(n, top)]
        row = [0.0] * size
        row[: old_cap + 1] = [float(p) for p in source[: old_cap + 1]]
        row[max(n, top)] += float(source[top])
        rows.append(row)
    return rows


def widen_statistics(path: str | Path, cap: int) -> dict[str, Any]:
    """The content of ``path``'s statistics widened to count cap ``cap`` (module doc).

    Raises:
        PlanningInputError: ``cap`` not above the file's cap or above
            :data:`~planning.statistics.MAX_COUNT_CAP`, or the file's actions are not
            the paper's 22 (the widened file names them ``paper``).
    """
    stats: Statistics = read_statistics(path)
    if not stats.count_cap < cap <= MAX_COUNT_CAP:
        raise PlanningInputError(
            f"model widen: --count-cap: expected {stats.count_cap + 1} to {MAX_COUNT_CAP} "
            f"(above {path}'s count_cap {stats.count_cap}), got {cap}"
        )
    if tuple(a.name for a in stats.actions) != tuple(a.name for a in PAPER_ACTIONS):
        raise PlanningInputError(f"{path}: actions: expected the paper's 22, to widen")
    digest = hashlib.sha256(Path(path).read_bytes()).hexdigest()
    name = Path(path).name
    old = stats.count_cap
    source = (
        f"widened from {name} (sha256 {digest[:16]}) by planning.widen: rows 0..{old} "
        f"are its rows, rows {old + 1}..>{cap} its >{old} row, >{old} read as all"
    )

    def table(probabilities: np.ndarray) -> dict[str, Any]:
        rows = _widen_rows(probabilities, old, cap)
        return {"units": "probability", "source": source, "trials": None, "table": rows}

    return {
        "format": FORMAT,
        "count_cap": cap,
        "name": f"{stats.name}-widened-k{cap}",
        "provenance": (
            f"{stats.name} ({name}, sha256 {digest}), count cap {old}, widened to "
            f"{cap} (planning.widen): an assumption for piles past {old}, not a "
            f"measurement. Its provenance: {stats.provenance}"
        ),
        "discount": stats.discount,
        "rewards": dataclasses.asdict(stats.rewards),
        "more_than_cap": {cap + 1: 0.5, cap + 2: 0.5},
        "smoothing": {"alpha": stats.smoothing_alpha},
        "actions": "paper",
        "grasp": {
            spec.name: table(t.probabilities)
            for spec, t in zip(stats.actions, stats.grasp, strict=True)
        },
        "observe": {area: table(t.probabilities) for area, t in stats.observe.items()},
    }
