"""The RGB-D frame record and its ``.npz`` file format.

Frames are what any RGB-D source (the twin's camera, a real Kinect) hands to
perception.  Coordinates:

- *camera frame*: OpenCV convention, x right, y down, z forward (metres).
- *world frame*: the scene's; z up.  ``camera_pose`` maps camera → world.
- *table frame*: the world frame shifted so the table top is ``z = 0``;
  heights above the table are table-frame z.

File format (``numpy.savez_compressed``), one array per key:

=================  =======================  ==================================
key                dtype / shape            meaning
=================  =======================  ==================================
``color``          uint8 ``(H, W, 3)``      RGB
``depth``          float32 ``(H, W)``       metres along the optical axis;
                                            0 or NaN where there is no return
``intrinsics``     float64 ``(4,)``         fx, fy, cx, cy in pixels
``camera_pose``    float64 ``(4, 4)``       world_from_camera rigid transform
``table_top_z``    float64 ``()``           table top height in world, metres
``left_area``      float64 ``(4,)``         x_min, x_max, y_min, y_max (world, m)
``right_area``     float64 ``(4,)``         x_min, x_max, y_min, y_max (world, m)
``format``         str ``()``               ``"clothsep-frame/1"``
=================  =======================  ==================================
"""

from __future__ import annotations

import io
import os
import zipfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from perception.errors import PerceptionInputError
from perception.files import write_bytes_atomic

FORMAT = "clothsep-frame/1"


@dataclass(frozen=True)
class Intrinsics:
    """Pinhole intrinsics in pixels (no distortion)."""

    fx: float
    fy: float
    cx: float
    cy: float


@dataclass(frozen=True)
class AreaBounds:
    """An axis-aligned rectangle on the table, world x/y in metres."""

    x_min: float
    x_max: float
    y_min: float
    y_max: float

    def contains(self, x: NDArray[np.float64], y: NDArray[np.float64]) -> NDArray[np.bool_]:
        """Element-wise: is (x, y) inside the rectangle (edges included)?"""
        return (x >= self.x_min) & (x <= self.x_max) & (y >= self.y_min) & (y <= self.y_max)


@dataclass(frozen=True)
class TableGeometry:
    """Where the table top is and where its two areas lie (world frame)."""

    top_z: float
    left: AreaBounds
    right: AreaBounds


@dataclass(frozen=True, eq=False)
class Frame:
    """One RGB-D frame with what is needed to put it in the table frame.

    Attributes:
        color: ``(H, W, 3)`` uint8 RGB.
        depth: ``(H, W)`` float32, metres along the optical axis; 0 or NaN = no return.
        intrinsics: pinhole intrinsics, pixels.
        camera_pose: ``(4, 4)`` float64 world_from_camera (OpenCV camera axes).
        table: table top height and area bounds.
    """

    color: NDArray[np.uint8]
    depth: NDArray[np.float32]
    intrinsics: Intrinsics
    camera_pose: NDArray[np.float64]
    table: TableGeometry

    @property
    def shape(self) -> tuple[int, int]:
        """(H, W) in pixels."""
        h, w = self.depth.shape
        return int(h), int(w)


def _area_array(area: AreaBounds) -> NDArray[np.float64]:
    return np.array([area.x_min, area.x_max, area.y_min, area.y_max], dtype=np.float64)


def save_frame(path: str | os.PathLike[str], frame: Frame) -> None:
    """Write ``frame`` to ``path`` (``.npz``) atomically: a reader never sees half a file."""
    i = frame.intrinsics
    buffer = io.BytesIO()
    np.savez_compressed(
        buffer,
        color=np.ascontiguousarray(frame.color, dtype=np.uint8),
        depth=np.ascontiguousarray(frame.depth, dtype=np.float32),
        intrinsics=np.array([i.fx, i.fy, i.cx, i.cy], dtype=np.float64),
        camera_pose=np.asarray(frame.camera_pose, dtype=np.float64),
        table_top_z=np.float64(frame.table.top_z),
        left_area=_area_array(frame.table.left),
        right_area=_area_array(frame.table.right),
        format=np.array(FORMAT),
    )
    write_bytes_atomic(path, buffer.getvalue(), make_parents=True)


def _field(
    path: Path, data: dict[str, NDArray[np.generic]], key: str, shape: tuple[int, ...] | None
) -> NDArray[np.generic]:
    if key not in data:
        raise PerceptionInputError(f"{path}: field '{key}' is missing (see perception.frame)")
    value = data[key]
    if shape is not None and value.shape != shape:
        raise PerceptionInputError(
            f"{path}: field '{key}' has shape {value.shape}, expected {shape}"
        )
    return value


def _area(path: Path, data: dict[str, NDArray[np.generic]], key: str) -> AreaBounds:
    x0, x1, y0, y1 = (float(v) for v in _field(path, data, key, (4,)))
    if not (x0 < x1 and y0 < y1):
        raise PerceptionInputError(
            f"{path}: field '{key}' must be x_min < x_max, y_min < y_max, got {[x0, x1, y0, y1]}"
        )
    return AreaBounds(x0, x1, y0, y1)


def load_frame(path: str | os.PathLike[str]) -> Frame:
    """Read a frame written by :func:`save_frame` (or any source following the format).

    Raises:
        PerceptionInputError: naming the file and the field, if anything is missing,
            mis-shaped or of the wrong type.
    """
    source = Path(path)
    try:
        with np.load(source, allow_pickle=False) as npz:
            data = {key: npz[key] for key in npz.files}
    except FileNotFoundError:
        raise PerceptionInputError(f"{source}: no such frame file") from None
    except (OSError, ValueError, zipfile.BadZipFile) as error:
        raise PerceptionInputError(f"{source}: not a .npz frame file ({error})") from None
    fmt = str(_field(source, data, "format", ()))
    if fmt != FORMAT:
        raise PerceptionInputError(f"{source}: field 'format' is {fmt!r}, expected {FORMAT!r}")
    depth = _field(source, data, "depth", None)
    if depth.ndim != 2 or depth.dtype != np.float32:
        raise PerceptionInputError(
            f"{source}: field 'depth' must be float32 (H, W), got {depth.dtype} {depth.shape}"
        )
    color = _field(source, data, "color", (*depth.shape, 3))
    if color.dtype != np.uint8:
        raise PerceptionInputError(f"{source}: field 'color' must be uint8, got {color.dtype}")
    fx, fy, cx, cy = (float(v) for v in _field(source, data, "intrinsics", (4,)))
    if fx <= 0 or fy <= 0:
        raise PerceptionInputError(f"{source}: field 'intrinsics' needs fx, fy > 0")
    pose = _field(source, data, "camera_pose", (4, 4)).astype(np.float64)
    if not np.all(np.isfinite(pose)) or not np.allclose(pose[3], [0, 0, 0, 1]):
        raise PerceptionInputError(
            f"{source}: field 'camera_pose' must be a finite rigid 4x4 transform"
        )
    table = TableGeometry(
        top_z=float(_field(source, data, "table_top_z", ())),
        left=_area(source, data, "left_area"),
        right=_area(source, data, "right_area"),
    )
    return Frame(
        color=color.astype(np.uint8),
        depth=depth.astype(np.float32),
        intrinsics=Intrinsics(fx, fy, cx, cy),
        camera_pose=pose,
        table=table,
    )
