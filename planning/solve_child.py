"""The project's solver as a child process of ``clothsep bench solver --peer``.

``python -m planning.solve_child FILE SECONDS PRECISION`` loads ``FILE`` (any
model file: ``.pomdp`` or statistics), then sets the solver up and searches
within ``SECONDS`` of **CPU time** counted from the start of the set-up, the
way ``pomdpsol --timeout`` counts: its timer is ``std::clock()`` (the
process's CPU time), started before its initialisation (its own bounds) and
after the file's parsing.  CPU time, not wall time, so that on a busy
machine each tool gets the same work done in its budget, whatever share of
a core the other processes leave it.  It prints one JSON object on stdout:

``lower``, ``upper``, ``gap`` (at b0, reward units), ``setup_s`` (blind and
fast informed bounds) and ``search_s`` (CPU seconds), ``setup_wall_s`` and
``search_wall_s`` (wall seconds), ``parse_s`` (CPU, not in the limit),
``trials``, ``backups``, ``vectors``, ``upper_points``.

It runs in its own process so that its peak memory is measured as the
peer's is (:mod:`planning.child_run`).  No policy is written.
"""

from __future__ import annotations

import json
import sys
import time
from collections.abc import Sequence
from typing import Any

from planning.loading import load_model
from planning.solver import SolverSettings
from planning.solver.search import Solver, run
from planning.solver.threads import single_threaded_blas


def solve_within(path: str, seconds: float, precision: float) -> dict[str, Any]:
    """Load ``path``, set up and search within ``seconds`` of CPU time from the set-up's start.

    Returns the figures of the module docstring.
    """
    cpu = time.process_time
    began = cpu()
    model = load_model(path)
    start, wall_start = cpu(), time.perf_counter()
    with single_threaded_blas():
        solver = Solver(model, clock=cpu)
        set_up, wall_set_up = cpu(), time.perf_counter()
        remaining = max(0.0, seconds - (set_up - start))
        result = run(solver, SolverSettings(precision=precision, timeout=remaining))
    return {
        "lower": result.lower,
        "upper": result.upper,
        "gap": result.upper - result.lower,
        "parse_s": start - began,
        "setup_s": set_up - start,
        "search_s": result.seconds,
        "setup_wall_s": wall_set_up - wall_start,
        "search_wall_s": time.perf_counter() - wall_set_up,
        "trials": result.trials,
        "backups": result.backups,
        "vectors": len(result.alphas),
        "upper_points": result.upper_points,
    }


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point: ``FILE SECONDS PRECISION`` → one JSON line on stdout."""
    words = list(sys.argv[1:] if argv is None else argv)
    if len(words) != 3:
        print("usage: python -m planning.solve_child FILE SECONDS PRECISION", file=sys.stderr)
        return 2
    path, seconds, precision = words[0], float(words[1]), float(words[2])
    print(json.dumps(solve_within(path, seconds, precision)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
