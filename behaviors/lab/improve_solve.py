"""One round's solve for ``improve``: the point-based solver, as ``clothsep solve`` runs it."""

from __future__ import annotations

from pathlib import Path

from planning.loading import load_model
from planning.policy import save_policy
from planning.solved_policy import solve_to_policy
from planning.solver import SolverSettings
from planning.solver.threads import single_threaded_blas

#: Simulated episodes per round of vector compaction (``clothsep solve``'s default).
COMPACT_EPISODES = 2000


def solve_policy(model_path: Path, policy_path: Path, timeout_s: float) -> tuple[float, float]:
    """Solve the model, compact and write the policy within ``timeout_s`` seconds (precision 1e-3).

    Returns:
        ``(lower, upper)``: the bounds on the value at b0.
    """
    model = load_model(model_path)
    with single_threaded_blas():
        solved = solve_to_policy(
            model,
            SolverSettings(precision=1e-3, timeout=timeout_s, progress_every=0),
            COMPACT_EPISODES,
            f"clothsep improve: solve {model_path.name} --precision 0.001 "
            f"--timeout {timeout_s:g} --compact-episodes {COMPACT_EPISODES}",
            lambda policy: save_policy(policy, policy_path),
        )
    return solved.result.lower, solved.result.upper
