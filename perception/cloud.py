"""Depth image → organised points (camera and world frames) → open3d point cloud.

The organised form (one point per pixel, NaN where there is no return) is what
the grasp-point and counting steps use: neighbours in the image are neighbours
on the surface, so no KD-tree is needed.  The open3d cloud is for viewing and
for callers that want a real point cloud.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import open3d as o3d
from numpy.typing import NDArray

from perception.frame import Frame, Intrinsics


@dataclass(frozen=True, eq=False)
class OrganisedPoints:
    """One 3-D point per pixel.

    Attributes:
        camera: ``(H, W, 3)`` float32, metres, camera frame; NaN where no return.
        world: ``(H, W, 3)`` float32, metres, world frame; NaN where no return.
        valid: ``(H, W)`` bool, the pixel has a finite positive depth.
    """

    camera: NDArray[np.float32]
    world: NDArray[np.float32]
    valid: NDArray[np.bool_]


def valid_depth(depth: NDArray[np.float32]) -> NDArray[np.bool_]:
    """``(H, W)`` bool: finite and positive depth (0 and NaN mean no return)."""
    return np.isfinite(depth) & (depth > 0)


def camera_points(depth: NDArray[np.float32], k: Intrinsics) -> NDArray[np.float32]:
    """Back-project ``(H, W)`` depth (metres) to ``(H, W, 3)`` camera-frame points (float32)."""
    h, w = depth.shape
    z = np.where(valid_depth(depth), depth, np.nan).astype(np.float32)
    u = (np.arange(w, dtype=np.float32) - np.float32(k.cx)) / np.float32(k.fx)
    v = (np.arange(h, dtype=np.float32) - np.float32(k.cy)) / np.float32(k.fy)
    out = np.empty((h, w, 3), dtype=np.float32)
    np.multiply(z, u[None, :], out=out[..., 0])
    np.multiply(z, v[:, None], out=out[..., 1])
    out[..., 2] = z
    return out


def to_world(points: NDArray[np.float32], pose: NDArray[np.float64]) -> NDArray[np.float32]:
    """Apply the 4×4 ``world_from_camera`` pose to ``(..., 3)`` points."""
    rot = pose[:3, :3].astype(np.float32)
    trans = pose[:3, 3].astype(np.float32)
    out = np.empty(points.shape, dtype=np.float32)
    x, y, z = points[..., 0], points[..., 1], points[..., 2]
    for i in range(3):  # component-wise: no BLAS threads for a 3×3 product
        out[..., i] = rot[i, 0] * x + rot[i, 1] * y + rot[i, 2] * z + trans[i]
    return out


def sample_world_points(frame: Frame, stride: int) -> NDArray[np.float64]:
    """World points ``(N, 3)`` float64 of every ``stride``-th pixel with a return."""
    k = frame.intrinsics
    sub = frame.depth[::stride, ::stride]
    ks = Intrinsics(k.fx / stride, k.fy / stride, k.cx / stride, k.cy / stride)
    cam = camera_points(np.ascontiguousarray(sub), ks).reshape(-1, 3)
    cam = cam[np.isfinite(cam[:, 2])].astype(np.float64)
    out: NDArray[np.float64] = cam @ frame.camera_pose[:3, :3].T + frame.camera_pose[:3, 3]
    return out


def organised_points(frame: Frame) -> OrganisedPoints:
    """Back-project every pixel of ``frame`` into camera and world frames."""
    cam = camera_points(frame.depth, frame.intrinsics)
    return OrganisedPoints(
        camera=cam, world=to_world(cam, frame.camera_pose), valid=valid_depth(frame.depth)
    )


def table_point_cloud(
    frame: Frame, normal: tuple[float, float, float], offset: float
) -> tuple[o3d.geometry.PointCloud, NDArray[np.intp]]:
    """An open3d cloud of the valid pixels in the table frame, with colours.

    Built by open3d from the RGB-D image (C++), with the camera pose composed
    with the map world → table frame ``(x, y, normal · p − offset)``.

    Args:
        frame: the frame.
        normal: the table plane's unit normal (world frame, up).
        offset: the plane's offset, ``normal · p = offset`` on the table (metres).

    Returns:
        The cloud (x, y world; z = height above the table plane, metres; colours
        RGB in [0, 1]), and ``(N,)`` the flat pixel index of each point (row-major).
    """
    valid = valid_depth(frame.depth)
    depth = frame.depth if valid.all() else np.where(valid, frame.depth, 0.0).astype(np.float32)
    h, w = depth.shape
    k = frame.intrinsics
    rgbd = o3d.geometry.RGBDImage.create_from_color_and_depth(
        o3d.geometry.Image(np.ascontiguousarray(frame.color)),  # type: ignore[call-overload]
        o3d.geometry.Image(depth),  # type: ignore[call-overload]
        depth_scale=1.0,
        depth_trunc=1e9,
        convert_rgb_to_intensity=False,
    )
    table_from_world = np.eye(4)
    table_from_world[2, :3] = normal
    table_from_world[2, 3] = -offset
    table_from_camera = table_from_world @ frame.camera_pose
    cloud = o3d.geometry.PointCloud.create_from_rgbd_image(
        rgbd,
        o3d.camera.PinholeCameraIntrinsic(w, h, k.fx, k.fy, k.cx, k.cy),
        np.linalg.inv(table_from_camera),
    )
    return cloud, np.flatnonzero(valid)
