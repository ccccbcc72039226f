"""Confusion matrices in the POMDP's buckets, and per-row accuracy, on hand-made counts."""

from __future__ import annotations

import numpy as np
import pytest

from behaviors.lab.confusion import confusion, row_accuracy


def test_counts_are_bucketed_rows_truth_columns_seen() -> None:
    pairs = [(0, 0), (1, 1), (1, 2), (2, 1), (3, 3), (4, 3), (5, 4), (6, 9), (6, 6)]
    table = confusion(pairs)
    expected = np.zeros((5, 5), dtype=np.int64)
    expected[0, 0] = 1
    expected[1, 1] = expected[1, 2] = expected[2, 1] = expected[3, 3] = 1
    expected[4, 3] = 1  # 4 present, 3 seen
    expected[4, 4] = 3  # 5 → >3 seen as 4; 6 seen as 9 and as 6: all ">3"
    np.testing.assert_array_equal(table, expected)
    assert table.sum() == len(pairs)


def test_row_accuracy_is_the_diagonal_over_the_row_with_its_interval() -> None:
    table = confusion([(2, 2)] * 3 + [(2, 1)] + [(4, 4)] * 5 + [(4, 2)] * 5)
    rows = row_accuracy(table)
    assert [r.label for r in rows] == ["0", "1", "2", "3", ">3"]
    assert (rows[2].right, rows[2].total, rows[2].share) == (3, 4, 0.75)
    assert rows[2].low == pytest.approx(0.301, abs=1e-3)  # Wilson 95 %
    assert rows[2].high == pytest.approx(0.954, abs=1e-3)
    assert (rows[4].right, rows[4].total, rows[4].share) == (5, 10, 0.5)
    assert rows[0].total == 0 and rows[0].share is None and (rows[0].low, rows[0].high) == (0, 1)


def test_a_negative_count_is_refused() -> None:
    with pytest.raises(ValueError, match="a garment count is >= 0"):
        confusion([(1, -1)])
