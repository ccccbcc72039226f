"""Running a child process: its output, exit status and its own peak memory."""

from __future__ import annotations

import sys

from planning.child_run import run_child


def test_output_and_exit_status_are_kept() -> None:
    code = "import sys; print('out'); print('err', file=sys.stderr); sys.exit(3)"
    run = run_child([sys.executable, "-c", code], kill_after=60)
    assert (run.returncode, run.stdout, run.stderr, run.killed) == (3, "out\n", "err\n", False)


def test_peak_memory_is_the_childs_own() -> None:
    ballast = bytearray(300_000_000)  # this process's memory must not count as the child's
    ballast[::4096] = b"x" * len(ballast[::4096])
    fill = "b = bytearray(200_000_000); b[::4096] = b'x' * len(b[::4096])"
    big = run_child([sys.executable, "-c", fill], 60)
    small = run_child([sys.executable, "-c", "pass"], 60)
    assert big.peak_mb >= 200 > small.peak_mb  # a later, smaller child is not given the max
    assert small.peak_mb < 100 and len(ballast) == 300_000_000


def test_a_program_that_cannot_be_started_exits_127() -> None:
    run = run_child(["/nonexistent/program"], 60)
    assert run.returncode == 127 and not run.killed


def test_a_child_past_its_time_is_killed() -> None:
    run = run_child([sys.executable, "-c", "import time; time.sleep(60)"], kill_after=0.5)
    assert run.killed and run.returncode < 0
