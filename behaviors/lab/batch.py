"""Run many independent jobs (twin trials, episodes) on a local process pool or a Ray cluster.

Each job runs in a fresh process (locally: ``spawn``, one task per child; on
Ray: a remote function with ``max_calls=1``, so its worker process exits
after one call): the twin reproduces a run bit for bit only for the first
scene built in a process, so a worker is never reused.  Results come back in
job order whatever order they finish in; ``on_result`` sees each one as it
finishes (for an append-per-line log).
"""

from __future__ import annotations

import argparse
import contextlib
import logging
import multiprocessing
import os
import signal
import socket
import sys
import threading
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from typing import TypeVar

from behaviors.errors import ExecutiveInputError

S = TypeVar("S")
R = TypeVar("R")


def add_batch_options(parser: argparse.ArgumentParser) -> None:
    """``--workers`` and ``--cluster``: where a command's batch runs."""
    parser.add_argument(
        "--workers", type=int, default=os.cpu_count() or 1, help="processes at a time"
    )
    parser.add_argument(
        "--cluster",
        metavar="ADDRESS",
        help="run on this Ray cluster (host:port, ray://host:port or auto; needs the "
        "cluster extra) instead of the local process pool",
    )


class BatchError(RuntimeError):
    """A job raised instead of returning a result; names the job."""


class ClusterError(ExecutiveInputError):
    """The Ray cluster given cannot be used (ray not installed, nothing at the address)."""


def run_batch(
    job: Callable[[S], R],
    specs: Sequence[S],
    *,
    workers: int,
    on_result: Callable[[int, R], None] | None = None,
    cluster: str | None = None,
) -> list[R]:
    """``[job(spec) for spec in specs]``, each call in its own fresh process.

    Args:
        job: a module-level function (it is pickled by name).
        specs: one picklable argument per job.
        workers: processes at a time on the local pool (>= 1); on a cluster
            its CPUs decide (one CPU per job).
        on_result: called in this process with ``(index, result)`` as each job finishes.
        cluster: a Ray cluster's address (``host:port``, ``ray://host:port`` or
            ``auto``); ``None`` runs on the local pool.

    Raises:
        BatchError: a job raised; the jobs not yet started are cancelled.
    """
    if workers < 1:
        raise ValueError(f"workers must be >= 1, got {workers}")
    if cluster is not None:
        return _run_on_ray(job, specs, cluster, on_result)
    results: dict[int, R] = {}
    context = multiprocessing.get_context("spawn")
    pool = ProcessPoolExecutor(max_workers=workers, mp_context=context, max_tasks_per_child=1)
    try:
        with _sigterm_interrupts():
            _collect(pool, job, specs, results, on_result)
    except BaseException:
        # Ctrl-C, SIGTERM or a failed job: the workers must not run on as orphans
        for process in list(pool._processes.values()):
            process.terminate()
        pool.shutdown(wait=True, cancel_futures=True)
        raise
    pool.shutdown(wait=True)
    return [results[i] for i in range(len(specs))]


@contextlib.contextmanager
def _sigterm_interrupts() -> Iterator[None]:
    """Turn SIGTERM into KeyboardInterrupt while a batch runs (main thread only)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return

    def interrupt(signum: int, frame: object) -> None:
        raise KeyboardInterrupt(f"signal {signum}")

    previous = signal.signal(signal.SIGTERM, interrupt)
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous)


def _collect(
    pool: ProcessPoolExecutor,
    job: Callable[[S], R],
    specs: Sequence[S],
    results: dict[int, R],
    on_result: Callable[[int, R], None] | None,
) -> None:
    pending: dict[Future[R], int] = {pool.submit(job, spec): i for i, spec in enumerate(specs)}
    while pending:
        done, _ = wait(pending, return_when=FIRST_COMPLETED)
        for future in done:
            index = pending.pop(future)
            error = future.exception()
            if error is not None:
                raise BatchError(f"job {index} ({specs[index]!r}) failed: {error}") from error
            results[index] = future.result()
            if on_result is not None:
                on_result(index, results[index])


def _check_reachable(address: str) -> None:
    """Fail fast when nothing listens at a ``host:port`` address (Ray retries for minutes)."""
    if address == "auto" or "://" in address or ":" not in address:
        return
    host, _, port = address.rpartition(":")
    if not port.isdigit():
        raise ClusterError(f"--cluster {address}: expected host:port, found port {port!r}")
    try:
        with socket.create_connection((host, int(port)), timeout=5.0):
            pass
    except OSError as error:
        raise ClusterError(f"--cluster {address}: nothing answers there ({error})") from error


def _run_on_ray(
    job: Callable[[S], R],
    specs: Sequence[S],
    address: str,
    on_result: Callable[[int, R], None] | None,
) -> list[R]:
    try:
        import ray  # only batches on a cluster need it (the ``cluster`` extra)
    except ImportError as error:
        raise ClusterError(
            f"--cluster {address}: ray is not installed (pip install 'clothsep[cluster]')"
        ) from error
    _check_reachable(address)
    # the workers import the job's module: give them this process's import path
    path = os.pathsep.join(p for p in sys.path if p)
    try:
        ray.init(
            address=address,
            runtime_env={"env_vars": {"PYTHONPATH": path}},
            log_to_driver=False,
            logging_level=logging.ERROR,
        )
    except (ConnectionError, RuntimeError, ValueError) as error:
        message = str(error).splitlines()[0] if str(error) else type(error).__name__
        raise ClusterError(
            f"--cluster {address}: cannot connect to a Ray cluster: {message}"
        ) from error
    pending: list[object] = []
    try:
        remote = ray.remote(num_cpus=1, max_calls=1)(job)
        refs = [remote.remote(spec) for spec in specs]
        index_of = {ref: i for i, ref in enumerate(refs)}
        results: dict[int, R] = {}
        pending = list(refs)
        with _sigterm_interrupts():
            while pending:
                done, pending = ray.wait(pending, num_returns=1)
                for ref in done:
                    index = index_of[ref]
                    try:
                        results[index] = ray.get(ref)
                    except ray.exceptions.RayTaskError as error:
                        cause = error.cause if error.cause is not None else error
                        message = f"job {index} ({specs[index]!r}) failed: {cause}"
                        raise BatchError(message) from error
                    if on_result is not None:
                        on_result(index, results[index])
        return [results[i] for i in range(len(specs))]
    except BaseException:
        # Ctrl-C, SIGTERM or a failed job: kill the running tasks' workers, drop the rest
        for ref in pending:
            with contextlib.suppress(Exception):
                ray.cancel(ref, force=True)
        raise
    finally:
        ray.shutdown()
