"""Garment-garment crossing depth on hand-made meshes (no physics)."""

from __future__ import annotations

import numpy as np

from twin.cloth_mesh import grid_vertices
from twin.penetration import crossing_depth, grid_topology, max_penetration

N = 8


def test_grid_topology_matches_the_mesh_file() -> None:
    edges, triangles = grid_topology(N)
    assert triangles.shape == (2 * (N - 1) ** 2, 3)
    # rows, columns and one diagonal per cell
    assert edges.shape == (2 * N * (N - 1) + (N - 1) ** 2, 2)


def test_stacked_garments_do_not_cross() -> None:
    below = grid_vertices(N, 0.2, 0.2)
    above = below + np.array([0.03, 0.01, 0.012])
    assert crossing_depth(above, below, N) == 0.0
    assert max_penetration([below, above], N) == 0.0


def test_a_garment_pushed_through_another_crosses_by_its_depth() -> None:
    flat = grid_vertices(N, 0.2, 0.2)
    other = grid_vertices(N, 0.2, 0.2) + np.array([0.013, 0.011, 0.01])
    sunk = other.copy()
    centre = np.argmin(np.linalg.norm(sunk[:, :2] - sunk[:, :2].mean(axis=0), axis=1))
    sunk[centre, 2] = -0.02  # one node 2 cm through the flat garment
    depth = max_penetration([flat, sunk], N)
    # the edges to the sunk node cross the flat garment with 1 cm on the near side
    assert abs(depth - 0.01) < 1e-9, depth
