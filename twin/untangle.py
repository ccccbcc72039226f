"""Undoing cloth-through-cloth crossings the solver leaves behind.

PyBullet's deformable world keeps cloth apart by node-against-face contact
only: an edge of one garment can end up through another garment (a node
pushed through by the garments around it while a third is pulled out of the
pile), and the solver never undoes it — the two then move as one.  Measured
(scratch runs, 16 fresh piles of three): taking the top garment off left the
other two crossed by more than 2 mm in 11 of 16 piles (6 of 16 with four
physics substeps instead of two, at twice the cost).

:func:`untangle` moves each crossing edge's *intruding* node — the end
nearer the pierced triangle's plane, the one that went through — back to
the other side, ``CLEARANCE_M`` beyond the plane, and repeats until no
crossing is left (at most ``MAX_ROUNDS`` rounds).  The twin applies it to
cloth at rest, after every action's settle: where a garment lies is still
decided by the physics; only what cloth cannot do — pass through cloth —
is taken back.  A node is moved by at most a few millimetres (the depth of
its crossing plus the clearance).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray

from twin.penetration import Crossings, crossings

#: How far beyond the pierced cloth an intruding node is put back, metres (the
#: collision margin, so that the solver's contact holds it there).
CLEARANCE_M = 0.006
MAX_ROUNDS = 6


def untangle(
    nodes: Sequence[NDArray[np.float64]], n: int, clearance_m: float = CLEARANCE_M
) -> tuple[list[NDArray[np.float64]], int]:
    """Garments' node positions with their crossings undone, and how many node moves it took.

    ``nodes``: per garment (n*n, 3) positions, metres; returned as new arrays
    (the inputs are not changed).
    """
    out = [np.array(p, dtype=np.float64) for p in nodes]
    moves = 0
    for _ in range(MAX_ROUNDS):
        moved = 0
        for a in range(len(out)):
            for b in range(a + 1, len(out)):
                moved += _push_back_pair(out, a, b, n, clearance_m)
        moves += moved
        if moved == 0:
            break
    return out, moves


def _push_back_pair(
    out: list[NDArray[np.float64]], a: int, b: int, n: int, clearance_m: float
) -> int:
    """Undo one pair's crossings one way (in place); how many nodes moved.

    A node pushed through a sheet also makes the sheet's edges cross its own
    bent triangles, shallower: only the deeper way is undone in a round (undoing
    both at once moves the pierced sheet too, and the two fight).
    """
    a_in_b, b_in_a = crossings(out[a], out[b], n), crossings(out[b], out[a], n)
    deep_a = float(a_in_b.depth.max()) if a_in_b.depth.size else 0.0
    deep_b = float(b_in_a.depth.max()) if b_in_a.depth.size else 0.0
    if deep_a == deep_b == 0.0:
        return 0
    if deep_a >= deep_b:
        return _push_back(out[a], a_in_b, clearance_m)
    return _push_back(out[b], b_in_a, clearance_m)


def _push_back(nodes_a: NDArray[np.float64], found: Crossings, clearance_m: float) -> int:
    """Move A's intruding nodes (of ``found``: A through B) back (in place); how many."""
    first_nearer = np.abs(found.dist0) <= np.abs(found.dist1)
    node = np.where(first_nearer, found.node0, found.node1)
    dist = np.where(first_nearer, found.dist0, found.dist1)
    node, index = np.unique(node, return_index=True)  # a node is moved once per round
    dist, normal = dist[index], found.normal[index]
    nodes_a[node] -= (dist + np.sign(dist) * clearance_m)[:, None] * normal
    return int(node.size)
