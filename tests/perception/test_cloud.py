"""Depth → point cloud in the table frame, the table plane, the area split."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from perception.areas import Area
from perception.frame import Frame, TableGeometry
from perception.params import PlaneParams
from perception.perceive import table_cloud
from perception.plane import fit_table_plane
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


def _table_and_cloth(
    rng: np.random.Generator, table_points: int, cloth_points: int, cloth_z: float
) -> np.ndarray:
    """Points of the synthetic table's top (1 mm noise) round a flat garment's points
    ``cloth_z`` above it, on the right area."""
    xy = rng.uniform([-0.55, -0.35], [0.55, 0.35], size=(8 * (table_points + cloth_points), 2))
    on_cloth = (np.abs(xy[:, 0] - 0.3) < 0.2) & (np.abs(xy[:, 1]) < 0.2)
    cloth = xy[on_cloth][:cloth_points]
    bare = xy[~on_cloth][:table_points]
    z_table = TABLE.top_z + rng.normal(0.0, 0.001, len(bare))
    z_cloth = TABLE.top_z + cloth_z + rng.normal(0.0, 0.001, len(cloth))
    return np.vstack([np.column_stack([bare, z_table]), np.column_stack([cloth, z_cloth])])


class _FakeGeneratorDrawingOnePointTwiceFirst:
    """Fake RNG: a real Generator whose first RANSAC triple repeats a point."""

    def __init__(self, seed: int) -> None:
        self._real = np.random.default_rng(seed)

    def integers(self, low: int, high: int, size: tuple[int, int]) -> np.ndarray:
        triples = self._real.integers(low, high, size=size)
        triples[0] = (5, 5, 6)
        return triples

    def permutation(self, n: int) -> np.ndarray:
        return self._real.permutation(n)


def test_a_triple_that_repeats_a_point_is_no_plane_with_every_point_on_it() -> None:
    world = _table_and_cloth(np.random.default_rng(3), 1500, 600, 0.008)
    rng = _FakeGeneratorDrawingOnePointTwiceFirst(4)
    plane = fit_table_plane(world, TABLE, PlaneParams(), rng)  # type: ignore[arg-type]
    assert plane.source == "ransac"
    assert abs(plane.offset_m) < 5e-4  # all points, cloth too, would put it ~2 mm up
    assert plane.tilt_deg < 0.2
