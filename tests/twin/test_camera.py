"""The Kinect-like camera: field of view, metric depth, frame conversion, noise seeding."""

from __future__ import annotations

import numpy as np

from twin import layout
from twin._pybullet import pb
from twin.camera import KINECT, render


def test_intrinsics_match_the_kinect_field_of_view() -> None:
    k = KINECT.intrinsics()
    assert abs(np.degrees(2 * np.arctan(320 / k.fx)) - 57.0) < 0.5
    assert abs(np.degrees(2 * np.arctan(240 / k.fy)) - 43.0) < 0.5


def _box_client() -> int:
    client = pb.connect(pb.DIRECT)
    col = pb.createCollisionShape(pb.GEOM_BOX, halfExtents=[1, 1, 0.05], physicsClientId=client)
    pb.createMultiBody(0, col, basePosition=[0.5, 0, -0.05], physicsClientId=client)
    return client


def test_depth_is_metres_along_the_optical_axis_and_noise_is_seeded() -> None:
    client = _box_client()
    try:
        pose = layout.camera_pose()
        exact = render(client, pose)
        assert exact.color.shape == (480, 640, 3) and exact.depth.dtype == np.float32
        # the box top is the plane z = 0, the camera is CAMERA_POSITION[2] above it
        assert abs(float(exact.depth[240, 320]) - layout.CAMERA_POSITION[2]) < 2e-3
        a = render(client, pose, noise_m=0.01, rng=np.random.default_rng(5))
        b = render(client, pose, noise_m=0.01, rng=np.random.default_rng(5))
        np.testing.assert_array_equal(a.depth, b.depth)
        assert float(np.abs(a.depth - exact.depth).max()) > 0
        frame = exact.to_frame(layout.table_geometry())
        assert frame.shape == (480, 640) and not hasattr(frame, "segmentation")
    finally:
        pb.disconnect(client)
