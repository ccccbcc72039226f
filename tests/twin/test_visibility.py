"""Visible area per garment and area, from hand-made segmentation and depth (no physics)."""

from __future__ import annotations

import numpy as np
import pytest

from twin import layout
from twin.camera import KINECT
from twin.visibility import Visibility, visible_areas

#: The twin's camera hangs this far above the table top: a flat table at this depth.
TABLE_DEPTH_M = float(layout.camera_pose()[2, 3] - layout.TABLE_TOP_Z)


def _scene() -> tuple[np.ndarray, np.ndarray]:
    """(segmentation, depth) of the twin's camera over a flat table: body 10 on the right
    area (image right half), 11 on the left, 12 on both, 13 off the areas."""
    h, w = KINECT.height, KINECT.width
    seg = np.full((h, w), -1, dtype=np.int32)
    seg[200:260, 400:450] = 10  # 60 x 50 px, right area
    seg[200:230, 100:140] = 11  # 30 x 40 px, left area
    seg[300:310, 290:310] = 12  # 10 x 20 px on the left ...
    seg[300:310, 330:345] = 12  # ... and 10 x 15 px on the right
    seg[0:10, 0:10] = 13  # world x > 0.78: beyond the areas
    depth = np.full((h, w), TABLE_DEPTH_M, dtype=np.float32)
    return seg, depth


def _pixel_m2() -> float:
    k = KINECT.intrinsics()
    return float((np.float32(TABLE_DEPTH_M) / k.fx) * (np.float32(TABLE_DEPTH_M) / k.fy))


def test_each_garment_area_is_its_pixels_times_their_footprint_per_area() -> None:
    seg, depth = _scene()
    vis = visible_areas(seg, depth, KINECT.intrinsics(), layout.camera_pose(), [10, 11, 12, 13, 14])
    px = _pixel_m2()
    assert vis.right_m2 == pytest.approx((3000 * px, 0.0, 150 * px, 0.0, 0.0))
    assert vis.left_m2 == pytest.approx((0.0, 1200 * px, 200 * px, 0.0, 0.0))


def test_pixels_without_a_depth_return_count_nowhere() -> None:
    seg, depth = _scene()
    depth[200:230, 400:450] = 0.0
    depth[230:260, 400:450] = np.nan
    vis = visible_areas(seg, depth, KINECT.intrinsics(), layout.camera_pose(), [10])
    assert vis.right_m2 == (0.0,) and vis.left_m2 == (0.0,)


def test_visible_garments_are_those_at_or_above_the_threshold() -> None:
    vis = Visibility(left_m2=(0.0, 0.004, 0.003), right_m2=(0.0031, 0.0, 0.0029))
    assert vis.visible("left", 0.003) == (1, 2)
    assert vis.visible("right", 0.003) == (0,)
    assert vis.visible("right", 0.0) == (0, 1, 2)
