"""A timeout decorator on simulation time (py_trees' ``Timeout`` uses the wall clock)."""

from __future__ import annotations

import math
from typing import Any

import py_trees
from py_trees.common import Status

from behaviors.executive.clock import SimClock
from behaviors.executive.fast_tick import FastDecorator


class SimTimeout(FastDecorator):
    """Fail the child if it is still RUNNING after ``timeout_s`` simulated seconds.

    Simulated time is counted in ticks: the runner ticks in lockstep with the
    physics (one tick, one step of ``time_step_s``), so ``k`` ticks since
    ``initialise`` are ``k * time_step_s`` simulated seconds (the first
    tick's step may have gone to the motion before, so the child may get one
    step less); counting is cheaper than reading the twin's step counter on
    every tick.  On the tick
    the limit is reached a still running child is stopped (INVALID: a motion
    leaf cancels its motion) and the decorator fails with the reason.

    Args:
        name: behaviour name.
        child: the decorated behaviour.
        timeout_s: simulated seconds (> 0); the step length comes from the
            :class:`SimClock` given to ``setup``.
    """

    def __init__(self, name: str, child: py_trees.behaviour.Behaviour, timeout_s: float) -> None:
        super().__init__(name=name, child=child)
        if not timeout_s > 0:
            raise ValueError(f"{name}: timeout_s must be > 0, got {timeout_s}")
        self.timeout_s = timeout_s
        self._time_step_s = 0.0
        self._limit_ticks = 0
        self._ticks = 0
        self._running_message = f"running, fails after {timeout_s:g} s sim"

    def setup(self, **kwargs: Any) -> None:
        """Take the simulation clock (``clock=``)."""
        clock: SimClock = kwargs["clock"]
        self._time_step_s = clock.time_step_s
        # the smallest tick count whose simulated time reaches the timeout
        self._limit_ticks = max(1, math.ceil(self.timeout_s / clock.time_step_s - 1e-9))

    def initialise(self) -> None:
        """Start counting ticks."""
        if self._limit_ticks == 0:
            raise RuntimeError(f"{self.name}: setup(clock=...) was not called")
        self._ticks = 0
        self.feedback_message = ""

    def update(self) -> Status:
        """Reflect the child, or FAILURE once the simulated time is up."""
        self._ticks += 1
        status = self.decorated.status
        if status is not Status.RUNNING:
            self.feedback_message = ""
            return status
        if self._ticks >= self._limit_ticks:
            elapsed = self._ticks * self._time_step_s
            self.feedback_message = f"timed out after {elapsed:.3f} s of simulated time"
            self.decorated.stop(Status.INVALID)
            return Status.FAILURE
        # a constant: formatting the elapsed time on every tick would cost more than the rest
        self.feedback_message = self._running_message
        return status
