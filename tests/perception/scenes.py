"""Scene builders shared by the perception tests (synthetic, known answers)."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from perception.frame import AreaBounds, Frame, TableGeometry
from perception.synthetic import (
    PALETTE,
    TABLE,
    HeightField,
    add_layer,
    empty_table,
    look_down_camera,
    rectangle,
    render,
)

#: The stated noise levels the answers must survive: σ of the per-pixel depth
#: noise (Kinect at ~1 m is 1-2 mm), the fraction of single-pixel depth spikes
#: (±10 cm) and σ of the colour noise (0-255 levels).
DEPTH_NOISE_M = 0.0015
SPIKE_FRACTION = 0.001
COLOR_NOISE = 3.0


#: The default scene's table with areas that meet at x = 0 (as the twin's meet at
#: y = 0): no strip of table between them.
MEETING = TableGeometry(
    top_z=TABLE.top_z,
    left=AreaBounds(-0.55, 0.0, -0.35, 0.35),
    right=AreaBounds(0.0, 0.55, -0.35, 0.35),
)


def shoot(
    field: HeightField,
    rng: np.random.Generator | None = None,
    noisy: bool = False,
    table: TableGeometry = TABLE,
) -> Frame:
    """Render ``field`` with the default 640×480 look-down camera, optionally with noise."""
    k, pose = look_down_camera()
    if not noisy:
        return render(field, k, pose, table=table)
    return render(
        field,
        k,
        pose,
        table=table,
        rng=rng,
        depth_noise_m=DEPTH_NOISE_M,
        spike_fraction=SPIKE_FRACTION,
        color_noise=COLOR_NOISE,
    )


def gaussian_fold(
    field: HeightField, point: tuple[float, float], angle: float, height: float, sigma: float
) -> NDArray[np.float64]:
    """A straight fold with a Gaussian profile across it (metres)."""
    x, y = field.grid()
    d = -np.sin(angle) * (x - point[0]) + np.cos(angle) * (y - point[1])
    out: NDArray[np.float64] = height * np.exp(-(d**2) / (2 * sigma**2))
    return out


def patches(field: HeightField, area: str, k: int, first_colour: int = 0) -> HeightField:
    """``k`` (≤ 6) separate flat 1 cm thick patches in distinct colours in one area."""
    bounds = TABLE.left if area == "left" else TABLE.right
    sx = (bounds.x_max - bounds.x_min) / 2
    sy = (bounds.y_max - bounds.y_min) / 3
    for n in range(k):
        i, j = divmod(n, 3)
        cx = bounds.x_min + sx * (i + 0.5)
        cy = bounds.y_min + sy * (j + 0.5)
        shape = rectangle(field, (cx, cy), (0.14, 0.12), 0.3 * n, 0.01)
        field = add_layer(field, shape, PALETTE[(first_colour + n) % len(PALETTE)])
    return field


def strip(
    field: HeightField,
    x_from: float,
    x_to: float,
    y: float = 0.0,
    width: float = 0.12,
    colour: int = 0,
    thickness: float = 0.01,
) -> HeightField:
    """A flat garment from world ``x_from`` to ``x_to`` (m), ``width`` across, centred on ``y``.

    Placed over the border (the default areas leave x in (−0.05, 0.05) between
    them) it lies across it; placed between them, on neither area.
    """
    centre = ((x_from + x_to) / 2, y)
    shape = rectangle(field, centre, (x_to - x_from, width), 0.0, thickness)
    return add_layer(field, shape, PALETTE[colour % len(PALETTE)])


def table() -> HeightField:
    """The empty table."""
    return empty_table()


def draped(sheet: NDArray[np.float64], extra: NDArray[np.float64]) -> NDArray[np.float64]:
    """``sheet`` raised by ``extra`` where the sheet is (0 elsewhere)."""
    return np.where(sheet > 0, sheet + extra, 0.0)
