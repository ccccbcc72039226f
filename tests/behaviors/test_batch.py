"""The local process pool: fresh process per job, results in job order, failures named."""

from __future__ import annotations

import os
import time

import pytest

from behaviors.batch import BatchError, run_batch


def square_later(x: int) -> tuple[int, int]:
    """``(x*x, pid)``, finishing later for smaller ``x`` (so completion order is reversed)."""
    time.sleep(0.4 - 0.15 * x)
    return x * x, os.getpid()


def fail_on_one(x: int) -> int:
    if x == 1:
        raise RuntimeError("job one broke")
    return x


def test_results_come_back_in_job_order_each_from_a_fresh_process() -> None:
    seen: list[int] = []
    results = run_batch(square_later, [0, 1, 2], workers=2, on_result=lambda i, r: seen.append(i))
    assert [r[0] for r in results] == [0, 1, 4]
    pids = {r[1] for r in results}
    assert len(pids) == 3 and os.getpid() not in pids  # one process per job, none reused
    assert sorted(seen) == [0, 1, 2]


def test_a_failing_job_is_named() -> None:
    with pytest.raises(BatchError, match=r"job 1 \(1\) failed: job one broke"):
        run_batch(fail_on_one, [0, 1, 2], workers=1)


def test_workers_must_be_positive() -> None:
    with pytest.raises(ValueError, match="workers must be >= 1"):
        run_batch(fail_on_one, [0], workers=0)
