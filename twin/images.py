"""Writing pictures: PNG files written atomically (temp file + rename)."""

from __future__ import annotations

import os

import cv2
import numpy as np
from numpy.typing import NDArray

from perception.files import write_bytes_atomic


def write_png(path: str | os.PathLike[str], rgb: NDArray[np.uint8]) -> None:
    """Write an (H, W, 3) uint8 RGB image as PNG; a reader never sees half a file."""
    ok, data = cv2.imencode(".png", np.ascontiguousarray(rgb[:, :, ::-1]))
    if not ok:
        raise OSError(f"{path}: PNG encoding failed")
    write_bytes_atomic(path, data.tobytes(), make_parents=True)
