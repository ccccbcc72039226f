"""The process pool and a real Ray cluster: a fresh process per job, results in job order."""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest

from behaviors.lab.batch import BatchError, ClusterError, run_batch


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


@pytest.mark.slow
def test_a_batch_on_a_ray_cluster_runs_each_job_in_its_own_worker(ray_cluster: str) -> None:
    seen: list[int] = []
    results = run_batch(
        square_later,
        [0, 1, 2],
        workers=1,
        cluster=ray_cluster,
        on_result=lambda i, r: seen.append(i),
    )
    assert [r[0] for r in results] == [0, 1, 4]
    pids = {r[1] for r in results}
    assert len(pids) == 3 and os.getpid() not in pids  # max_calls=1: no worker reused
    assert sorted(seen) == [0, 1, 2]
    with pytest.raises(BatchError, match=r"job 1 \(1\) failed: job one broke"):
        run_batch(fail_on_one, [0, 1, 2], workers=1, cluster=ray_cluster)


def test_a_cluster_address_where_nothing_answers_is_one_clear_error() -> None:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]  # closed again: nothing listens there
    with pytest.raises(ClusterError, match=f"--cluster 127.0.0.1:{port}: nothing answers there"):
        run_batch(fail_on_one, [0], workers=1, cluster=f"127.0.0.1:{port}")


def record_pid_and_wait(path: str) -> int:
    """Write this worker's pid to ``path``, then sleep far longer than the test waits."""
    Path(path).write_text(str(os.getpid()))
    time.sleep(120)
    return 0


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    return True


def test_sigterm_stops_the_batch_and_its_workers(tmp_path: Path) -> None:
    _sigterm_stops_the_workers(tmp_path, cluster=None)


@pytest.mark.slow
def test_sigterm_stops_a_batch_on_a_ray_cluster_and_its_workers(
    tmp_path: Path, ray_cluster: str
) -> None:
    _sigterm_stops_the_workers(tmp_path, cluster=ray_cluster)


def _sigterm_stops_the_workers(tmp_path: Path, cluster: str | None) -> None:
    files = [str(tmp_path / f"worker{i}.pid") for i in range(2)]
    driver = (
        "import sys; from behaviors.lab.batch import run_batch; "
        "from tests.behaviors.lab.test_batch import record_pid_and_wait as job; "
        f"run_batch(job, {files!r}, workers=2, cluster={cluster!r})"
    )
    root = Path(__file__).resolve().parents[3]
    batch = subprocess.Popen([sys.executable, "-c", driver], cwd=root, stderr=subprocess.PIPE)
    deadline = time.monotonic() + 60
    while not all(Path(f).is_file() and Path(f).read_text() for f in files):
        assert time.monotonic() < deadline and batch.poll() is None, "the workers never started"
        time.sleep(0.1)
    pids = [int(Path(f).read_text()) for f in files]
    batch.send_signal(signal.SIGTERM)
    batch.wait(timeout=30)
    assert batch.returncode != 0
    deadline = time.monotonic() + 10
    while any(_alive(pid) for pid in pids) and time.monotonic() < deadline:
        time.sleep(0.1)
    assert not any(_alive(pid) for pid in pids), "a worker ran on after SIGTERM"
