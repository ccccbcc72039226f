"""Run many independent jobs (twin trials, episodes) on a local process pool.

Each job runs in a fresh process (``spawn``, one task per child): the twin
reproduces a run bit for bit only for the first scene built in a process,
so a worker is never reused.  Results come back in job order whatever order
they finish in; ``on_result`` sees each one as it finishes (for an
append-per-line log).
"""

from __future__ import annotations

import multiprocessing
from collections.abc import Callable, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from typing import TypeVar

S = TypeVar("S")
R = TypeVar("R")


class BatchError(RuntimeError):
    """A job raised instead of returning a result; names the job."""


def run_batch(
    job: Callable[[S], R],
    specs: Sequence[S],
    *,
    workers: int,
    on_result: Callable[[int, R], None] | None = None,
) -> list[R]:
    """``[job(spec) for spec in specs]``, each call in its own fresh process.

    Args:
        job: a module-level function (it is pickled by name).
        specs: one picklable argument per job.
        workers: processes at a time (>= 1).
        on_result: called in this process with ``(index, result)`` as each job finishes.

    Raises:
        BatchError: a job raised; the jobs not yet started are cancelled.
    """
    if workers < 1:
        raise ValueError(f"workers must be >= 1, got {workers}")
    results: dict[int, R] = {}
    context = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(
        max_workers=workers, mp_context=context, max_tasks_per_child=1
    ) as pool:
        pending: dict[Future[R], int] = {pool.submit(job, spec): i for i, spec in enumerate(specs)}
        while pending:
            done, _ = wait(pending, return_when=FIRST_COMPLETED)
            for future in done:
                index = pending.pop(future)
                error = future.exception()
                if error is not None:
                    for other in pending:
                        other.cancel()
                    raise BatchError(f"job {index} ({specs[index]!r}) failed: {error}") from error
                results[index] = future.result()
                if on_result is not None:
                    on_result(index, results[index])
    return [results[i] for i in range(len(specs))]
