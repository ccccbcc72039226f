"""Matplotlib figures as PNG files, written atomically.

Import ``plt`` from here: the Agg backend (headless) is chosen before pyplot loads.
"""

from __future__ import annotations

import io
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

from perception.files import write_bytes_atomic


def write_figure_png(fig: Any, path: Path, dpi: int = 100) -> None:
    """Render ``fig`` to ``path`` as PNG (a reader never sees half a file), then close it."""
    buffer = io.BytesIO()
    try:
        fig.savefig(buffer, format="png", dpi=dpi)
    finally:
        plt.close(fig)
    write_bytes_atomic(path, buffer.getvalue(), make_parents=True)
