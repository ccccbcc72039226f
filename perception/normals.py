"""Surface normals from the organised depth image (no KD-tree).

Depth is subsampled to the stride grid (mean of the valid pixels of each
block), median-filtered there (spikes), smoothed with a Gaussian that ignores
pixels without a return (normalised convolution), then back-projected; the
normal at a grid cell is the cross product of the central differences of the
points along the rows and columns, turned into the world frame and pointing
towards the camera.  Only a region of the image (around the garments) need be
computed.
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
    """Normals on a (possibly subsampled) pixel grid over a region of the image.

    Attributes:
        normals: ``(h, w, 3)`` float32 unit vectors, world frame, pointing to the
            camera side; 0 where invalid.
        valid: ``(h, w)`` bool, the normal is defined (all neighbours had depth).
        stride: full-resolution pixels per grid step.
        origin: ``(row, col)`` full-resolution pixel of grid cell ``(0, 0)``'s
            corner: grid cell ``(i, j)`` covers full pixels ``row + stride·i ..
            row + stride·i + stride − 1`` (and likewise for columns).
    """

    normals: NDArray[np.float32]
    valid: NDArray[np.bool_]
    stride: int
    origin: tuple[int, int] = (0, 0)


#: A region of the image, full-resolution pixels: (row0, row1, col0, col1), ends excluded.
Roi = tuple[int, int, int, int]


def padded_roi(mask: NDArray[np.bool_], margin: int, stride: int) -> Roi | None:
    """Bounding box of ``mask`` grown by ``margin`` px, aligned to ``stride``; None if empty."""
    rows = np.flatnonzero(mask.any(axis=1))
    if rows.size == 0:
        return None
    cols = np.flatnonzero(mask.any(axis=0))
    h, w = mask.shape
    r0 = max(int(rows[0]) - margin, 0) // stride * stride
    c0 = max(int(cols[0]) - margin, 0) // stride * stride
    r1 = min(int(rows[-1]) + 1 + margin, h)
    c1 = min(int(cols[-1]) + 1 + margin, w)
    r1 = r0 + (r1 - r0) // stride * stride
    c1 = c0 + (c1 - c0) // stride * stride
    return r0, r1, c0, c1


def smooth_depth(depth: NDArray[np.float32], params: WrinkleParams) -> NDArray[np.float32]:
    """Depth on the ``stride`` grid: block mean of the valid pixels, median, normalised Gaussian.

    0 where there was no return nearby.  The median (on the grid) removes
    single-pixel spikes; the Gaussian ignores pixels without depth.
    """
    s = params.stride
    ok = valid_depth(depth)
    z = np.where(ok, depth, 0.0).astype(np.float32)
    if min(z.shape) < 2 * s:
        return np.zeros((z.shape[0] // s, z.shape[1] // s), np.float32)
    if s > 1:
        h, w = z.shape
        hs, ws = h // s, w // s
        z = z[: hs * s, : ws * s]
        total = cv2.resize(z, (ws, hs), interpolation=cv2.INTER_AREA)
        frac = cv2.resize(
            ok[: hs * s, : ws * s].astype(np.float32), (ws, hs), interpolation=cv2.INTER_AREA
        )
        z = np.where(frac >= 0.5, total / np.maximum(frac, 1e-6), 0.0).astype(np.float32)
    if params.depth_median_px > 1:
        z = np.asarray(cv2.medianBlur(z, params.depth_median_px), dtype=np.float32)
    sigma = params.depth_sigma_px / s
    if sigma > 0:
        m = (z > 0).astype(np.float32)
        num = cv2.GaussianBlur(z, (0, 0), sigma)
        den = cv2.GaussianBlur(m, (0, 0), sigma)
        z = np.where(den > 0.5, num / np.maximum(den, 1e-6), 0.0).astype(np.float32)
    return z


def depth_normals(frame: Frame, params: WrinkleParams, roi: Roi | None = None) -> NormalImage:
    """Normals of ``frame``'s surface, world frame, on a ``params.stride`` grid.

    Args:
        frame: the frame.
        params: smoothing and stride.
        roi: only this region (full-resolution pixels, aligned to the stride);
            default the whole image.
    """
    s = params.stride
    r0, r1, c0, c1 = roi if roi is not None else (0, frame.shape[0], 0, frame.shape[1])
    z = smooth_depth(frame.depth[r0:r1, c0:c1], params)
    k = frame.intrinsics
    # Grid cell i's centre is full pixel r0 + s i + (s - 1) / 2.
    kg = Intrinsics(
        k.fx / s, k.fy / s, (k.cx - c0 - (s - 1) / 2) / s, (k.cy - r0 - (s - 1) / 2) / s
    )
    p = camera_points(z, kg)
    h, w = z.shape
    if h < 3 or w < 3:
        return NormalImage(np.zeros((h, w, 3), np.float32), np.zeros((h, w), bool), s, (r0, c0))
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
    return NormalImage(n.astype(np.float32), valid, s, (r0, c0))
