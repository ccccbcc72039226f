"""Which pixels lie in the left area, the right area or off the table, and which are garment."""

from __future__ import annotations

from enum import IntEnum

import cv2
import numpy as np
from numpy.typing import NDArray

from perception.frame import TableGeometry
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
    """:class:`Area` of world points given by their x and y arrays (any equal shapes)."""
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


def garment_mask(
    heights: NDArray[np.float32], labels: NDArray[np.int8], params: ForegroundParams
) -> NDArray[np.bool_]:
    """``(H, W)`` bool: on the table and higher than ``params.min_height_m`` above it."""
    h = smooth_heights(heights, params.median_px)
    mask = ((h > params.min_height_m) & (labels != Area.OFF)).astype(np.uint8)
    if params.open_px > 1:
        kernel = np.ones((params.open_px, params.open_px), np.uint8)
        mask = cv2.morphologyEx(mask, cv2.MORPH_OPEN, kernel)
    out: NDArray[np.bool_] = mask.astype(bool)
    return out
