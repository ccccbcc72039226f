"""One round's solve for ``improve``: the point-based solver, as ``clothsep solve`` runs it."""

from __future__ import annotations

from pathlib import Path

from planning.loading import load_model
from planning.policy import AlphaVectorPolicy, save_policy
from planning.simulate import compact_vectors
from planning.solver import SolverSettings, solve
from planning.solver.threads import single_threaded_blas

#: Simulated episodes per round of vector compaction (``clothsep solve``'s default).
COMPACT_EPISODES = 2000


def solve_policy(model_path: Path, policy_path: Path, timeout_s: float) -> tuple[float, float]:
    """Solve the model for at most ``timeout_s`` seconds (precision 1e-3) and write the policy.

    Returns:
        ``(lower, upper)``: the bounds on the value at b0.
    """
    model = load_model(model_path)
    with single_threaded_blas():
        result = solve(model, SolverSettings(precision=1e-3, timeout=timeout_s, progress_every=0))
        keep = compact_vectors(model, result.alphas, result.actions, COMPACT_EPISODES)
    policy = AlphaVectorPolicy.for_model(
        model,
        result.alphas[keep],
        result.actions[keep],
        lower=result.lower,
        upper=result.upper,
        solve_seconds=result.seconds,
        provenance=f"clothsep improve: solve {model_path.name} --precision 0.001 "
        f"--timeout {timeout_s:g} --compact-episodes {COMPACT_EPISODES}",
    )
    save_policy(policy, policy_path)
    return result.lower, result.upper
