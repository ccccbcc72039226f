"""Which pixels lie in the left area, the right area or off them, and which are garment.

Garment pixels are those higher than a threshold above the table plane.  On
the areas they are :func:`garment_mask`; between and just around the areas
(the *stray region*: the bounding rectangle of both areas grown by a margin,
minus the areas, so the strip of table between two areas that do not meet
belongs to it) they are *stray* cloth (:func:`foreground` gives both).
"""

from __future__ import annotations

from enum import IntEnum

import cv2
import numpy as np
from numpy.typing import NDArray

from perception.frame import AreaBounds, TableGeometry
from perception.params import ForegroundParams


class Area(IntEnum):
    """Pixel labels of :func:`area_labels`."""

    OFF = 0
    LEFT = 1
    RIGHT = 2


AREAS: tuple[Area, Area] = (Area.LEFT, Area.RIGHT)


def area_labels(world: NDArray[np.float32], table: TableGeometry) -> NDArray[np.int8]:
    """``(H, W)`` int8 :class:`Area` of each pixel from its world x, y (NaN → OFF).

    A point in both rectangles (they should not overlap) counts as LEFT.
    """
    return xy_labels(world[..., 0], world[..., 1], table)


def xy_labels(
    x: NDArray[np.floating], y: NDArray[np.floating], table: TableGeometry
) -> NDArray[np.int8]:
    """:class:`Area` of world points given by their x and y arrays (any equal shapes).

    Strided views (``world[..., 0]``) are copied first: eight comparisons on
    contiguous arrays are several times faster than on strided ones.
    """
    x, y = np.ascontiguousarray(x), np.ascontiguousarray(y)
    with np.errstate(invalid="ignore"):
        left = table.left.contains(x, y)  # type: ignore[arg-type]
        right = table.right.contains(x, y)  # type: ignore[arg-type]
    labels = np.zeros(x.shape, dtype=np.int8)
    labels[right] = Area.RIGHT
    labels[left] = Area.LEFT
    return labels


def smooth_heights(heights: NDArray[np.float32], median_px: int) -> NDArray[np.float32]:
    """Median-filtered heights (no return → 0, i.e. the table level, before filtering)."""
    h = np.nan_to_num(heights, nan=0.0).astype(np.float32)
    if median_px > 1:
        h = np.asarray(cv2.medianBlur(h, median_px), dtype=np.float32)
    return h


def _opened(mask: NDArray[np.bool_], open_px: int) -> NDArray[np.bool_]:
    """``mask`` after a morphological opening with an ``open_px`` square (1: unchanged)."""
    if open_px <= 1:
        return mask.copy()
    kernel = np.ones((open_px, open_px), np.uint8)
    out: NDArray[np.bool_] = cv2.morphologyEx(mask.astype(np.uint8), cv2.MORPH_OPEN, kernel) > 0
    return out


def garment_mask(
    heights: NDArray[np.float32], labels: NDArray[np.int8], params: ForegroundParams
) -> NDArray[np.bool_]:
    """``(H, W)`` bool: on an area and higher than ``params.min_height_m`` above the table."""
    h = smooth_heights(heights, params.median_px)
    return _opened((h > params.min_height_m) & (labels != Area.OFF), params.open_px)


def stray_region(
    world: NDArray[np.float32], labels: NDArray[np.int8], table: TableGeometry, margin_m: float
) -> NDArray[np.bool_]:
    """``(H, W)`` bool: in neither area but inside their bounding rectangle grown by ``margin_m``.

    ``world``: ``(H, W, 3)`` world points, metres (NaN = no return: not in it);
    ``labels``: :func:`area_labels` of the same pixels.
    """
    a, b = table.left, table.right
    x, y = np.ascontiguousarray(world[..., 0]), np.ascontiguousarray(world[..., 1])  # see xy_labels
    with np.errstate(invalid="ignore"):
        box = (
            (x >= min(a.x_min, b.x_min) - margin_m)
            & (x <= max(a.x_max, b.x_max) + margin_m)
            & (y >= min(a.y_min, b.y_min) - margin_m)
            & (y <= max(a.y_max, b.y_max) + margin_m)
        )
    out: NDArray[np.bool_] = box & (labels == Area.OFF)
    return out


def _distance_sq(bounds: AreaBounds, x: NDArray[np.float32], y: NDArray[np.float32]) -> NDArray:
    dx = np.maximum(np.maximum(bounds.x_min - x, x - bounds.x_max), 0.0)
    dy = np.maximum(np.maximum(bounds.y_min - y, y - bounds.y_max), 0.0)
    out: NDArray = dx * dx + dy * dy
    return out


def stray_by_area(
    world: NDArray[np.float32], stray: NDArray[np.bool_], table: TableGeometry
) -> tuple[NDArray[np.bool_], NDArray[np.bool_]]:
    """The stray pixels nearer the left area, and those nearer the right (ties: left).

    ``world``: ``(H, W, 3)`` world points, metres; ``stray``: ``(H, W)`` bool stray
    cloth (:func:`foreground`).  Distances are to the areas' rectangles in x, y.
    """
    near_left = np.zeros(stray.shape, dtype=bool)
    rows, cols = np.nonzero(stray)
    if rows.size:
        x, y = world[rows, cols, 0], world[rows, cols, 1]
        near_left[rows, cols] = _distance_sq(table.left, x, y) <= _distance_sq(table.right, x, y)
    return near_left, stray & ~near_left


def foreground(
    heights: NDArray[np.float32],
    labels: NDArray[np.int8],
    stray: NDArray[np.bool_],
    params: ForegroundParams,
    smoothed: NDArray[np.float32] | None = None,
) -> tuple[NDArray[np.bool_], NDArray[np.bool_]]:
    """Garment pixels on the areas and in the stray region, each ``(H, W)`` bool.

    The first is exactly :func:`garment_mask`; the second is the same test
    (height, then opening) inside ``stray`` (:func:`stray_region`), opened on
    its own so the areas' mask does not depend on it.  ``smoothed``: the
    :func:`smooth_heights` of ``heights`` if already computed.
    """
    if smoothed is None:
        smoothed = smooth_heights(heights, params.median_px)
    above = smoothed > params.min_height_m
    on_areas = _opened(above & (labels != Area.OFF), params.open_px)
    return on_areas, _opened(above & stray, params.open_px)
