"""How far garments have passed through each other: mesh-intersection depth.

Two garments *interpenetrate* when an edge of one garment's mesh crosses a
triangle of the other's: cloth pierced by cloth, which the solver does not
undo, so the two then tend to move together.  The *depth* of one crossing is
the shorter of the two distances from the edge's end nodes to the pierced
triangle's plane (how far the node that went through lies beyond the cloth);
a pair's penetration is its deepest crossing.  Garments lying on each other
without crossing have depth 0, whatever their distance.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from numpy.typing import NDArray


@lru_cache(maxsize=8)
def grid_topology(n: int) -> tuple[NDArray[np.int64], NDArray[np.int64]]:
    """(E, 2) edges and (T, 3) triangles of the ``n x n`` grid mesh (twin/cloth_mesh.py)."""
    edges: list[tuple[int, int]] = []
    triangles: list[tuple[int, int, int]] = []
    for j in range(n):
        for i in range(n):
            a = j * n + i
            if i + 1 < n:
                edges.append((a, a + 1))
            if j + 1 < n:
                edges.append((a, a + n))
            if i + 1 < n and j + 1 < n:
                edges.append((a, a + n + 1))
                triangles.append((a, a + 1, a + n + 1))
                triangles.append((a, a + n + 1, a + n))
    return np.array(edges, dtype=np.int64), np.array(triangles, dtype=np.int64)


@dataclass(frozen=True)
class Crossings:
    """Edges of garment A that pass through triangles of garment B.

    Attributes:
        edge: (K,) each crossing edge's index in ``grid_topology(n)[0]``.
        node0, node1: (K,) A's node ids at each crossing edge's ends.
        dist0, dist1: (K,) their signed distances to the pierced triangle's plane,
            metres (opposite signs).
        normal: (K, 3) the pierced triangle's unit normal.
    """

    edge: NDArray[np.int64]
    node0: NDArray[np.int64]
    node1: NDArray[np.int64]
    dist0: NDArray[np.float64]
    dist1: NDArray[np.float64]
    normal: NDArray[np.float64]

    @property
    def depth(self) -> NDArray[np.float64]:
        """(K,) each crossing's depth: the end node nearer the plane's distance to it, metres."""
        return np.minimum(np.abs(self.dist0), np.abs(self.dist1))


def _none() -> Crossings:
    empty_i = np.zeros(0, dtype=np.int64)
    empty_f = np.zeros(0, dtype=np.float64)
    return Crossings(empty_i, empty_i, empty_i, empty_f, empty_f, np.zeros((0, 3)))


def crossings(nodes_a: NDArray[np.float64], nodes_b: NDArray[np.float64], n: int) -> Crossings:
    """Every crossing of garment A's edges through garment B's triangles.

    ``nodes_a``, ``nodes_b``: (n*n, 3) node positions, metres.
    """
    edges, tris = grid_topology(n)
    p0 = nodes_a[edges[:, 0]]  # (E, 3)
    p1 = nodes_a[edges[:, 1]]
    v0, v1, v2 = (nodes_b[tris[:, k]] for k in range(3))  # (T, 3)
    # cheap rejection: bounding boxes of edges and triangles
    lo_b = np.minimum(np.minimum(v0, v1), v2)
    hi_b = np.maximum(np.maximum(v0, v1), v2)
    lo_a = np.minimum(p0, p1)
    hi_a = np.maximum(p0, p1)
    overlap = np.all(
        (lo_a[:, None, :] <= hi_b[None, :, :]) & (hi_a[:, None, :] >= lo_b[None, :, :]), axis=2
    )
    ei, ti = np.nonzero(overlap)
    if ei.size == 0:
        return _none()
    a0, a1 = p0[ei], p1[ei]
    t0, t1, t2 = v0[ti], v1[ti], v2[ti]
    normal = np.cross(t1 - t0, t2 - t0)
    norm = np.linalg.norm(normal, axis=1)
    ok = norm > 1e-12
    normal = normal / np.where(ok, norm, 1.0)[:, None]
    d0 = np.einsum("ij,ij->i", a0 - t0, normal)
    d1 = np.einsum("ij,ij->i", a1 - t0, normal)
    crosses = ok & (d0 * d1 < 0)
    if not np.any(crosses):
        return _none()
    ei = ei[crosses]
    a0, a1, t0, t1, t2 = a0[crosses], a1[crosses], t0[crosses], t1[crosses], t2[crosses]
    d0, d1, normal = d0[crosses], d1[crosses], normal[crosses]
    s = d0 / (d0 - d1)
    hit = a0 + s[:, None] * (a1 - a0)
    # barycentric test: is the hit point inside the triangle?
    e0, e1, e2 = t1 - t0, t2 - t0, hit - t0
    d00 = np.einsum("ij,ij->i", e0, e0)
    d01 = np.einsum("ij,ij->i", e0, e1)
    d11 = np.einsum("ij,ij->i", e1, e1)
    d20 = np.einsum("ij,ij->i", e2, e0)
    d21 = np.einsum("ij,ij->i", e2, e1)
    denom = d00 * d11 - d01 * d01
    denom = np.where(np.abs(denom) < 1e-18, 1e-18, denom)
    v = (d11 * d20 - d01 * d21) / denom
    w = (d00 * d21 - d01 * d20) / denom
    inside = (v >= 0) & (w >= 0) & (v + w <= 1)
    crossing = ei[inside]
    ids = edges[crossing]
    return Crossings(crossing, ids[:, 0], ids[:, 1], d0[inside], d1[inside], normal[inside])


def crossing_depth(nodes_a: NDArray[np.float64], nodes_b: NDArray[np.float64], n: int) -> float:
    """Deepest crossing of garment A's edges through garment B's triangles, metres (0: none).

    ``nodes_a``, ``nodes_b``: (n*n, 3) node positions, metres.
    """
    found = crossings(nodes_a, nodes_b, n)
    return float(found.depth.max()) if found.depth.size else 0.0


def max_penetration(nodes: Sequence[NDArray[np.float64]], n: int) -> float:
    """Deepest crossing between any two garments (both directions), metres."""
    deepest = 0.0
    for i in range(len(nodes)):
        for j in range(len(nodes)):
            if i != j:
                deepest = max(deepest, crossing_depth(nodes[i], nodes[j], n))
    return deepest
