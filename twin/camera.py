"""A Kinect-like RGB-D camera rendered with PyBullet's tiny renderer.

The camera follows the Kinect v1: 640 x 480 pixels, about 57 deg x 43 deg
field of view (fx = 589.4, fy = 611.0 px, principal point at the image
centre), depth in metres along the optical axis, no return (0) beyond
``far_m``.  Optional depth noise: Gaussian with standard deviation
``noise_m * z**2`` (z in metres: Kinect noise grows with range squared),
drawn from a generator the caller passes.  Or, with ``kinect`` (a
:class:`twin.kinect.KinectNoise`, e.g. ``KINECT_V1``), the errors of a real
Kinect v1 applied to the exact render (:func:`twin.kinect.apply_kinect_noise`):
z² depth noise, disparity quantisation, missing returns at the projector's
shadow and on depth jumps, colour noise and uneven light.  Without ``kinect``
the render is exactly what it was before (same pixels, same draws).
Segmentation (PyBullet body ids per pixel) is for ground truth only and never
goes into a perception Frame.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from perception.frame import Frame, Intrinsics, TableGeometry
from twin._pybullet import pb
from twin.kinect import KinectNoise, apply_kinect_noise


@dataclass(frozen=True)
class CameraSpec:
    """Image size (pixels), fields of view (degrees) and clipping range (metres)."""

    width: int = 640
    height: int = 480
    hfov_deg: float = 57.0
    vfov_deg: float = 43.0
    near_m: float = 0.2
    far_m: float = 4.0

    def intrinsics(self) -> Intrinsics:
        """Pinhole intrinsics (pixels) for this size and field of view."""
        fx = (self.width / 2) / np.tan(np.radians(self.hfov_deg) / 2)
        fy = (self.height / 2) / np.tan(np.radians(self.vfov_deg) / 2)
        return Intrinsics(float(fx), float(fy), self.width / 2, self.height / 2)


KINECT = CameraSpec()


@dataclass(frozen=True, eq=False)
class RgbdCapture:
    """One rendered RGB-D image.

    Attributes:
        color: (H, W, 3) uint8 RGB.
        depth: (H, W) float32, metres along the optical axis; 0 = no return.
        segmentation: (H, W) int32 PyBullet body id per pixel (-1 = background);
            ground truth only; None when not rendered.
        intrinsics: pinhole intrinsics, pixels.
        camera_pose: (4, 4) float64 world_from_camera, OpenCV axes.
    """

    color: NDArray[np.uint8]
    depth: NDArray[np.float32]
    segmentation: NDArray[np.int32] | None
    intrinsics: Intrinsics
    camera_pose: NDArray[np.float64]

    def to_frame(self, table: TableGeometry) -> Frame:
        """The perception Frame (colour, depth, intrinsics, pose, table): no segmentation."""
        return Frame(
            color=self.color,
            depth=self.depth,
            intrinsics=self.intrinsics,
            camera_pose=self.camera_pose,
            table=table,
        )


def _view_matrix(camera_pose: NDArray[np.float64]) -> list[float]:
    """OpenGL view matrix (column-major, 16 floats) for an OpenCV world_from_camera pose."""
    cv_to_gl = np.diag([1.0, -1.0, -1.0, 1.0])
    view = cv_to_gl @ np.linalg.inv(camera_pose)
    return [float(v) for v in view.T.ravel()]


def _projection_matrix(spec: CameraSpec) -> list[float]:
    """OpenGL projection (column-major) with separate fx, fy and the principal point."""
    k = spec.intrinsics()
    n, f, w, h = spec.near_m, spec.far_m, spec.width, spec.height
    proj = np.array(
        [
            [2 * k.fx / w, 0.0, 1 - 2 * k.cx / w, 0.0],
            [0.0, 2 * k.fy / h, 2 * k.cy / h - 1, 0.0],
            [0.0, 0.0, -(f + n) / (f - n), -2 * f * n / (f - n)],
            [0.0, 0.0, -1.0, 0.0],
        ]
    )
    return [float(v) for v in proj.T.ravel()]


def render(
    client: int,
    camera_pose: NDArray[np.float64],
    spec: CameraSpec = KINECT,
    noise_m: float = 0.0,
    rng: np.random.Generator | None = None,
    segmentation: bool = True,
    kinect: KinectNoise | None = None,
) -> RgbdCapture:
    """Render the scene of physics client ``client`` from ``camera_pose``.

    Args:
        noise_m: depth noise standard deviation at 1 m (metres); needs ``rng`` if > 0.
        segmentation: also render the ground-truth segmentation (slower).
        kinect: Kinect v1 errors applied after rendering (its ``depth_std_m``
            replaces ``noise_m``, which must then be 0); needs ``rng`` if random.
    """
    if kinect is not None and noise_m > 0.0:
        raise ValueError("render: give depth noise as noise_m or as kinect.depth_std_m, not both")
    _, _, rgba, zbuf, seg = pb.getCameraImage(
        spec.width,
        spec.height,
        viewMatrix=_view_matrix(camera_pose),
        projectionMatrix=_projection_matrix(spec),
        renderer=pb.ER_TINY_RENDERER,
        shadow=0,
        flags=0 if segmentation else pb.ER_NO_SEGMENTATION_MASK,
        physicsClientId=client,
    )
    rgba_arr = np.reshape(np.asarray(rgba, dtype=np.uint8), (spec.height, spec.width, 4))
    zb = np.reshape(np.asarray(zbuf, dtype=np.float64), (spec.height, spec.width))
    n, f = spec.near_m, spec.far_m
    depth = f * n / (f - (f - n) * zb)
    depth[zb >= 1.0 - 1e-7] = 0.0
    if noise_m > 0.0:
        if rng is None:
            raise ValueError("render: depth noise needs a numpy Generator (rng)")
        hit = depth > 0
        depth[hit] += rng.normal(0.0, 1.0, size=int(hit.sum())) * noise_m * depth[hit] ** 2
    body: NDArray[np.int32] | None = None
    if segmentation:
        ids = np.reshape(np.asarray(seg, dtype=np.int64), (spec.height, spec.width))
        # PyBullet packs link indices into the high bits for multibody links; keep the body id.
        body = np.where(ids >= 0, ids & ((1 << 24) - 1), -1).astype(np.int32)
    color = np.ascontiguousarray(rgba_arr[:, :, :3])
    depth32 = depth.astype(np.float32)
    if kinect is not None:
        color, depth32 = apply_kinect_noise(color, depth32, spec.intrinsics(), kinect, rng)
    return RgbdCapture(
        color=color,
        depth=depth32,
        segmentation=body,
        intrinsics=spec.intrinsics(),
        camera_pose=np.asarray(camera_pose, dtype=np.float64),
    )


def side_view(client: int, width: int = 640, height: int = 480) -> NDArray[np.uint8]:
    """(H, W, 3) uint8 RGB picture of the table seen from the right-hand side."""
    view = pb.computeViewMatrix(
        cameraEyePosition=[0.55, -1.35, 0.45],
        cameraTargetPosition=[0.52, -0.15, -0.02],
        cameraUpVector=[0, 0, 1],
    )
    proj = pb.computeProjectionMatrixFOV(fov=40, aspect=width / height, nearVal=0.1, farVal=4.0)
    _, _, rgba, _, _ = pb.getCameraImage(
        width, height, view, proj, renderer=pb.ER_TINY_RENDERER, physicsClientId=client
    )
    arr = np.reshape(np.asarray(rgba, dtype=np.uint8), (height, width, 4))
    return np.ascontiguousarray(arr[:, :, :3])
