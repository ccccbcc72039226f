"""Simulation time for the tree: one tick ↔ one physics step, never wall-clock time."""

from __future__ import annotations


class SimClock:
    """Counts physics steps and lets at most one happen per tick.

    Motion leaves ask :meth:`may_step` before stepping the twin and call
    :meth:`record_step` after; the episode runner calls :meth:`begin_tick`
    before each tick and idles the twin one step when no leaf stepped, so
    that tick *k* is simulation step *k*.

    Attributes:
        time_step_s: simulated seconds per physics step.
        steps: physics steps taken so far.
    """

    def __init__(self, time_step_s: float) -> None:
        if not time_step_s > 0:
            raise ValueError(f"time_step_s must be > 0, got {time_step_s}")
        self.time_step_s = time_step_s
        self.steps = 0
        self._stepped = False

    @property
    def time_s(self) -> float:
        """Simulated seconds elapsed (steps × time step)."""
        return self.steps * self.time_step_s

    def begin_tick(self) -> None:
        """A new tick starts: one step is allowed again."""
        self._stepped = False

    def may_step(self) -> bool:
        """Has nothing stepped the simulation during this tick yet?"""
        return not self._stepped

    @property
    def stepped(self) -> bool:
        """Did something step the simulation during this tick?"""
        return self._stepped

    def record_step(self) -> None:
        """One physics step was taken during this tick."""
        if self._stepped:
            raise RuntimeError("two physics steps in one tick: lockstep broken")
        self._stepped = True
        self.steps += 1
