"""Grasp-point records, shared by the highest-point and most-wrinkled-point detectors."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from perception.cloud import OrganisedPoints


@dataclass(frozen=True)
class GraspPoint:
    """A point to grasp and the direction to approach it from.

    Attributes:
        position: ``(x, y, z)`` metres in the table frame (x, y world; z = height
            above the table plane).
        world: ``(x, y, z)`` metres in the world frame (where the twin's arm goes).
        approach: unit vector, world/table axes, the direction the hand moves in
            to reach the point (``(0, 0, -1)`` = straight down).
        score: the detector's score: metres above the table for the highest
            point, normalised entropy in [0, 1] for the most wrinkled one.
        pixel: ``(row, col)`` in the full-resolution image.
    """

    position: tuple[float, float, float]
    world: tuple[float, float, float]
    approach: tuple[float, float, float]
    score: float
    pixel: tuple[int, int]


@dataclass(frozen=True, eq=False)
class WrinkledPoint(GraspPoint):
    """The most wrinkled point, with the map it maximises.

    Attributes:
        score_map: ``(H, W)`` float32 wrinkledness in [0, 1] over the whole frame
            (0 off the garments); the same array for both areas, read-only.
    """

    score_map: NDArray[np.float32]


DOWN: tuple[float, float, float] = (0.0, 0.0, -1.0)


def point_near(
    points: OrganisedPoints, heights: NDArray[np.float32], row: int, col: int, half: int = 2
) -> tuple[tuple[float, float, float], tuple[float, float, float]]:
    """Median over the valid pixels of a ``(2 half + 1)²`` window: (table-frame, world) point.

    The median ignores a single bad depth pixel at the chosen spot.
    """
    r0, r1 = max(row - half, 0), row + half + 1
    c0, c1 = max(col - half, 0), col + half + 1
    win = points.world[r0:r1, c0:c1].reshape(-1, 3)
    hts = heights[r0:r1, c0:c1].reshape(-1)
    ok = points.valid[r0:r1, c0:c1].reshape(-1) & np.isfinite(hts)
    if not ok.any():
        nan = float("nan")
        return (nan, nan, nan), (nan, nan, nan)
    w = np.median(win[ok].astype(np.float64), axis=0)
    z = float(np.median(hts[ok]))
    return (float(w[0]), float(w[1]), z), (float(w[0]), float(w[1]), float(w[2]))
