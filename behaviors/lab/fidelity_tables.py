"""The fidelity bench's tables: the twin's Table I (action 9) and Table II beside the paper's.

Pure arithmetic on trial records (:class:`FidelityRecord`), no physics.
A *row* is what the paper prints as a column: the garments present; its
*cells* are the rates of each outcome (garments taken, or seen), bucketed
0, 1, 2, 3, >3.  Every cell carries its count, the twin's rate, the Wilson
95 % interval and the paper's value; a cell *matches* when the paper's value
lies inside the interval or within :data:`MATCH_PP` percentage points of the
twin's rate.  A row's distance is the total variation between the twin's and
the paper's distributions (half the sum of the absolute differences, 0..1).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from behaviors.lab.stats import wilson_percent

#: A cell matches the paper within this many percentage points of the twin's rate.
MATCH_PP = 10.0
#: Buckets: 0, 1, 2, 3 and 4 meaning ">3".
N_BUCKETS = 5
LABELS = ("0", "1", "2", "3", ">3")
#: Action 9's rows the goal is on (present 1, 2, 3) and Table II's (every row).
GOAL_GRASP_ROWS = (1, 2, 3)
GOAL_OBSERVE_ROWS = (0, 1, 2, 3, 4)
#: The paper's premise: a remove on a pile of two takes two or more this often (at least).
REMOVE_TWO_GOAL = 0.25


def bucket(n: int) -> int:
    """0..3 as they are, 4 and more as 4 (">3")."""
    return min(int(n), N_BUCKETS - 1)


@dataclass(frozen=True)
class Cell:
    """One outcome of one row.

    Attributes:
        count: trials (or frames) with this outcome.
        rate_percent: ``count`` over the row's trials, %.
        low_percent, high_percent: Wilson 95 % interval, %.
        paper_percent: the paper's value, %.
    """

    count: int
    rate_percent: float
    low_percent: float
    high_percent: float
    paper_percent: float

    @property
    def matches(self) -> bool:
        """The paper's value inside the interval, or within MATCH_PP of the rate."""
        inside = self.low_percent - 1e-9 <= self.paper_percent <= self.high_percent + 1e-9
        return inside or abs(self.paper_percent - self.rate_percent) <= MATCH_PP + 1e-9


@dataclass(frozen=True)
class Row:
    """One row: ``present`` garments (bucketed), its cells and its distance to the paper.

    Attributes:
        present: 0..4 (4 = ">3").
        trials: samples in the row.
        cells: one per outcome bucket 0..4.
        distance: total variation to the paper's row, 0..1 (None with no trials).
    """

    present: int
    trials: int
    cells: tuple[Cell, ...]
    distance: float | None

    @property
    def matches(self) -> bool:
        """Every cell matches (and the row has trials)."""
        return self.trials > 0 and all(c.matches for c in self.cells)


def table_rows(
    samples: Sequence[tuple[int, int]], paper: Mapping[int, Sequence[float]]
) -> tuple[Row, ...]:
    """Rows for the ``paper``'s present buckets from ``(present, outcome)`` samples.

    ``paper``: present bucket → its five percentages (outcome 0..>3).
    """
    rows = []
    for present, paper_row in sorted(paper.items()):
        outcomes = [bucket(o) for p, o in samples if bucket(p) == present]
        n = len(outcomes)
        cells = []
        for k in range(N_BUCKETS):
            count = outcomes.count(k)
            low, high = wilson_percent(count, n)
            rate = 100.0 * count / n if n else 0.0
            cells.append(Cell(count, rate, low, high, float(paper_row[k])))
        distance = (
            0.5 * sum(abs(c.rate_percent - c.paper_percent) for c in cells) / 100.0 if n else None
        )
        rows.append(Row(present, n, tuple(cells), distance))
    return tuple(rows)


def correct_rate(row: Row) -> Cell:
    """The row's diagonal cell (seen = present)."""
    return row.cells[row.present]


def rows_to_json(rows: Sequence[Row]) -> list[dict[str, Any]]:
    """JSON-ready rows."""
    return [
        {
            "present": LABELS[r.present],
            "trials": r.trials,
            "distance": None if r.distance is None else round(r.distance, 4),
            "matches": r.matches,
            "cells": [
                {
                    "outcome": LABELS[k],
                    "count": c.count,
                    "percent": round(c.rate_percent, 1),
                    "interval": [round(c.low_percent, 1), round(c.high_percent, 1)],
                    "paper_percent": c.paper_percent,
                    "matches": c.matches,
                }
                for k, c in enumerate(r.cells)
            ],
        }
        for r in rows
    ]


def render_rows(title: str, outcome: str, rows: Sequence[Row]) -> list[str]:
    """Text lines: per row, the twin's count and rate [interval] beside the paper's value."""
    lines = [title, f"  present  n    {outcome}: twin % [95 % interval] (paper %)  TV   match"]
    for r in rows:
        cells = "  ".join(
            f"{LABELS[k]}: {c.count:>2} {c.rate_percent:5.1f} [{c.low_percent:4.1f}-"
            f"{c.high_percent:5.1f}] ({c.paper_percent:g})" + ("" if c.matches else " *")
            for k, c in enumerate(r.cells)
        )
        tv = "  -  " if r.distance is None else f"{r.distance:.2f}"
        lines.append(f"  {LABELS[r.present]:>7}  {r.trials:<3}  {cells}  {tv}  {r.matches}")
    lines.append("  (* the paper's value lies outside the interval and more than 10 points away)")
    return lines
