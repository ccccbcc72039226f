"""Ground truth: where the garments are.  For scoring and calibration only.

The planner never reads this; the behaviour tree may hand it to a scorer.
A garment's place is where most of its nodes are, using the same rectangles
perception uses (twin/layout.py):

- *basket*: at least ``MAJORITY`` of its nodes inside the basket volume;
- *left* / *right*: at least ``MAJORITY`` of its nodes over that area (its
  rectangle on the table top, and not fallen below it);
- *stray*: neither, but some node still over the table top (a garment
  straddling the border between the areas without a majority in either, or
  hanging over the table's edge): it is on the table, yet in no area, and is
  scored as such, never counted in an area;
- *elsewhere*: off the table and out of the basket (lost: on the floor).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from perception.frame import AreaBounds
from twin import layout

#: A garment is in a place when at least this fraction of its nodes is there.
MAJORITY = 0.5
#: Nodes lower than this below the table top have fallen off it, metres.
FALLEN_BELOW_M = 0.05


@dataclass(frozen=True)
class GroundTruth:
    """Garment indices (config order) per place.

    Attributes:
        left, right: in the left / right area.
        basket: in the basket.
        stray: on the table top but in neither area (no majority in one).
        elsewhere: off the table, not in the basket (lost).
        carried: carried by the last grasp: held by the hand, or lifted clear of the
            table with what it holds, at the end of the lift.
    """

    left: tuple[int, ...]
    right: tuple[int, ...]
    basket: tuple[int, ...]
    elsewhere: tuple[int, ...]
    carried: tuple[int, ...]
    stray: tuple[int, ...] = ()

    @property
    def counts(self) -> tuple[int, int]:
        """(n_left, n_right): the POMDP state before bucketing."""
        return len(self.left), len(self.right)


def _over(nodes: NDArray[np.float64], area: AreaBounds) -> NDArray[np.bool_]:
    x, y, z = nodes[:, 0], nodes[:, 1], nodes[:, 2]
    return (
        (area.x_min <= x)
        & (x <= area.x_max)
        & (area.y_min <= y)
        & (y <= area.y_max)
        & (z > layout.TABLE_TOP_Z - FALLEN_BELOW_M)
    )


def in_basket(nodes: NDArray[np.float64]) -> NDArray[np.bool_]:
    """(N,) which of the (N, 3) nodes lie inside the basket volume."""
    b = layout.BASKET
    x, y, z = nodes[:, 0], nodes[:, 1], nodes[:, 2]
    return (
        (b.x_min <= x)
        & (x <= b.x_max)
        & (b.y_min <= y)
        & (y <= b.y_max)
        & (b.floor_z - 0.05 <= z)
        & (z <= b.floor_z + b.wall_height)
    )


def area_fractions(nodes: NDArray[np.float64]) -> dict[str, float]:
    """Fraction of one garment's (N, 3) nodes over each area and in the basket."""
    return {
        "left": float(_over(nodes, layout.LEFT_AREA).mean()),
        "right": float(_over(nodes, layout.RIGHT_AREA).mean()),
        "basket": float(in_basket(nodes).mean()),
    }


def place_of(nodes: NDArray[np.float64]) -> str:
    """'left', 'right', 'basket', 'stray' or 'elsewhere' for one garment's (N, 3) nodes."""
    share = area_fractions(nodes)
    if share["basket"] >= MAJORITY:
        return "basket"
    if share["left"] >= MAJORITY and share["left"] >= share["right"]:
        return "left"
    if share["right"] >= MAJORITY:
        return "right"
    x0, x1, y0, y1 = layout.TABLE_EXTENT
    x, y, z = nodes[:, 0], nodes[:, 1], nodes[:, 2]
    over = (x0 <= x) & (x <= x1) & (y0 <= y) & (y <= y1) & (z > -FALLEN_BELOW_M)
    return "stray" if bool(over.any()) else "elsewhere"


def wholly_inside(nodes: NDArray[np.float64], place: str) -> bool:
    """Do all of a garment's (N, 3) nodes lie in ``place`` ('left', 'right', 'basket')?"""
    if place == "basket":
        return bool(in_basket(nodes).all())
    area = layout.LEFT_AREA if place == "left" else layout.RIGHT_AREA
    return bool(_over(nodes, area).all())


def ground_truth(nodes: Sequence[NDArray[np.float64]], carried: Sequence[int]) -> GroundTruth:
    """Ground truth from every garment's node positions and the last grasp's carried set."""
    places: dict[str, list[int]] = {
        "left": [],
        "right": [],
        "basket": [],
        "stray": [],
        "elsewhere": [],
    }
    for index, pts in enumerate(nodes):
        places[place_of(pts)].append(index)
    return GroundTruth(
        left=tuple(places["left"]),
        right=tuple(places["right"]),
        basket=tuple(places["basket"]),
        elsewhere=tuple(places["elsewhere"]),
        carried=tuple(carried),
        stray=tuple(places["stray"]),
    )
