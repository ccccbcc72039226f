"""Solver bounds against an exact finite-horizon solver on small random models.

Exact value iteration over alpha vectors (Monahan's enumeration, pruned by
linear programs) for ``H`` steps, started from the constant terminal values
``R_min/(1-γ)`` and ``R_max/(1-γ)``, brackets the optimal value:
``V_H^low ≤ V* ≤ V_H^up`` everywhere.  The solver's lower bound must not exceed
``V_H^up`` and its upper bound must not fall below ``V_H^low``.
"""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from scipy.optimize import linprog

from planning.model import POMDP, FloatArray
from planning.solver import SolverSettings
from planning.solver.search import Solver, run
from tests.planning.test_solver import random_model


def _prune(vectors: FloatArray) -> FloatArray:
    """Keep only vectors that are strictly best somewhere on the simplex (LP check)."""
    vectors = np.unique(np.round(vectors, 12), axis=0)
    keep = ~np.array(
        [np.any(np.all(vectors >= v, axis=1) & np.any(vectors > v, axis=1)) for v in vectors]
    )
    vectors = vectors[keep]
    n, n_s = vectors.shape
    result = []
    for i in range(n):
        others = np.delete(vectors, i, axis=0)
        if len(others) == 0:
            result.append(vectors[i])
            continue
        # maximise d: b·v_i ≥ b·v_j + d for all j, b in the simplex.  Variables (b, d).
        c = np.zeros(n_s + 1)
        c[-1] = -1.0
        a_ub = np.hstack([others - vectors[i], np.ones((len(others), 1))])
        a_eq = np.hstack([np.ones((1, n_s)), np.zeros((1, 1))])
        bounds = [(0.0, None)] * n_s + [(None, None)]
        res = linprog(
            c, A_ub=a_ub, b_ub=np.zeros(len(others)), A_eq=a_eq, b_eq=[1.0], bounds=bounds
        )
        if res.status == 0 and -res.fun > 1e-10:
            result.append(vectors[i])
    return np.array(result)


def exact_values(model: POMDP, horizon: int, terminal: float) -> FloatArray:
    """Alpha vectors of the exact ``horizon``-step value with constant terminal value."""
    gamma = model.discount
    vectors = np.full((1, model.n_states), terminal)
    for _ in range(horizon):
        candidates = []
        for a in range(model.n_actions):
            # g[o, i, s] = Σ_s2 T[a,s,s2] O[a,s2,o] Γ[i,s2]
            g = np.einsum("st,to,it->ois", model.transition[a], model.observation[a], vectors)
            for choice in itertools.product(range(len(vectors)), repeat=model.n_observations):
                total = model.reward[a] + gamma * sum(g[o, i] for o, i in enumerate(choice))
                candidates.append(total)
        vectors = _prune(np.array(candidates))
    return vectors


@pytest.mark.parametrize(("seed", "n_s", "horizon"), [(0, 2, 8), (1, 2, 8), (2, 3, 5), (3, 3, 5)])
def test_bounds_bracket_exact_finite_horizon_values(seed: int, n_s: int, horizon: int) -> None:
    rng = np.random.default_rng(seed)
    model = random_model(rng, n_s, 2, 2, 0.6)
    r_min, r_max = model.reward.min(), model.reward.max()
    low = exact_values(model, horizon, r_min / (1 - model.discount))
    high = exact_values(model, horizon, r_max / (1 - model.discount))
    solver = Solver(model)
    # stops once the gap is under 1e-5; the long timeout only keeps a busy machine from failing it
    result = run(solver, SolverSettings(precision=1e-5, timeout=120.0))
    beliefs = np.vstack([model.initial_belief, rng.dirichlet(np.ones(n_s), size=100)])
    v_low = (beliefs @ low.T).max(axis=1)
    v_high = (beliefs @ high.T).max(axis=1)
    assert np.all(solver.lower.value(beliefs) <= v_high + 1e-9)
    assert np.all(solver.upper.value(beliefs) >= v_low - 1e-9)
    # At b0 the solver closed its gap, so both its bounds lie inside the exact bracket.
    assert v_low[0] - 1e-9 <= result.lower <= result.upper <= v_high[0] + 1e-9
    assert result.upper - result.lower <= 1e-4
