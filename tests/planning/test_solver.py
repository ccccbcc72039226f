"""The solver against references: Tiger's known value, bound relations, anytime behaviour."""

from __future__ import annotations

import itertools
from pathlib import Path

import numpy as np
import pytest

from planning.cassandra import parse_pomdp
from planning.clothes import build_clothes_model
from planning.model import POMDP
from planning.solver import SolverSettings, solve
from planning.solver.baselines import upper_bounds_at_b0
from planning.solver.search import Solver, run
from planning.statistics import parse_statistics
from planning.synthetic import synthetic_statistics

#: The bundled benchmark file (models/benchmarks/Tiger.pomdp), as text.
TIGER = (Path(__file__).resolve().parents[2] / "models" / "benchmarks" / "Tiger.pomdp").read_text()

#: V(b0) of Tiger at γ = 0.95 (Cassandra; PointBasedValueIteration.jl's SARSOP comparison).
TIGER_VALUE = 19.37


def tiger() -> POMDP:
    """The classic Tiger problem (uniform b0)."""
    return parse_pomdp(TIGER, "tiger")


def random_model(rng: np.random.Generator, n_s: int, n_a: int, n_o: int, gamma: float) -> POMDP:
    """A dense random POMDP with rewards in [-1, 1]."""
    t = rng.dirichlet(np.ones(n_s), size=(n_a, n_s))
    o = rng.dirichlet(np.ones(n_o), size=(n_a, n_s))
    r = rng.uniform(-1.0, 1.0, size=(n_a, n_s))
    b0 = rng.dirichlet(np.ones(n_s))
    return POMDP(
        states=tuple(f"s{i}" for i in range(n_s)),
        actions=tuple(f"a{i}" for i in range(n_a)),
        observations=tuple(f"o{i}" for i in range(n_o)),
        transition=t,
        observation=o,
        reward=r,
        discount=gamma,
        initial_belief=b0,
    )


def test_tiger_value_both_bounds_within_a_hundredth() -> None:
    result = solve(tiger(), SolverSettings(precision=1e-3, timeout=30.0))
    assert abs(result.lower - TIGER_VALUE) <= 0.01
    assert abs(result.upper - TIGER_VALUE) <= 0.01
    assert result.lower <= result.upper
    assert result.converged


def test_bounds_bracket_the_search_free_bounds_and_tighten() -> None:
    model = tiger()
    free = upper_bounds_at_b0(model)
    result = solve(model, SolverSettings(precision=1e-3, timeout=10.0))
    assert free.mdp >= free.qmdp - 1e-9 >= free.fib - 2e-9
    assert result.upper <= free.fib + 1e-5  # the solver starts from FIB iterated to 1e-6
    lowers = [lo for _, lo, _ in result.trace]
    uppers = [up for _, _, up in result.trace]
    assert all(b >= a - 1e-9 for a, b in itertools.pairwise(lowers))
    assert all(b <= a + 1e-9 for a, b in itertools.pairwise(uppers))
    assert uppers[-1] < uppers[0] and lowers[-1] > lowers[0]


def test_timeout_stops_early_and_keeps_valid_bounds() -> None:
    ticks = iter(np.arange(0.0, 1e6, 0.5))
    result = solve(
        tiger(), SolverSettings(precision=1e-9, timeout=3.0), clock=lambda: float(next(ticks))
    )
    assert not result.converged
    assert result.lower <= TIGER_VALUE + 0.01 and result.upper >= TIGER_VALUE - 0.01
    assert result.seconds <= 10.0


def test_policy_vectors_reproduce_the_lower_bound() -> None:
    model = tiger()
    result = solve(model, SolverSettings(precision=1e-2, timeout=10.0))
    at_b0 = float((result.alphas @ model.initial_belief).max())
    assert at_b0 == pytest.approx(result.lower, abs=1e-9)
    assert set(result.actions.tolist()) <= {0, 1, 2}


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_upper_bound_stays_above_lower_bound_everywhere(seed: int) -> None:
    rng = np.random.default_rng(seed)
    model = random_model(rng, 3, 3, 2, 0.8)
    solver = Solver(model)
    run(solver, SolverSettings(precision=1e-4, timeout=2.0))
    beliefs = rng.dirichlet(np.ones(3), size=200)
    assert np.all(solver.upper.value(beliefs) >= solver.lower.value(beliefs) - 1e-9)


def test_clothes_model_of_another_count_cap_solves_within_its_search_free_bounds() -> None:
    stats = parse_statistics(synthetic_statistics(4), "k4")  # 36 states, 36 observations
    model = build_clothes_model(stats).pomdp
    free = upper_bounds_at_b0(model)
    result = solve(model, SolverSettings(precision=1e-3, timeout=1.0))
    assert result.alphas.shape[1] == 36
    assert result.lower <= result.upper + 1e-9 and result.upper <= free.fib + 1e-5
    assert result.lower > result.trace[0][1]  # better than the blind policies
    assert float((result.alphas @ model.initial_belief).max()) == pytest.approx(result.lower)
