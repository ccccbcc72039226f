"""Ground truth: where the garments are.  For scoring and calibration only.

The planner never reads this; the behaviour tree may hand it to a scorer.
A garment is in the basket when at least half its nodes are inside the
basket volume; otherwise its nodes' centroid decides: over the table top
(within ``TABLE_EXTENT``, not fallen below it) →
left if y > 0, right otherwise (the table is split at y = 0); anywhere else →
elsewhere (dropped off the table).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from twin import layout

#: A garment with at least this fraction of its nodes inside the basket is in it
#: (a garment larger than the basket folds in and may drape over a wall).
BASKET_FRACTION = 0.5


@dataclass(frozen=True)
class GroundTruth:
    """Garment indices (config order) per place.

    Attributes:
        left, right: on the table's left / right half.
        basket: in the basket.
        elsewhere: off the table (on the floor).
        carried: carried by the last grasp: held by the hand, or lifted clear of the
            table with what it holds, at the end of the lift.
    """

    left: tuple[int, ...]
    right: tuple[int, ...]
    basket: tuple[int, ...]
    elsewhere: tuple[int, ...]
    carried: tuple[int, ...]

    @property
    def counts(self) -> tuple[int, int]:
        """(n_left, n_right): the POMDP state before bucketing."""
        return len(self.left), len(self.right)


def place_of(nodes: NDArray[np.float64]) -> str:
    """'left', 'right', 'basket' or 'elsewhere' for one garment's (N, 3) nodes."""
    centre = nodes.mean(axis=0)
    in_basket = np.mean([layout.BASKET.contains(p) for p in nodes])
    if in_basket >= BASKET_FRACTION:
        return "basket"
    x0, x1, y0, y1 = layout.TABLE_EXTENT
    on_table = x0 <= centre[0] <= x1 and y0 <= centre[1] <= y1
    if on_table and centre[2] > layout.TABLE_TOP_Z - 0.05:
        return "left" if centre[1] > 0 else "right"
    return "elsewhere"


def ground_truth(nodes: Sequence[NDArray[np.float64]], carried: Sequence[int]) -> GroundTruth:
    """Ground truth from every garment's node positions and the last grasp's carried set."""
    places: dict[str, list[int]] = {"left": [], "right": [], "basket": [], "elsewhere": []}
    for index, pts in enumerate(nodes):
        places[place_of(pts)].append(index)
    return GroundTruth(
        left=tuple(places["left"]),
        right=tuple(places["right"]),
        basket=tuple(places["basket"]),
        elsewhere=tuple(places["elsewhere"]),
        carried=tuple(carried),
    )
