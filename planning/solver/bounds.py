"""Bounds computed without search: MDP, QMDP, the fast informed bound, blind policies.

All return alpha vectors: ``(A, S)`` arrays whose row ``a`` is the value of
starting with action ``a``; the bound at a belief ``b`` is ``max_a alpha[a] · b``
(upper bounds) or the same max over the rows (lower bound of the blind policies).
"""

from __future__ import annotations

import numpy as np

from planning.model import FloatArray
from planning.solver.informed import InformedLookAhead
from planning.solver.prepared import Prepared


def mdp_values(
    prep: Prepared, tolerance: float = 1e-9, max_iterations: int = 100_000
) -> FloatArray:
    """Optimal values of the fully observable MDP, ``(S,)``, by value iteration.

    Stops when the Bellman residual guarantees ``tolerance`` (sup norm).
    """
    q = mdp_q_values(prep, tolerance, max_iterations)
    values: FloatArray = q.max(axis=0)
    return values


def mdp_q_values(
    prep: Prepared, tolerance: float = 1e-9, max_iterations: int = 100_000
) -> FloatArray:
    """Q-values of the fully observable MDP, ``(A, S)``: also the QMDP alpha vectors.

    Value iteration from above, so the result never falls below the exact
    Q-values (it is within ``tolerance`` of them).
    """
    gamma = prep.discount
    # Start above V* (R_max / (1 - γ)): every iterate stays an upper bound.
    values = np.full(prep.reward.shape[1], float(prep.reward.max()) / (1.0 - gamma))
    threshold = tolerance * (1.0 - gamma) / gamma
    q = prep.reward.copy()
    for _ in range(max_iterations):
        q = prep.reward + gamma * prep.expect(values)
        new = q.max(axis=0)
        residual = float(np.max(np.abs(new - values)))
        values = new
        if residual <= threshold:
            break
    return q


def qmdp_alphas(prep: Prepared) -> FloatArray:
    """QMDP upper bound, ``(A, S)``: ``Q_MDP(s, a)``; ``V(b) ≤ max_a Q_MDP(·, a) · b``."""
    return mdp_q_values(prep)


def fib_alphas(
    prep: Prepared,
    tolerance: float = 1e-9,
    max_iterations: int = 100_000,
    successors_only: bool | None = None,
) -> FloatArray:
    """Fast informed bound (Hauskrecht 2000), ``(A, S)``; tighter than QMDP.

    ``α_a(s) = R(s, a) + γ Σ_o max_a' Σ_s2 P(s2|s,a) P(o|s2,a) α_a'(s2)``,
    iterated to a fixed point from QMDP (every iterate stays an upper bound).
    ``successors_only``: how the look-ahead holds ``P(s2|s,a) P(o|s2,a)``
    (None: by the successors per state; see
    :class:`~planning.solver.informed.InformedLookAhead`).
    """
    gamma = prep.discount
    alphas = qmdp_alphas(prep)
    look_ahead = InformedLookAhead(prep, successors_only)
    threshold = tolerance * (1.0 - gamma) / gamma
    for _ in range(max_iterations):
        new = prep.reward + gamma * look_ahead(alphas)
        residual = float(np.max(np.abs(new - alphas)))
        alphas = new
        if residual <= threshold:
            break
    return alphas


def blind_alphas(prep: Prepared) -> FloatArray:
    """Values of the blind policies "always do ``a``", ``(A, S)``: a lower bound.

    Each row solves ``α = R_a + γ T_a α`` exactly.
    """
    n_a, n_s, _ = prep.shape
    eye = np.eye(n_s)
    rows = [
        np.linalg.solve(eye - prep.discount * prep.transition[a], prep.reward[a])
        for a in range(n_a)
    ]
    return np.array(rows)
