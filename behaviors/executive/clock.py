"""Simulated time for the tree: one tick ↔ one physics step, never wall-clock time."""

from __future__ import annotations

from collections.abc import Callable


class LockstepError(RuntimeError):
    """More than one physics step happened during one tick."""


class SimClock:
    """Simulated time, read from the twin's physics-step counter.

    Lockstep, tick *k* is physics step *k*: a motion leaf steps its motion
    only after :meth:`claim_step` grants it the tick's one step; the episode
    runner calls :meth:`end_tick` after each tick (which checks the twin
    stepped at most once and opens the next tick) and, when nothing stepped,
    idles the twin one step and calls :meth:`after_idle`.  The twin's counter
    is read once per tick (in ``end_tick``), not by every behaviour.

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
        self._claimed = False

    @property
    def steps(self) -> int:
        """Physics steps taken so far."""
        return self._steps()

    @property
    def time_s(self) -> float:
        """Simulated seconds elapsed (steps × time step)."""
        return self._steps() * self.time_step_s

    def claim_step(self) -> bool:
        """Take this tick's one motion step; False if a motion has stepped in this tick already.

        One ``Motion.step`` call per tick: a motion that ends without a
        physics step (refused before moving) still uses up the tick, and the
        runner idles the twin instead.
        """
        if self._claimed:
            return False
        self._claimed = True
        return True

    def end_tick(self) -> bool:
        """Check the tick stepped at most once and start the next; True if it stepped (once)."""
        now = self._steps()
        taken = now - self._tick_start
        if taken > 1:
            raise LockstepError(f"{taken} physics steps in one tick: lockstep broken")
        self._tick_start = now
        self._claimed = False
        return taken == 1

    def after_idle(self) -> None:
        """The runner idled the twin one step after a tick: the next tick starts after it."""
        self._tick_start = self._steps()
