"""Cloth meshes: flat rectangular grids written as Wavefront OBJ for ``loadSoftBody``.

A garment is an ``n x n`` grid of nodes (row-major: node ``j * n + i`` sits at
column ``i``, row ``j``), two triangles per cell, lying in the z = 0 plane and
centred on the origin.  Files are content-named in a cache directory and
written atomically, so concurrent processes can share them.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

import numpy as np
from numpy.typing import NDArray


def grid_vertices(n: int, width_m: float, length_m: float) -> NDArray[np.float64]:
    """(n*n, 3) node positions of the flat grid, metres, row-major."""
    xs = np.linspace(-width_m / 2, width_m / 2, n)
    ys = np.linspace(-length_m / 2, length_m / 2, n)
    gx, gy = np.meshgrid(xs, ys)
    return np.stack([gx.ravel(), gy.ravel(), np.zeros(n * n)], axis=1)


def grid_obj_text(n: int, width_m: float, length_m: float) -> str:
    """The OBJ text of the grid (vertices, texture coordinates, triangles)."""
    lines = [f"v {x:.6f} {y:.6f} {z:.6f}" for x, y, z in grid_vertices(n, width_m, length_m)]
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


def grid_obj_file(n: int, width_m: float, length_m: float) -> Path:
    """Path of the OBJ for this grid, writing it (atomically) if it is not there yet."""
    target = cache_dir() / f"cloth_{n}_{width_m:.4f}_{length_m:.4f}.obj"
    if target.exists():
        return target
    fd, tmp = tempfile.mkstemp(dir=target.parent, prefix=f".{target.name}.")
    try:
        with os.fdopen(fd, "w") as handle:
            handle.write(grid_obj_text(n, width_m, length_m))
        os.replace(tmp, target)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return target
