"""Progress of a long batch on stderr: done / total, the running goal rate, time left.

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
from typing import IO, Any


class Progress:
    """Counts finished episodes and prints a progress line for each (unless quiet)."""

    def __init__(self, total: int, quiet: bool = False, stream: IO[str] | None = None) -> None:
        self.total = total
        self.quiet = quiet
        self.stream = stream if stream is not None else sys.stderr
        self.done = 0
        self.separated = 0
        self._start = time.monotonic()
        self._run_here = 0

    def resumed(self, rows: Iterable[dict[str, Any]]) -> None:
        """Count episodes finished by an earlier run (``--resume``)."""
        before = self.done
        for row in rows:
            self.done += 1
            self.separated += bool(row["separated"])
        if self.done > before:
            self._print(f"resumed: {self.done - before} episodes already have a complete log")

    def finished(self, row: dict[str, Any]) -> None:
        """Count one episode finished in this run and print where the batch stands."""
        self.done += 1
        self._run_here += 1
        self.separated += bool(row["separated"])
        elapsed = time.monotonic() - self._start
        left = (self.total - self.done) * elapsed / self._run_here
        rate = 100.0 * self.separated / self.done
        self._print(
            f"[{self.done}/{self.total}] separated {self.separated} ({rate:.0f} %), "
            f"about {_duration(left)} left"
        )

    def _print(self, text: str) -> None:
        if not self.quiet:
            print(text, file=self.stream, flush=True)


def _duration(seconds: float) -> str:
    if seconds < 90:
        return f"{seconds:.0f} s"
    if seconds < 5400:
        return f"{seconds / 60:.0f} min"
    return f"{seconds / 3600:.1f} h"
