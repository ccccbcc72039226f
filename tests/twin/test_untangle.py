"""Undoing crossings: two sheets, one pushed through the other in places (no physics)."""

from __future__ import annotations

import numpy as np

from twin.penetration import crossing_depth, max_penetration
from twin.untangle import CLEARANCE_M, untangle

N = 6


def _sheet(z: float, shift: float = 0.0) -> np.ndarray:
    xs, ys = np.meshgrid(np.linspace(0, 0.15, N) + shift, np.linspace(0, 0.15, N))
    return np.stack([xs.ravel(), ys.ravel(), np.full(N * N, z)], axis=1)


def test_nodes_pushed_through_the_sheet_below_come_back_above_it() -> None:
    lower, upper = _sheet(0.010), _sheet(0.020, shift=0.013)
    upper[[14, 15, 21]] -= [0, 0, 0.014]  # three nodes of the upper sheet 4 mm through it
    assert crossing_depth(upper, lower, N) > 0.003
    (low, up), moves = untangle([lower, upper], N)
    assert max_penetration([low, up], N) == 0.0
    assert moves >= 3
    assert np.allclose(low, lower)  # the sheet that was pierced keeps its place
    moved = np.flatnonzero(np.any(up != upper, axis=1))
    assert set(moved) == {14, 15, 21}  # only the intruders move
    assert np.all(up[moved, 2] >= 0.010 + CLEARANCE_M - 1e-9)  # above the lower sheet again
    assert np.allclose(up[moved, :2], upper[moved, :2])  # straight back up, not sideways


def test_garments_that_do_not_cross_are_left_alone() -> None:
    sheets = [_sheet(0.010), _sheet(0.020, shift=0.01)]
    again, moves = untangle(sheets, N)
    assert moves == 0 and all(np.array_equal(a, b) for a, b in zip(again, sheets, strict=True))
