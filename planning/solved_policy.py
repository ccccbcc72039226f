"""Solve a model, compact and write the policy within one time budget (``clothsep solve``'s core).

The phases and how the budget is split between them: :mod:`planning.budget`.
"""

from __future__ import annotations

import dataclasses
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from planning.budget import Budget, Phases
from planning.compaction import Compaction, compact_vectors
from planning.model import POMDP
from planning.policy import AlphaVectorPolicy
from planning.solver import SolveResult, SolverSettings
from planning.solver.search import Solver, run
from planning.solver.threads import single_threaded_blas


@dataclass(frozen=True, eq=False)
class SolvedPolicy:
    """What :func:`solve_to_policy` produced.

    Attributes:
        policy: the policy written (the vectors kept, the bounds at b0).
        result: the search's result (every vector, the bounds, the trace).
        compaction: how the vectors kept were chosen; None when every vector is kept.
        phases: seconds of each phase.
        budget: the budget the phases were held to.
    """

    policy: AlphaVectorPolicy
    result: SolveResult
    compaction: Compaction | None
    phases: Phases
    budget: Budget


def solve_to_policy(
    model: POMDP,
    settings: SolverSettings,
    compact_episodes: int,
    provenance: str,
    write: Callable[[AlphaVectorPolicy], None] | None = None,
    *,
    budget: Budget | None = None,
    clock: Callable[[], float] = time.perf_counter,
    setup_seconds: float = 0.0,
) -> SolvedPolicy:
    """Set up, search, compact and ``write`` within ``budget`` (default ``settings.timeout``).

    Args:
        model: the model.
        settings: the search's settings; its ``timeout`` is replaced by the
            search's share of the budget.
        compact_episodes: see :func:`planning.compaction.compact_vectors`'s
            ``episodes``; 0 keeps every vector.
        provenance: carried by the policy.
        write: writes the policy (timed as the writing phase); None writes nothing.
        budget: the time limit and its split; default ``Budget(settings.timeout)``.
        clock: seconds; every phase is timed and bounded with it.
        setup_seconds: set-up spent before the call (parsing the file), added to
            the set-up phase.
    """
    budget = budget or Budget(settings.timeout)
    with single_threaded_blas():
        began = clock()
        solver = Solver(model, clock)
        digest = model.digest()
        start = clock()
        setup = setup_seconds + start - began
        _say(
            settings,
            f"set-up {setup:.1f} s (not budgeted); budget {budget.seconds:g} s: "
            f"search to {budget.search_seconds:.1f} s, compaction to "
            f"{budget.compaction_end:.1f} s, then writing",
        )
        result = run(solver, dataclasses.replace(settings, timeout=budget.search_seconds))
        searched = clock()
        compaction = None
        keep = np.arange(len(result.alphas))
        if compact_episodes > 0:
            compaction = compact_vectors(
                model,
                result.alphas,
                result.actions,
                compact_episodes,
                deadline=start + budget.compaction_end,
                clock=clock,
            )
            keep = compaction.keep
        compacted = clock()
        policy = AlphaVectorPolicy(
            alphas=result.alphas[keep],
            vector_actions=result.actions[keep],
            action_names=model.actions,
            state_names=model.states,
            model_digest=digest,
            lower=result.lower,
            upper=result.upper,
            solve_seconds=result.seconds,
            provenance=provenance,
        )
        if write is not None:
            write(policy)
        written = clock()
    phases = Phases(
        setup=setup,
        search=searched - start,
        compaction=compacted - searched,
        writing=written - compacted,
    )
    if compaction is not None:
        _say(settings, _compaction_line(compaction, len(result.alphas), phases.compaction))
    return SolvedPolicy(policy, result, compaction, phases, budget)


def _compaction_line(compaction: Compaction, vectors: int, seconds: float) -> str:
    how = "complete" if compaction.complete else "cut at its deadline"
    return (
        f"compaction {how} after {seconds:.1f} s: {compaction.episodes} episodes, "
        f"{compaction.steps} beliefs; {len(compaction.keep)} of {vectors} vectors kept"
    )


def _say(settings: SolverSettings, line: str) -> None:
    if settings.progress_every > 0:
        print(f"solve: {line}", file=sys.stderr)
