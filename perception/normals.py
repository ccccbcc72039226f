"""Surface normals from the organised depth image (no KD-tree).

Depth is median-filtered (spikes), smoothed with a Gaussian that ignores
pixels without a return (normalised convolution), optionally subsampled, then
back-projected; the normal at a pixel is the cross product of the central
differences of the points along the image rows and columns, turned into the
world frame and pointing towards the camera.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np
from numpy.typing import NDArray

from perception.cloud import camera_points, valid_depth
from perception.frame import Frame, Intrinsics
from perception.params import WrinkleParams


@dataclass(frozen=True, eq=False)
class NormalImage:
    """Normals on a (possibly subsampled) pixel grid.

    Attributes:
        normals: ``(h, w, 3)`` float32 unit vectors, world frame, pointing to the
            camera side; 0 where invalid.
        valid: ``(h, w)`` bool, the normal is defined (all neighbours had depth).
        stride: full-resolution pixels per grid step (grid pixel ``(i, j)``
            covers full pixels ``stride·i .. stride·i + stride − 1``).
    """

    normals: NDArray[np.float32]
    valid: NDArray[np.bool_]
    stride: int


def smooth_depth(depth: NDArray[np.float32], params: WrinkleParams) -> NDArray[np.float32]:
    """Median filter then normalised Gaussian smoothing; 0 where there was no return nearby."""
    ok = valid_depth(depth)
    z = np.where(ok, depth, 0.0).astype(np.float32)
    if params.depth_median_px > 1:
        z = np.asarray(cv2.medianBlur(z, params.depth_median_px), dtype=np.float32)
    if params.depth_sigma_px > 0:
        m = (z > 0).astype(np.float32)
        num = cv2.GaussianBlur(z, (0, 0), params.depth_sigma_px)
        den = cv2.GaussianBlur(m, (0, 0), params.depth_sigma_px)
        z = np.where(den > 0.5, num / np.maximum(den, 1e-6), 0.0).astype(np.float32)
    return z


def _subsample(
    z: NDArray[np.float32], k: Intrinsics, s: int
) -> tuple[NDArray[np.float32], Intrinsics]:
    if s == 1:
        return z, k
    h, w = z.shape
    hs, ws = h // s, w // s
    z = z[: hs * s, : ws * s]
    mean = cv2.resize(z, (ws, hs), interpolation=cv2.INTER_AREA)
    full = cv2.resize((z > 0).astype(np.float32), (ws, hs), interpolation=cv2.INTER_AREA)
    sub = np.where(full > 0.999, mean, 0.0).astype(np.float32)
    # Pixel centres: full (s i + (s - 1) / 2) ↔ grid i.
    ks = Intrinsics(k.fx / s, k.fy / s, (k.cx - (s - 1) / 2) / s, (k.cy - (s - 1) / 2) / s)
    return sub, ks


def depth_normals(frame: Frame, params: WrinkleParams) -> NormalImage:
    """Normals of ``frame``'s surface, world frame, on a ``params.stride`` grid."""
    z = smooth_depth(frame.depth, params)
    z, k = _subsample(z, frame.intrinsics, params.stride)
    p = camera_points(z, k)
    h, w = z.shape
    # Central differences along columns (u) and rows (v), component by component.
    du = [np.zeros((h, w), np.float32) for _ in range(3)]
    dv = [np.zeros((h, w), np.float32) for _ in range(3)]
    for i in range(3):
        np.subtract(p[:, 2:, i], p[:, :-2, i], out=du[i][:, 1:-1])
        np.subtract(p[2:, :, i], p[:-2, :, i], out=dv[i][1:-1, :])
    # n = dv × du points towards the camera for a surface facing it.
    nc = (
        dv[1] * du[2] - dv[2] * du[1],
        dv[2] * du[0] - dv[0] * du[2],
        dv[0] * du[1] - dv[1] * du[0],
    )
    rot = frame.camera_pose[:3, :3]
    nw = [sum(np.float32(rot[r, c]) * nc[c] for c in range(3)) for r in range(3)]
    norm = np.sqrt(nw[0] ** 2 + nw[1] ** 2 + nw[2] ** 2)
    valid = np.isfinite(norm) & (norm > 0)
    valid[:, [0, w - 1]] = False
    valid[[0, h - 1], :] = False
    valid &= cv2.erode((z > 0).astype(np.uint8), np.ones((3, 3), np.uint8)).astype(bool)
    inv = np.where(valid, 1.0 / np.where(valid, norm, 1.0), 0.0).astype(np.float32)
    n = np.stack([nw[0] * inv, nw[1] * inv, nw[2] * inv], axis=2)
    n[~valid] = 0.0  # NaN (no depth) times 0 is still NaN
    return NormalImage(n.astype(np.float32), valid, params.stride)
