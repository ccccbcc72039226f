"""Run one program as a child process and measure it: wall time and peak memory.

Both solvers of ``clothsep bench solver --peer`` run this way, so their peak
memory is measured alike.  A process's ``ru_maxrss`` counts the memory of the
process it was forked from as it stood at ``exec`` (all of this Python
process's, with ``vfork``), so the program is not started from here: a
small launcher (``python -I -S``, standard library only) forks it and
reports the ``rusage`` that ``wait4`` returns for it.  The peak is then the
program's own, with the few MB a fork of the launcher starts with as its
floor.
"""

from __future__ import annotations

import math
import os
import signal
import subprocess
import sys
import tempfile
import threading
import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

#: ``ru_maxrss`` unit in bytes: kibibytes on Linux, bytes on macOS.
_MAXRSS_UNIT = 1 if sys.platform == "darwin" else 1024

#: The launcher: ``REPORT PROGRAM ARGS...``; forks and execs the program, waits
#: for it, writes ``wait-status maxrss`` to REPORT, exits with its exit code.
_LAUNCHER = """
import os, sys
report, argv = sys.argv[1], sys.argv[2:]
pid = os.fork()
if pid == 0:
    try:
        os.execvp(argv[0], argv)
    finally:
        os._exit(127)
_, status, usage = os.wait4(pid, 0)
with open(report, "w") as stream:
    stream.write(f"{status} {usage.ru_maxrss}")
sys.exit(os.waitstatus_to_exitcode(status) % 256)
"""


@dataclass(frozen=True)
class ChildRun:
    """What one child process did.

    Attributes:
        argv: the command line run.
        returncode: its exit status (negative: killed by that signal).
        stdout: what it printed on standard output (UTF-8, errors replaced).
        stderr: what it printed on standard error.
        seconds: wall time from start to exit (the launcher's start included), seconds.
        peak_mb: its peak resident set size, MB (10⁶ bytes); NaN if it was killed.
        killed: True if it outlived ``kill_after`` and was killed.
    """

    argv: tuple[str, ...]
    returncode: int
    stdout: str
    stderr: str
    seconds: float
    peak_mb: float
    killed: bool


def run_child(argv: Sequence[str], kill_after: float, cwd: str | None = None) -> ChildRun:
    """Run ``argv`` to its end (or kill it after ``kill_after`` seconds) and measure it.

    Args:
        argv: the program and its arguments (a program name is looked up on PATH).
        kill_after: seconds after which it is killed (SIGKILL, with the launcher).
        cwd: its working directory (default: ours).

    Raises:
        OSError: the launcher cannot be started.
    """
    with (
        tempfile.TemporaryDirectory(prefix="clothsep-child-") as tmp,
        tempfile.TemporaryFile() as out,
        tempfile.TemporaryFile() as err,
    ):
        report = Path(tmp) / "report"
        launcher = [sys.executable, "-I", "-S", "-c", _LAUNCHER, str(report), *argv]
        start = time.perf_counter()
        child = subprocess.Popen(
            launcher,
            stdout=out,
            stderr=err,
            stdin=subprocess.DEVNULL,
            cwd=cwd,
            start_new_session=True,
        )
        killed = threading.Event()

        def kill() -> None:
            killed.set()
            os.killpg(child.pid, signal.SIGKILL)

        timer = threading.Timer(kill_after, kill)
        timer.start()
        try:
            child.wait()
        finally:
            timer.cancel()
        seconds = time.perf_counter() - start
        returncode, peak_mb = child.returncode, math.nan
        if report.is_file():
            status, maxrss = (int(word) for word in report.read_text().split())
            returncode = os.waitstatus_to_exitcode(status)
            peak_mb = maxrss * _MAXRSS_UNIT / 1e6
        out.seek(0)
        err.seek(0)
        stdout = out.read().decode("utf-8", "replace")
        stderr = err.read().decode("utf-8", "replace")
    return ChildRun(
        argv=tuple(argv),
        returncode=returncode,
        stdout=stdout,
        stderr=stderr,
        seconds=seconds,
        peak_mb=peak_mb,
        killed=killed.is_set(),
    )
