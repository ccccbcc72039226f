"""The watchdog: checks every simulation step for physics going wrong.

It raises a named :class:`twin.errors.TwinFault` with the step and the body:

- :class:`ExplodingNodesFault` — a node is NaN, beyond ``MAX_COORD_M`` of the
  origin, or moved faster than ``MAX_NODE_SPEED_M_S`` in one step;
- :class:`ThroughTableFault` — a node over the table top lies more than
  ``FELL_THROUGH_M`` below it, or nodes have lain more than ``THROUGH_TABLE_M``
  below it for longer than ``SUNK_FOR_S`` on end.  Shallower and shorter dips
  are the soft cloth–table contact giving way for a moment (cloth that falls
  from the hand pushes nodes up to ~5 cm in, back above 3 cm within ~0.1 s and
  out within ~0.5 s); they are counted (``dips``, ``deepest_sink_m``), not
  raised;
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
#: Contact in a heap pushes nodes up to ~12 mm into the table transiently; deeper is a dip.
THROUGH_TABLE_M = 0.03
#: A dip (a node deeper than THROUGH_TABLE_M at every step) lasting longer is a fault, s.
SUNK_FOR_S = 0.25
#: A node deeper than this under the table top has gone through it: a fault at once, metres.
FELL_THROUGH_M = 0.10


class Watchdog:
    """Remembers the previous node positions; :meth:`check` once per step.

    ``at_rest_speed_m_s``: a garment whose fastest node is slower counts as at rest
    (``garments_at_rest``, and per garment ``resting``), m/s.
    """

    def __init__(self, time_step_s: float, at_rest_speed_m_s: float = 0.03) -> None:
        self.dt = time_step_s
        self.at_rest_speed_m_s = at_rest_speed_m_s
        self._previous: NDArray[np.float64] | None = None
        self._previous_sizes: tuple[int, ...] = ()
        self._sunk_steps = 0
        self._sunk_limit = round(SUNK_FOR_S / time_step_s)
        self.max_speed_m_s = 0.0
        self._node_speed: NDArray[np.float64] | None = None
        self._p95: float | None = 0.0
        self.centroid_speed_m_s = 0.0
        #: garments whose fastest node moved slower than ``at_rest_speed_m_s`` this step
        self.garments_at_rest = 0
        #: (garments,) per garment (the order of the nodes checked), is it at rest this
        #: step; empty on a step with no previous one
        self.resting: NDArray[np.bool_] = np.zeros(0, dtype=bool)
        #: dips that ended without a fault, since the watchdog was made
        self.dips = 0
        #: the deepest a node over the table has lain under its top in a dip (or a fault), metres
        self.deepest_sink_m = 0.0

    def reset(self) -> None:
        """Forget the previous step (after garments are created or removed)."""
        self._previous = None
        self._previous_sizes = ()
        self._sunk_steps = 0
        self.max_speed_m_s = 0.0
        self._node_speed = None
        self._p95 = 0.0
        self.centroid_speed_m_s = 0.0
        self.garments_at_rest = 0
        self.resting = np.zeros(0, dtype=bool)

    @property
    def p95_speed_m_s(self) -> float:
        """95th percentile of all nodes' speeds over the last step, m/s (0 on a step
        with no previous one); computed when first asked for, since most steps never
        need it."""
        if self._p95 is None:
            assert self._node_speed is not None
            self._p95 = float(np.percentile(self._node_speed, 95))
        return self._p95

    def check(self, step: int, bodies: Sequence[int], nodes: Sequence[NDArray[np.float64]]) -> None:
        """Raise a TwinFault if any garment's nodes are broken.

        Updates ``max_speed_m_s`` (fastest node), ``p95_speed_m_s`` (95th
        percentile of all nodes' speeds) and ``centroid_speed_m_s`` (fastest
        garment centroid), m/s, over this step, and ``garments_at_rest`` (0 on a
        step with no previous one to compare with).  All garments are checked in one
        array; the garment is looked up only when a check fails.
        """
        if not nodes:
            self.reset()
            return
        sizes = tuple(len(p) for p in nodes)
        pts = np.concatenate(nodes)
        starts = np.cumsum((0, *sizes[:-1]))

        def owner(flags: NDArray[np.bool_]) -> int:
            first = int(np.argmax(flags))
            return bodies[int(np.searchsorted(starts, first, side="right")) - 1]

        # one reduction answers "all finite and near" (a NaN makes the max NaN)
        if not float(np.abs(pts).max()) <= MAX_COORD_M:
            finite = np.asarray(np.isfinite(pts).all(axis=1))
            if not finite.all():
                raise ExplodingNodesFault(step, owner(~finite), "node position is NaN or infinite")
            far = np.abs(pts).max(axis=1)
            body = owner(far > MAX_COORD_M)
            raise ExplodingNodesFault(step, body, f"a node is {far.max():.2f} m from the origin")
        z = pts[:, 2]
        deep_z = layout.TABLE_TOP_Z - THROUGH_TABLE_M
        if float(z.min()) < deep_z:
            x0, x1, y0, y1 = layout.TABLE_EXTENT
            x, y = pts[:, 0], pts[:, 1]
            sunk = (x > x0) & (x < x1) & (y > y0) & (y < y1) & (z < deep_z)
        else:
            sunk = None
        if sunk is not None and sunk.any():
            self._sunk_steps += 1
            depth = layout.TABLE_TOP_Z - float(z[sunk].min())
            self.deepest_sink_m = max(self.deepest_sink_m, depth)
            if depth > FELL_THROUGH_M or self._sunk_steps > self._sunk_limit:
                body = owner(sunk)
                k = bodies.index(body)
                mine = sunk[starts[k] : starts[k] + sizes[k]]
                lowest = float(nodes[k][mine, 2].min())
                seconds = self._sunk_steps * self.dt
                raise ThroughTableFault(
                    step,
                    body,
                    f"{int(mine.sum())} nodes below the table top (lowest z={lowest:.3f} m; "
                    f"nodes deeper than {THROUGH_TABLE_M:.2f} m for {seconds:.2f} s)",
                )
        elif self._sunk_steps:
            self.dips += 1
            self._sunk_steps = 0
        fastest = centroid = 0.0
        node_speed = None
        at_rest = 0
        resting = np.zeros(0, dtype=bool)
        previous = self._previous
        if previous is not None and sizes == self._previous_sizes:
            node_speed = np.sqrt(((pts - previous) ** 2).sum(axis=1)) / self.dt
            fastest = float(node_speed.max())
            if fastest > MAX_NODE_SPEED_M_S:
                body = owner(node_speed > MAX_NODE_SPEED_M_S)
                raise ExplodingNodesFault(step, body, f"a node moved at {fastest:.1f} m/s")
            moved = np.add.reduceat(pts - previous, starts, axis=0) / np.array(sizes)[:, None]
            centroid = float(np.sqrt((moved**2).sum(axis=1)).max()) / self.dt
            garment_fastest = np.maximum.reduceat(node_speed, starts)
            resting = garment_fastest < self.at_rest_speed_m_s
            at_rest = int(resting.sum())
        self._previous = pts
        self._previous_sizes = sizes
        self.max_speed_m_s = fastest
        self.centroid_speed_m_s = centroid
        self._node_speed = node_speed
        self._p95 = None if node_speed is not None else 0.0
        self.garments_at_rest = at_rest
        self.resting = resting


def check_budget(step: int, body: int, motion: str, steps: int, budget: int) -> None:
    """Raise HandStuckFault if ``motion`` has run ``steps`` > ``budget`` steps."""
    if steps > budget:
        raise HandStuckFault(step, body, f"{motion} still running after {budget} steps")
