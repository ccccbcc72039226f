"""A garment hidden under the visible cloth of an area, from how high that cloth stands.

Colour and depth steps (:mod:`perception.garments`, :mod:`perception.layers`)
count only garments that show: one lying wholly under another is not seen at
all, so a pile of two in total occlusion is counted as one.  But the cloth on
top stands higher where something lies under it.  A lone garment lies mostly
flat on the table, its folds standing up in places: over most of its area it
is one layer high.  A garment spread over another is lifted over most of its
area by the one under it.  So an area's visible cloth tells of a hidden
garment by a low quantile of its height above the table (the height that
``quantile`` of its pixels stand at or below; a fold raises only a few): one
lies hidden if that height is above ``base_m``.

Measured on the kept frames of the laundry world's calibration (the Kinect v1
camera model, whose depth levels at the table's range lie 2.3 mm apart): the
40 % height of a lone garment's cloth lay at the 5, 7 or 9 mm level in 203 of
211 frames, that of a garment over a hidden one at 12 mm or higher in 67 of
91.  ``base_m`` = 11 mm lies between those levels.  Fitted on the seed-12
calibration's 440 frames, checked on the seed-13 calibration's 343
(docs/perception.md, *Hidden garments*).

What this gets wrong: a lone garment heaped on itself (dropped in a bundle)
stands as high as two and is counted as two; and it says one garment, never
how many: reading a garment per further layer of height counted a heap of
three the robot had carried as more than three in a third of the frames (a
heap stands higher each time it is dropped), so the count adds at most one,
and only where few garments are seen (``CountParams.hidden_max_seen``).  The
POMDP's observation table, calibrated with this count, holds these rates.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray


def stands_on_hidden_cloth(
    heights: NDArray[np.float32], mask: NDArray[np.bool_], quantile: float, base_m: float
) -> bool:
    """Whether the cloth of ``mask`` stands high enough to hide a garment under it.

    Args:
        heights: ``(H, W)`` metres above the table; NaN where the camera has no return.
        mask: ``(H, W)`` the area's visible cloth.
        quantile: in (0, 1): the share of the cloth's pixels whose height is compared.
        base_m: the most that quantile of one layer of cloth stands, metres.

    Returns:
        False when the mask holds no cloth with a depth return.
    """
    values = heights[mask]
    values = values[np.isfinite(values)]
    if values.size == 0:
        return False
    return float(np.quantile(values.astype(np.float64), quantile)) > base_m
