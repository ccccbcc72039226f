"""Cloth meshes: rectangular grids written as Wavefront OBJ for ``loadSoftBody``.

A garment is an ``n x n`` grid of nodes (row-major: node ``j * n + i`` sits at
column ``i``, row ``j``), two triangles per cell, centred on the origin in the
z = 0 plane, optionally with seeded wrinkles: smooth z offsets (a sum of three
random plane waves).  The mesh is the cloth's rest shape, so its springs keep
the wrinkles: a garment looks and crumples like cloth rather than paper.
Files are named by a hash of their content in a cache directory and written
atomically, so concurrent processes can share them.
"""

from __future__ import annotations

import hashlib
import os
import tempfile
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from perception.files import write_text_atomic


def grid_vertices(
    n: int, width_m: float, length_m: float, heights: NDArray[np.float64] | None = None
) -> NDArray[np.float64]:
    """(n*n, 3) node positions of the grid, metres, row-major; ``heights`` (n*n,) z offsets."""
    xs = np.linspace(-width_m / 2, width_m / 2, n)
    ys = np.linspace(-length_m / 2, length_m / 2, n)
    gx, gy = np.meshgrid(xs, ys)
    z = np.zeros(n * n) if heights is None else np.asarray(heights, dtype=np.float64)
    return np.stack([gx.ravel(), gy.ravel(), z], axis=1)


def wrinkle_heights(
    n: int, width_m: float, length_m: float, amplitude_m: float, rng: np.random.Generator
) -> NDArray[np.float64]:
    """(n*n,) smooth seeded z offsets (metres, |z| <= amplitude_m) for a wrinkled grid."""
    flat = grid_vertices(n, width_m, length_m)
    z = np.zeros(n * n)
    for _ in range(3):
        angle = rng.uniform(0, np.pi)
        wavelength = rng.uniform(0.08, 0.16)
        phase = rng.uniform(0, 2 * np.pi)
        along = flat[:, 0] * np.cos(angle) + flat[:, 1] * np.sin(angle)
        z += np.sin(2 * np.pi * along / wavelength + phase)
    return amplitude_m * z / 3.0


def grid_obj_text(
    n: int, width_m: float, length_m: float, heights: NDArray[np.float64] | None = None
) -> str:
    """The OBJ text of the grid (vertices, texture coordinates, triangles)."""
    vertices = grid_vertices(n, width_m, length_m, heights)
    lines = [f"v {x:.6f} {y:.6f} {z:.6f}" for x, y, z in vertices]
    for j in range(n):
        for i in range(n):
            lines.append(f"vt {i / (n - 1):.6f} {j / (n - 1):.6f}")
    for j in range(n - 1):
        for i in range(n - 1):
            a = j * n + i + 1
            b, c = a + 1, a + n
            d = c + 1
            lines.append(f"f {a}/{a} {b}/{b} {d}/{d}")
            lines.append(f"f {a}/{a} {d}/{d} {c}/{c}")
    return "\n".join(lines) + "\n"


def cache_dir() -> Path:
    """The per-user directory where generated meshes are kept."""
    path = Path(tempfile.gettempdir()) / f"clothsep-meshes-{os.getuid()}"
    path.mkdir(parents=True, exist_ok=True)
    return path


def grid_obj_file(
    n: int, width_m: float, length_m: float, heights: NDArray[np.float64] | None = None
) -> Path:
    """Path of the OBJ for this grid, writing it (atomically) if it is not there yet."""
    text = grid_obj_text(n, width_m, length_m, heights)
    digest = hashlib.sha1(text.encode()).hexdigest()[:16]
    target = cache_dir() / f"cloth_{n}_{digest}.obj"
    if target.exists():
        return target
    write_text_atomic(target, text)
    return target
