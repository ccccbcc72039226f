"""Solve a model and compact the result into an alpha-vector policy (``clothsep solve``'s core)."""

from __future__ import annotations

import numpy as np

from planning.model import POMDP
from planning.policy import AlphaVectorPolicy
from planning.simulate import compact_vectors
from planning.solver import SolveResult, SolverSettings, solve


def solve_to_policy(
    model: POMDP, settings: SolverSettings, compact_episodes: int, provenance: str
) -> tuple[AlphaVectorPolicy, SolveResult]:
    """Solve ``model``; keep the vectors ``compact_episodes`` simulated episodes use
    (all of them when it is 0); the policy carries the bounds at b0 and ``provenance``."""
    result = solve(model, settings)
    keep = np.arange(len(result.alphas))
    if compact_episodes > 0:
        keep = compact_vectors(model, result.alphas, result.actions, compact_episodes)
    policy = AlphaVectorPolicy.for_model(
        model,
        result.alphas[keep],
        result.actions[keep],
        lower=result.lower,
        upper=result.upper,
        solve_seconds=result.seconds,
        provenance=provenance,
    )
    return policy, result
