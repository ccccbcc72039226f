"""Simulation time for the tree: one tick ↔ one physics step, never wall-clock time."""

from __future__ import annotations

from collections.abc import Callable


class LockstepError(RuntimeError):
    """More than one physics step happened during one tick."""


class SimClock:
    """Simulated time, read from the twin's physics-step counter.

    Motion leaves ask :meth:`may_step` before stepping the twin; the episode
    runner calls :meth:`begin_tick` before each tick and :meth:`end_tick`
    after it, idling the twin one step when nothing stepped, so that tick
    *k* is physics step *k*.

    Args:
        time_step_s: simulated seconds per physics step.
        steps: returns the physics steps the twin has taken so far.
    """

    def __init__(self, time_step_s: float, steps: Callable[[], int]) -> None:
        if not time_step_s > 0:
            raise ValueError(f"time_step_s must be > 0, got {time_step_s}")
        self.time_step_s = time_step_s
        self._steps = steps
        self._tick_start = steps()

    @property
    def steps(self) -> int:
        """Physics steps taken so far."""
        return self._steps()

    @property
    def time_s(self) -> float:
        """Simulated seconds elapsed (steps × time step)."""
        return self._steps() * self.time_step_s

    def begin_tick(self) -> None:
        """A new tick starts: one step is allowed again."""
        self._tick_start = self._steps()

    def may_step(self) -> bool:
        """Has nothing stepped the simulation during this tick yet?"""
        return self._steps() == self._tick_start

    def end_tick(self) -> bool:
        """Check the tick stepped at most once; True if it stepped (once)."""
        taken = self._steps() - self._tick_start
        if taken > 1:
            raise LockstepError(f"{taken} physics steps in one tick: lockstep broken")
        return taken == 1
