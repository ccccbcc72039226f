"""The watchdog: checks every simulation step for physics going wrong.

It raises a named :class:`twin.errors.TwinFault` with the step and the body:

- :class:`ExplodingNodesFault` — a node is NaN, beyond ``MAX_COORD_M`` of the
  origin, or moved faster than ``MAX_NODE_SPEED_M_S`` in one step;
- :class:`ThroughTableFault` — a node over the table top lies more than
  ``THROUGH_TABLE_M`` below it;
- :class:`HandStuckFault` — raised by motions (:func:`check_budget`) when a
  motion is still running past its step budget.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray

from twin import layout
from twin.errors import ExplodingNodesFault, HandStuckFault, ThroughTableFault

MAX_COORD_M = 5.0
MAX_NODE_SPEED_M_S = 30.0
#: Contact in a heap pushes nodes up to ~12 mm into the table transiently; deeper is a fault.
THROUGH_TABLE_M = 0.03


class Watchdog:
    """Remembers the previous node positions; :meth:`check` once per step."""

    def __init__(self, time_step_s: float) -> None:
        self.dt = time_step_s
        self._previous: list[NDArray[np.float64]] | None = None
        self.max_speed_m_s = 0.0
        self.p95_speed_m_s = 0.0
        self.centroid_speed_m_s = 0.0

    def reset(self) -> None:
        """Forget the previous step (after garments are created or removed)."""
        self._previous = None
        self.max_speed_m_s = 0.0
        self.p95_speed_m_s = 0.0
        self.centroid_speed_m_s = 0.0

    def check(self, step: int, bodies: Sequence[int], nodes: Sequence[NDArray[np.float64]]) -> None:
        """Raise a TwinFault if any garment's nodes are broken.

        Updates ``max_speed_m_s`` (fastest node), ``p95_speed_m_s`` (95th
        percentile of all nodes' speeds) and ``centroid_speed_m_s`` (fastest
        garment centroid), m/s, over this step.
        """
        x0, x1, y0, y1 = layout.TABLE_EXTENT
        fastest = 0.0
        centroid = 0.0
        speeds: list[NDArray[np.float64]] = []
        for k, (body, pts) in enumerate(zip(bodies, nodes, strict=True)):
            if not np.all(np.isfinite(pts)):
                raise ExplodingNodesFault(step, body, "node position is NaN or infinite")
            far = float(np.abs(pts).max())
            if far > MAX_COORD_M:
                raise ExplodingNodesFault(step, body, f"a node is {far:.2f} m from the origin")
            over = (pts[:, 0] > x0) & (pts[:, 0] < x1) & (pts[:, 1] > y0) & (pts[:, 1] < y1)
            sunk = over & (pts[:, 2] < layout.TABLE_TOP_Z - THROUGH_TABLE_M)
            if np.any(sunk):
                z = float(pts[sunk, 2].min())
                raise ThroughTableFault(
                    step, body, f"{int(sunk.sum())} nodes below the table top (lowest z={z:.3f} m)"
                )
            if self._previous is not None and len(self._previous[k]) == len(pts):
                node_speed = np.linalg.norm(pts - self._previous[k], axis=1) / self.dt
                speeds.append(node_speed)
                speed = float(node_speed.max())
                moved = pts.mean(axis=0) - self._previous[k].mean(axis=0)
                centroid = max(centroid, float(np.linalg.norm(moved)) / self.dt)
                if speed > MAX_NODE_SPEED_M_S:
                    raise ExplodingNodesFault(step, body, f"a node moved at {speed:.1f} m/s")
                fastest = max(fastest, speed)
        self._previous = [p.copy() for p in nodes]
        self.max_speed_m_s = fastest
        self.centroid_speed_m_s = centroid
        self.p95_speed_m_s = float(np.percentile(np.concatenate(speeds), 95)) if speeds else 0.0


def check_budget(step: int, body: int, motion: str, steps: int, budget: int) -> None:
    """Raise HandStuckFault if ``motion`` has run ``steps`` > ``budget`` steps."""
    if steps > budget:
        raise HandStuckFault(step, body, f"{motion} still running after {budget} steps")
