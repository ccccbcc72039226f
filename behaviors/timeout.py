"""A timeout decorator on simulation time (py_trees' ``Timeout`` uses the wall clock)."""

from __future__ import annotations

from typing import Any

import py_trees
from py_trees.common import Status

from behaviors.clock import SimClock


class SimTimeout(py_trees.decorators.Decorator):
    """Fail the child if it is still RUNNING after ``timeout_s`` simulated seconds.

    Args:
        name: behaviour name.
        child: the decorated behaviour.
        timeout_s: simulated seconds, measured on the :class:`SimClock` given to ``setup``.
    """

    def __init__(self, name: str, child: py_trees.behaviour.Behaviour, timeout_s: float) -> None:
        super().__init__(name=name, child=child)
        self.timeout_s = timeout_s
        self._clock: SimClock | None = None
        self._start_s = 0.0

    def setup(self, **kwargs: Any) -> None:
        """Take the simulation clock (``clock=``)."""
        self._clock = kwargs["clock"]

    def _now(self) -> float:
        if self._clock is None:
            raise RuntimeError(f"{self.name}: setup(clock=...) was not called")
        return self._clock.time_s

    def initialise(self) -> None:
        """Start counting simulated time."""
        self._start_s = self._now()
        self.feedback_message = ""

    def update(self) -> Status:
        """Reflect the child, or FAILURE once the simulated time is up."""
        elapsed = self._now() - self._start_s
        if self.decorated.status == Status.RUNNING and elapsed >= self.timeout_s:
            self.feedback_message = f"timed out after {elapsed:.3f} s of simulated time"
            self.decorated.stop(Status.INVALID)
            return Status.FAILURE
        if self.decorated.status == Status.RUNNING:
            self.feedback_message = f"{elapsed:.3f}/{self.timeout_s:g} s sim"
        else:
            self.feedback_message = ""
        return self.decorated.status
