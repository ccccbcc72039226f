"""Depth → point cloud in the table frame, the table plane, the area split."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from perception.areas import Area
from perception.frame import Frame, TableGeometry
from perception.perceive import table_cloud
from perception.synthetic import TABLE, look_down_camera, render
from tests.perception.scenes import table


def _tilted_pose(deg: float) -> np.ndarray:
    _, pose = look_down_camera()
    a = np.radians(deg)
    rx = np.array([[1, 0, 0], [0, np.cos(a), -np.sin(a)], [0, np.sin(a), np.cos(a)]])
    out = pose.copy()
    out[:3, :3] = pose[:3, :3] @ rx
    return out


def test_flat_table_lies_at_zero_height_in_the_table_frame() -> None:
    frame = render(table(), *look_down_camera())
    tc = table_cloud(frame)
    pts = np.asarray(tc.cloud.points)
    assert pts.shape[0] == int((frame.depth > 0).sum())
    on_table = tc.areas != Area.OFF
    assert on_table.sum() > 100_000
    assert np.abs(pts[on_table, 2]).max() < 1e-4
    # The floor, 0.7 m below the table top, is off the table.
    assert np.all(tc.areas[pts[:, 2] < -0.5] == Area.OFF)


def test_points_carry_their_colours_and_area_labels() -> None:
    frame = render(table(), *look_down_camera())
    tc = table_cloud(frame)
    pts = np.asarray(tc.cloud.points)
    cols = np.asarray(tc.cloud.colors)
    expected = frame.color.reshape(-1, 3)[tc.pixels] / 255.0
    assert np.allclose(cols, expected, atol=1e-6)
    left = TABLE.left.contains(pts[:, 0], pts[:, 1])
    right = TABLE.right.contains(pts[:, 0], pts[:, 1])
    assert np.array_equal(tc.areas == Area.LEFT, left)
    assert np.array_equal(tc.areas == Area.RIGHT, right & ~left)
    assert (tc.areas == Area.LEFT).sum() > 50_000 and (tc.areas == Area.RIGHT).sum() > 50_000


def test_a_tilted_camera_still_sees_the_table_flat() -> None:
    k, _ = look_down_camera()
    frame = render(table(), k, _tilted_pose(12.0))
    tc = table_cloud(frame)
    pts = np.asarray(tc.cloud.points)
    on = tc.areas != Area.OFF
    assert on.sum() > 50_000
    assert np.abs(pts[on, 2]).max() < 1e-3
    assert tc.plane.source == "ransac"


def _shifted(frame: Frame, dz: float) -> Frame:
    """The same images, but the frame claims the table top is ``dz`` higher than it is."""
    t = frame.table
    return replace(frame, table=TableGeometry(t.top_z + dz, t.left, t.right))


def test_ransac_corrects_a_small_error_in_the_known_table_height() -> None:
    frame = _shifted(render(table(), *look_down_camera()), 0.004)
    plane = table_cloud(frame).plane
    assert plane.source == "ransac"
    assert abs(plane.offset_m + 0.004) < 5e-4
    assert abs(plane.offset - TABLE.top_z) < 5e-4
    assert plane.tilt_deg < 0.2


def test_a_fit_far_from_the_known_table_falls_back_to_the_known_geometry() -> None:
    frame = _shifted(render(table(), *look_down_camera()), 0.02)
    plane = table_cloud(frame).plane
    assert plane.source == "known"
    assert abs(plane.offset - (TABLE.top_z + 0.02)) < 1e-9
    assert abs(plane.offset_m + 0.02) < 1e-3


def test_the_same_frame_gives_the_same_plane() -> None:
    frame = render(table(), *look_down_camera())
    assert table_cloud(frame).plane == table_cloud(frame).plane
