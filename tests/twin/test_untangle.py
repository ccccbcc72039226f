"""Undoing cloth-through-cloth crossings (twin/untangle.py), on known geometry."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from twin.penetration import crossing_depth
from twin.untangle import untangle

N = 8
CLEARANCE_M = 0.006


def _sheet(size_m: float, origin: tuple[float, float, float]) -> NDArray[np.float64]:
    """A flat N x N grid sheet, row-major like twin/cloth_mesh.py, corner at ``origin``."""
    xs = np.linspace(0.0, size_m, N)
    x, y = np.meshgrid(xs, xs)
    return np.stack([x.ravel(), y.ravel(), np.zeros(N * N)], axis=1) + np.asarray(origin)


def _flap_through() -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.bool_]]:
    """A small sheet B 8 mm above a large sheet A, with B's corner pushed 12 mm under A."""
    big = _sheet(0.20, (0.0, 0.0, 0.0))
    small = _sheet(0.10, (0.05, 0.05, 0.008))
    corner = (small[:, 0] > 0.10) & (small[:, 1] > 0.10)
    small[corner, 2] = -0.012
    return big, small, corner


def test_a_flap_through_the_other_garment_goes_back_to_its_own_side() -> None:
    big, small, corner = _flap_through()
    assert crossing_depth(small, big, N) > 0.005
    result = untangle(small, big, N, CLEARANCE_M)
    assert result.flaps == 1
    assert result.moved == int(corner.sum())
    assert crossing_depth(result.nodes, big, N) == 0.0
    assert crossing_depth(big, result.nodes, N) == 0.0
    np.testing.assert_allclose(result.nodes[corner, 2], CLEARANCE_M)
    np.testing.assert_array_equal(result.nodes[~corner], small[~corner])


def test_garments_lying_on_each_other_are_left_alone() -> None:
    big = _sheet(0.20, (0.0, 0.0, 0.0))
    small = _sheet(0.10, (0.05, 0.05, 0.008))
    result = untangle(small, big, N, CLEARANCE_M)
    assert (result.flaps, result.moved, result.stuck) == (0, 0, 0)
    np.testing.assert_array_equal(result.nodes, small)


def test_held_nodes_decide_which_piece_stays() -> None:
    big, small, corner = _flap_through()
    held_corner = np.flatnonzero(corner)[:1]
    result = untangle(small, big, N, CLEARANCE_M, fixed_b=held_corner)
    # the hand holds the corner under A: the rest of B is the flap, moved under A
    assert result.flaps == 1
    np.testing.assert_array_equal(result.nodes[corner], small[corner])
    assert np.all(result.nodes[~corner, 2] <= -CLEARANCE_M + 1e-12)
    assert crossing_depth(result.nodes, big, N) == 0.0


def test_a_crossing_that_does_not_cut_the_garment_is_reported_not_moved() -> None:
    big = _sheet(0.20, (0.0, 0.0, 0.0))
    # B overhangs A's edge; a strip of B's nodes just inside A's edge dips under it,
    # so B's cloth passes under A's boundary and back: B stays in one piece
    small = _sheet(0.20, (0.05, 0.05, 0.008))
    strip = (small[:, 0] > 0.16) & (small[:, 0] < 0.20) & (small[:, 1] > 0.16) & (small[:, 1] < 0.2)
    small[strip, 2] = -0.012
    result = untangle(small, big, N, CLEARANCE_M)
    assert result.moved == 0
    assert result.stuck > 0
    np.testing.assert_array_equal(result.nodes, small)
