"""Confusion matrices of garment counts in the POMDP's buckets (0, 1, 2, 3, >3; or 0 … K, >K).

A *sample* is one table area in one frame: a true count (garments present,
or garments visible) and the count perception saw.  Both are bucketed as the
executive buckets an observation (:func:`behaviors.executive.task.bucket`:
4 or more is ``>3``).  Rows are the truth, columns what was seen, as in the
paper's Table II read row by row (its printed table has them the other way
round: ``models/paper.yaml``).  A row's *accuracy* is the share of its
samples seen in the right bucket.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from behaviors.lab.stats import wilson
from planning.buckets import PAPER_BUCKETS, CountBuckets


def confusion(
    pairs: Iterable[tuple[int, int]], buckets: CountBuckets = PAPER_BUCKETS
) -> NDArray[np.int64]:
    """``(K + 2, K + 2)`` counts (``(5, 5)`` for the paper's K = 3): entry ``[t, s]`` =
    samples with truth bucket ``t`` seen as bucket ``s``.

    Args:
        pairs: ``(true count, seen count)`` per sample, raw counts (0, 1, 2, …).
        buckets: the count cap's buckets.

    Raises:
        ValueError: a negative count .
    """
    table = np.zeros((buckets.size, buckets.size), dtype=np.int64)
    for truth, seen in pairs:
        table[buckets.bucket(truth), buckets.bucket(seen)] += 1
    return table


@dataclass(frozen=True)
class RowAccuracy:
    """One row's share seen right.

    Attributes:
        label: the row's bucket (``"0"`` … ``">3"``).
        right: samples seen in the right bucket.
        total: samples in the row.
        low, high: Wilson 95 % interval of the share, 0..1 (0, 1 when the row is empty).
    """

    label: str
    right: int
    total: int
    low: float
    high: float

    @property
    def share(self) -> float | None:
        """``right / total``, 0..1; ``None`` for an empty row."""
        return self.right / self.total if self.total else None


def row_accuracy(
    table: NDArray[np.int64], buckets: CountBuckets = PAPER_BUCKETS
) -> tuple[RowAccuracy, ...]:
    """Per row of a ``(K + 2, K + 2)`` confusion table: the diagonal over the row's total."""
    rows = []
    for i, label in enumerate(buckets.labels):
        right, total = int(table[i, i]), int(table[i].sum())
        low, high = wilson(right, total)
        rows.append(RowAccuracy(label, right, total, low, high))
    return tuple(rows)
