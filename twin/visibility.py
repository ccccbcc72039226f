"""Ground truth for counting: how much of each garment the camera sees, per table area.

The camera's segmentation (PyBullet body ids per pixel) says which garment
each pixel shows; the exact depth puts the pixel in the world, so in the
left area, the right area or neither, and gives its footprint on the table,
``(z / fx) * (z / fy)`` m² for a camera looking straight down (z = depth
along the optical axis, metres; fx, fy pixels).  Summed per garment and
area, that is the garment's *visible area* there.  A garment fully under
others has 0; which threshold makes a garment count as *visible* is the
caller's choice (``clothsep bench counting`` names its own).

Scoring only, like :mod:`twin.truth`: nothing here reaches the planner or
perception.  :func:`visible_areas` works on arrays (tested without physics);
:func:`twin_visibility` renders the twin's camera for it without depth noise
and without touching the twin's noise stream, so the frames the twin gives
perception afterwards stay the same.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from perception.frame import AreaBounds, Intrinsics
from twin import layout
from twin.camera import KINECT, render

if TYPE_CHECKING:  # the twin builds a PyBullet world: only the helper below needs one
    from twin.scene import Twin


@dataclass(frozen=True)
class Visibility:
    """Each garment's visible area per table area.

    Attributes:
        left_m2: ``(G,)`` m², garment ``i``'s (config order) pixels seen on the left area.
        right_m2: ``(G,)`` m², the same on the right area.
    """

    left_m2: tuple[float, ...]
    right_m2: tuple[float, ...]

    def visible(self, area: str, min_area_m2: float) -> tuple[int, ...]:
        """Indices of the garments with at least ``min_area_m2`` (m²) seen on ``area``
        (``"left"`` or ``"right"``)."""
        seen = self.left_m2 if area == "left" else self.right_m2
        return tuple(i for i, a in enumerate(seen) if a >= min_area_m2)


def visible_areas(
    segmentation: NDArray[np.int32],
    depth: NDArray[np.float32],
    intrinsics: Intrinsics,
    camera_pose: NDArray[np.float64],
    bodies: Sequence[int],
    areas: tuple[AreaBounds, AreaBounds] = (layout.LEFT_AREA, layout.RIGHT_AREA),
) -> Visibility:
    """Visible area of each garment body on the left and the right area.

    Args:
        segmentation: ``(H, W)`` body id per pixel (-1 = background).
        depth: ``(H, W)`` metres along the optical axis; 0 or NaN = no return
            (such pixels count nowhere).
        intrinsics: pinhole intrinsics, pixels.
        camera_pose: ``(4, 4)`` world_from_camera, OpenCV axes (x right, y down, z forward).
        bodies: the garments' body ids, in config order.
        areas: the (left, right) rectangles, world metres.
    """
    h, w = depth.shape
    z = np.where(np.isfinite(depth) & (depth > 0), depth, 0.0).astype(np.float64)
    u = (np.arange(w, dtype=np.float64) - intrinsics.cx) / intrinsics.fx
    v = (np.arange(h, dtype=np.float64) - intrinsics.cy) / intrinsics.fy
    cam = np.stack([z * u[None, :], z * v[:, None], z], axis=-1)
    world = cam @ camera_pose[:3, :3].T + camera_pose[:3, 3]
    footprint = (z / intrinsics.fx) * (z / intrinsics.fy)
    per_area = []
    for bounds in areas:
        on = (z > 0) & bounds.contains(world[..., 0], world[..., 1])
        per_area.append(
            tuple(float(footprint[on & (segmentation == body)].sum()) for body in bodies)
        )
    return Visibility(left_m2=per_area[0], right_m2=per_area[1])


def twin_visibility(twin: Twin) -> Visibility:
    """Render the twin's camera (exact depth, with segmentation) and measure visibility."""
    capture = render(twin.client, layout.camera_pose(), KINECT, 0.0, segmentation=True)
    assert capture.segmentation is not None
    return visible_areas(
        capture.segmentation,
        capture.depth,
        capture.intrinsics,
        capture.camera_pose,
        [g.body for g in twin.garments],
    )
