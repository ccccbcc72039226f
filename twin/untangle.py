"""Undo cloth-through-cloth crossings: put a flap of one garment back on its own side.

PyBullet's deformable world keeps cloth apart by node-against-face contact
only, so an edge of one garment can pass through another garment's triangle
(twin/penetration.py) and the solver never undoes it: the two then travel as
one, which real cloth cannot do.  Where the crossing cuts garment B in two
along the line where A pierces it (every B edge that crosses that line pierces
A), B's mesh without its crossing edges falls apart into pieces: the largest
is B's *main* part, the others are *flaps* that went through A.  Each flap is
moved back through A, along the normal of the triangles it pierced, to the
side B's main part lies on, one collision margin clear of A's plane.  This is
the flap rule of cloth untangling (Baraff, Witkin & Kass, "Untangling cloth",
SIGGRAPH 2003), restricted to the case where a flap exists.

Crossings whose line does not cut B (it ends at A's edge) leave B whole: they
are reported as not undone, and B is left where it is.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from twin.penetration import crossings, grid_topology

#: A flap goes back only when the normals of the triangles it pierced agree: their
#: mean's length (1: all parallel) at least this.  Where A is folded the flap's way
#: back is no one direction (seen: an average of disagreeing normals sent a flap
#: 12.8 cm the wrong way and a node off at 36 m/s).
MIN_NORMAL_AGREEMENT = 0.7


@dataclass(frozen=True)
class Untangled:
    """What ``untangle`` did to garment B.

    Attributes:
        nodes: (n*n, 3) B's node positions afterwards, metres (B's own when nothing moved).
        flaps: pieces of B moved back through A.
        moved: nodes moved.
        stuck: crossings left as they were (their line does not cut B in two).
    """

    nodes: NDArray[np.float64]
    flaps: int
    moved: int
    stuck: int


def _pieces(n: int, cut: NDArray[np.bool_]) -> NDArray[np.int64]:
    """(n*n,) piece label of each node of the grid mesh with the edges ``cut`` removed."""
    edges, _ = grid_topology(n)
    label = np.arange(n * n)

    def root(i: int) -> int:
        while label[i] != i:
            label[i] = label[label[i]]
            i = int(label[i])
        return i

    for a, b in edges[~cut]:
        ra, rb = root(int(a)), root(int(b))
        if ra != rb:
            label[max(ra, rb)] = min(ra, rb)
    return np.array([root(i) for i in range(n * n)], dtype=np.int64)


def untangle(
    nodes_b: NDArray[np.float64],
    nodes_a: NDArray[np.float64],
    n: int,
    clearance_m: float,
    fixed_b: NDArray[np.int64] | None = None,
    max_shift_m: float = np.inf,
) -> Untangled:
    """Move every flap of garment B that went through garment A back to B's side of A.

    ``nodes_b``, ``nodes_a``: (n*n, 3) node positions, metres.  ``clearance_m``:
    how far on the right side of A's local plane a moved node ends, metres.
    ``fixed_b``: B's nodes that must not move (held by the hand); a piece holding
    any of them counts as B's main part.  ``max_shift_m``: no node moves further
    than this, metres (called once per physics step, a flap goes back over several).
    """
    found = crossings(nodes_b, nodes_a, n)
    if found.node0.size == 0:
        return Untangled(nodes_b, 0, 0, 0)
    cut = np.zeros(len(grid_topology(n)[0]), dtype=bool)
    cut[found.edge] = True
    label = _pieces(n, cut)
    roots, sizes = np.unique(label, return_counts=True)
    if roots.size == 1:
        return Untangled(nodes_b, 0, 0, int(found.node0.size))
    main = int(roots[np.argmax(sizes)])
    if fixed_b is not None and fixed_b.size:
        held = np.unique(label[fixed_b])
        if held.size > 1:  # the hand holds both sides: nothing can be moved
            return Untangled(nodes_b, 0, 0, int(found.node0.size))
        main = int(held[0])
    out = nodes_b.copy()
    flaps = moved = stuck = 0
    for root in roots:
        if root == main:
            continue
        # the crossings between this flap and the main part tell which way is back
        joins = ((label[found.node0] == root) & (label[found.node1] == main)) | (
            (label[found.node1] == root) & (label[found.node0] == main)
        )
        if not np.any(joins):
            stuck += int(np.sum((label[found.node0] == root) | (label[found.node1] == root)))
            continue
        main_dist = np.where(
            label[found.node0[joins]] == main, found.dist0[joins], found.dist1[joins]
        )
        # orient each pierced triangle's normal towards B's main part, then average
        normals = found.normal[joins] * np.sign(main_dist)[:, None]
        normal = normals.mean(axis=0)
        agreement = float(np.linalg.norm(normal))
        if agreement < MIN_NORMAL_AGREEMENT:  # A is folded where the flap pierced it
            stuck += int(np.sum(joins))
            continue
        normal /= agreement
        # where B's crossing edges pierce A: points on A's local plane
        d0, d1 = found.dist0[joins], found.dist1[joins]
        p0, p1 = nodes_b[found.node0[joins]], nodes_b[found.node1[joins]]
        origin = (p0 + (d0 / (d0 - d1))[:, None] * (p1 - p0)).mean(axis=0)
        ids = np.flatnonzero(label == root)
        depth = (nodes_b[ids] - origin) @ normal  # < 0: on the wrong side
        shift = np.clip(clearance_m - depth, 0.0, max_shift_m)
        out[ids] += shift[:, None] * normal
        flaps += 1
        moved += int(ids.size)
    return Untangled(out, flaps, moved, stuck)
