"""The table plane: a RANSAC fit on the frame, checked against the known geometry.

The frame says where the table top should be (``table_top_z``); the fit says
where it is.  The fit is used when it agrees with the known top within
``max_tilt_deg`` and ``max_offset_m``; otherwise (table hidden, a big flat
garment mistaken for it, bad extrinsics) the known geometry is used and the
record says so.  Heights above the table are signed distances to the plane.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import NDArray

from perception.frame import TableGeometry
from perception.params import PlaneParams


@dataclass(frozen=True)
class TablePlane:
    """The plane ``normal · p = offset`` (world frame, metres), normal pointing up.

    Attributes:
        normal: unit normal, world frame, ``normal[2] > 0``.
        offset: metres.
        source: ``"ransac"`` if fitted on this frame, ``"known"`` if the frame's
            table geometry was used (fit rejected or too few table points).
        inliers: RANSAC inliers of the best fit (0 if none).
        tilt_deg: angle between the fitted and the known normal (NaN if no fit).
        offset_m: fitted minus known table height at the areas' centre (NaN if no fit).
    """

    normal: tuple[float, float, float]
    offset: float
    source: Literal["ransac", "known"]
    inliers: int
    tilt_deg: float
    offset_m: float

    def heights(self, world: NDArray[np.float32]) -> NDArray[np.float32]:
        """Signed height above the plane of ``(..., 3)`` world points, metres (float32)."""
        n = np.asarray(self.normal, dtype=np.float32)
        out: NDArray[np.float32] = world @ n - np.float32(self.offset)
        return out


def known_plane(table: TableGeometry) -> TablePlane:
    """The plane the frame's table geometry states: ``z = top_z``."""
    return TablePlane((0.0, 0.0, 1.0), table.top_z, "known", 0, float("nan"), float("nan"))


#: A point triple spanning less than this (twice its triangle's area, m²) defines no
#: plane: a point drawn twice, or three in a line.
MIN_TRIPLE_SPAN_M2 = 1e-6


def _plane_through(p: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Planes through point triples ``p`` ``(K, 3, 3)`` → unit normals (K, 3) up, offsets (K,).

    A degenerate triple (:data:`MIN_TRIPLE_SPAN_M2`) gets the normal ``(0, 0, 0)``.
    """
    n = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
    norm = np.linalg.norm(n, axis=1)
    norm[norm < MIN_TRIPLE_SPAN_M2] = np.inf
    n = n / norm[:, None]
    n[n[:, 2] < 0] *= -1
    return n, np.einsum("kj,kj->k", n, p[:, 0])


def fit_table_plane(
    world: NDArray[np.float64],
    table: TableGeometry,
    params: PlaneParams,
    rng: np.random.Generator,
) -> TablePlane:
    """RANSAC-fit the table plane and check it against ``table``; see the module doc.

    Args:
        world: ``(N, 3)`` world points to fit on, metres (e.g. every
            ``params.sample_stride_px``-th pixel, :func:`perception.cloud.sample_world_points`).
        table: the known geometry.
        params: RANSAC and acceptance parameters.
        rng: draws the hypotheses.
    """
    keep = np.isfinite(world[:, 2]) & (np.abs(world[:, 2] - table.top_z) < params.search_band_m)
    cand = world[keep]
    if cand.shape[0] < max(params.min_inliers, 3):
        return known_plane(table)
    triples = cand[rng.integers(0, cand.shape[0], size=(params.iterations, 3))]
    normals, offsets = _plane_through(triples)
    # Score the hypotheses on a subset; (N, K) distances by broadcasting (tiny BLAS
    # products stall on a busy machine).
    score_on = cand[rng.permutation(cand.shape[0])[: params.score_points]]
    dist = np.abs(
        score_on[:, 0:1] * normals[:, 0]
        + score_on[:, 1:2] * normals[:, 1]
        + score_on[:, 2:3] * normals[:, 2]
        - offsets
    )
    # A degenerate triple's zero normal would put every point "on" it, and the
    # refinement below would then fit all the points, garments too.
    score = np.where(normals[:, 2] > 0, (dist < params.inlier_m).sum(axis=0), -1)
    best = int(np.argmax(score))
    if score[best] < 0:
        return known_plane(table)
    inl = cand[np.abs(cand @ normals[best] - offsets[best]) < params.inlier_m]
    if inl.shape[0] < params.min_inliers:
        return known_plane(table)
    # Least-squares refinement on the inliers: z = a x + b y + c.
    design = np.column_stack([inl[:, 0], inl[:, 1], np.ones(inl.shape[0])])
    (a, b, c), *_ = np.linalg.lstsq(design, inl[:, 2], rcond=None)
    normal = np.array([-a, -b, 1.0])
    scale = float(np.linalg.norm(normal))
    normal /= scale
    offset = c / scale
    tilt = float(np.degrees(np.arccos(np.clip(normal[2], -1.0, 1.0))))
    cx = 0.5 * (min(table.left.x_min, table.right.x_min) + max(table.left.x_max, table.right.x_max))
    cy = 0.5 * (min(table.left.y_min, table.right.y_min) + max(table.left.y_max, table.right.y_max))
    z_fit = a * cx + b * cy + c
    d_off = float(z_fit - table.top_z)
    if tilt > params.max_tilt_deg or abs(d_off) > params.max_offset_m:
        base = known_plane(table)
        return TablePlane(base.normal, base.offset, "known", int(inl.shape[0]), tilt, d_off)
    return TablePlane(
        (float(normal[0]), float(normal[1]), float(normal[2])),
        float(offset),
        "ransac",
        int(inl.shape[0]),
        tilt,
        d_off,
    )
