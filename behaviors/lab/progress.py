"""Progress of a long batch on stderr: done / total, a running rate, time left.

One line per finished episode (a batch of hundreds of episodes finishes one
every few seconds at most, so lines beat a redrawn bar in logs and ``nohup``
files).  The estimate of time left is the mean wall time per episode
finished in this run times the episodes left, divided by nothing else: it
already reflects the workers running side by side.
"""

from __future__ import annotations

import sys
import time
from collections.abc import Iterable
from typing import IO


class Progress:
    """Counts finished jobs and prints a progress line for each (unless quiet).

    ``counted``: what the running rate counts ("separated" for episodes; ``""``
    prints no rate).
    """

    def __init__(
        self,
        total: int,
        quiet: bool = False,
        stream: IO[str] | None = None,
        counted: str = "separated",
        unit: str = "episodes",
    ) -> None:
        self.total = total
        self.quiet = quiet
        self.stream = stream if stream is not None else sys.stderr
        self.counted = counted
        self.unit = unit
        self.done = 0
        self.separated = 0
        self._start = time.monotonic()
        self._run_here = 0

    def resumed(self, successes: Iterable[bool]) -> None:
        """Count jobs finished by an earlier run (``--resume``): one flag each."""
        before = self.done
        for ok in successes:
            self.done += 1
            self.separated += bool(ok)
        if self.done > before:
            self._print(f"resumed: {self.done - before} {self.unit} were already done")

    def finished(self, success: bool = False) -> None:
        """Count one job finished in this run and print where the batch stands."""
        self.done += 1
        self._run_here += 1
        self.separated += bool(success)
        elapsed = time.monotonic() - self._start
        left = (self.total - self.done) * elapsed / self._run_here
        rate = ""
        if self.counted:
            share = 100.0 * self.separated / self.done
            rate = f" {self.counted} {self.separated} ({share:.0f} %),"
        self._print(f"[{self.done}/{self.total}]{rate} about {_duration(left)} left")

    def _print(self, text: str) -> None:
        if not self.quiet:
            print(text, file=self.stream, flush=True)


def _duration(seconds: float) -> str:
    if seconds < 90:
        return f"{seconds:.0f} s"
    if seconds < 5400:
        return f"{seconds / 60:.0f} min"
    return f"{seconds / 3600:.1f} h"
