"""The paper's count: "a simple colour histogram algorithm" (perception mode ``colour-histogram``).

Monsó, Alenyà & Torras (IROS 2012) counted the garments in an area with a
colour histogram.  This is that count on the project's colour classes
(:func:`perception.garments.colour_classes`: the peaks of the circular hue
histogram of all the cloth in view, and the achromatic pixels binned by how
light they are, ``CountParams.histogram_value_cuts``: black, grey, white;
with no cuts one achromatic class): an area counts one garment per colour
class whose pixels in it cover at least
``CountParams.min_area_m2`` of table (as a number of ``stride``-grid pixels,
:func:`perception.garments.min_component_pixels`).  Nothing else: no
connected components, no depth split, no garment followed across a border.
So it errs as the paper's robot did:

- two garments of one colour class count once, wherever they lie in the area;
- a garment of two colours (stripes, a print, a contrasting collar) counts
  once per colour that shows ``min_area_m2``;
- a garment across the border between the areas counts in both areas when
  each shows ``min_area_m2`` of it;
- a hidden garment, or one showing less than ``min_area_m2``, is not seen.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray

from perception.garments import ColourClasses, split_achromatic


def class_pixels(
    classes: ColourClasses, region: NDArray[np.bool_], value_cuts: Sequence[int] = ()
) -> NDArray[np.int64]:
    """Grid pixels of each colour class in ``region`` (``(H, W)`` bool, full resolution;
    sampled on the classes' grid).

    Returns:
        ``(1 + n_hues + len(value_cuts),)``: index 0 the achromatic pixels at least as
        light as the last cut (all of them without cuts), ``k`` the k-th hue class,
        then one bin per cut for the achromatic pixels darker than it (and lighter
        than the cut before): with cuts ``(65, 155)``, black then grey.
    """
    split = split_achromatic(classes, value_cuts)
    s = split.stride
    labels = split.labels[region[::s, ::s]].astype(np.int64)
    out: NDArray[np.int64] = np.bincount(labels[labels >= 0], minlength=split.n_classes)
    return out


def count_colour_histogram(
    classes: ColourClasses,
    regions: Sequence[NDArray[np.bool_]],
    min_pixels: float,
    value_cuts: Sequence[int] = (),
) -> tuple[int, ...]:
    """Garments seen in each region: the colour classes with at least ``min_pixels`` there.

    Args:
        classes: colour classes of the cloth pixels on the ``stride`` grid.
        regions: ``(H, W)`` bool full-resolution masks (the areas' cloth, …);
            each is counted on its own.
        min_pixels: ``CountParams.min_area_m2`` in ``stride``-grid pixels.
        value_cuts: ``CountParams.histogram_value_cuts`` (empty: one achromatic class).

    Returns:
        ``(len(regions),)`` raw counts (not capped).
    """
    split = split_achromatic(classes, value_cuts)
    counts = []
    for region in regions:
        pixels = class_pixels(split, region)
        counts.append(int(np.count_nonzero((pixels >= min_pixels) & (pixels > 0))))
    return tuple(counts)
