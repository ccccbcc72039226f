"""The solver's sparse path (few successors per state) against its dense one."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from planning.model import POMDP
from planning.solver import SolverSettings
from planning.solver.prepared import Prepared
from planning.solver.search import Solver, run
from planning.solver.sparse import SparseRows, SuccessorTable
from planning.solver.upper import UpperBound


def sparse_model(rng: np.random.Generator, n_s: int = 48, n_a: int = 3, n_o: int = 4) -> POMDP:
    """A random POMDP whose states have at most 2 successors (sparse: 2 ≤ S/16 at S = 48)."""
    transition = np.zeros((n_a, n_s, n_s))
    for a in range(n_a):
        for s in range(n_s):
            successors = rng.choice(n_s, size=2, replace=False)
            transition[a, s, successors] = rng.dirichlet(np.ones(2))
    observation = np.zeros((n_a, n_s, n_o))
    for a in range(n_a):
        for s in range(n_s):
            seen = rng.choice(n_o, size=2, replace=False)
            observation[a, s, seen] = rng.dirichlet(np.ones(2))
    b0 = np.zeros(n_s)
    b0[rng.choice(n_s, size=6, replace=False)] = rng.dirichlet(np.ones(6))
    return POMDP(
        states=tuple(f"s{i}" for i in range(n_s)),
        actions=tuple(f"a{i}" for i in range(n_a)),
        observations=tuple(f"o{i}" for i in range(n_o)),
        transition=transition,
        observation=observation,
        reward=rng.uniform(-1.0, 1.0, size=(n_a, n_s)),
        discount=0.9,
        initial_belief=b0,
    )


def sparse_beliefs(rng: np.random.Generator, n: int, n_s: int, width: int) -> np.ndarray:
    """``(n, S)`` beliefs with ``width`` non-zeros each."""
    beliefs = np.zeros((n, n_s))
    for row in beliefs:
        row[rng.choice(n_s, size=width, replace=False)] = rng.dirichlet(np.ones(width))
    return beliefs


@pytest.mark.parametrize("seed", [0, 1])
def test_the_successor_table_gives_the_dense_products(seed: int) -> None:
    rng = np.random.default_rng(seed)
    prep = Prepared.of(sparse_model(rng))
    assert prep.table is not None
    n_a, n_s, _ = prep.shape
    belief = sparse_beliefs(rng, 1, n_s, 5)[0]
    expansion = prep.expand(belief)
    dense = prep.successors(belief)
    assert np.allclose(expansion.x, dense[:, :, expansion.columns], rtol=0.0, atol=1e-15)
    outside = np.setdiff1d(np.arange(n_s), expansion.columns)
    assert not dense[:, :, outside].any()
    values = rng.normal(size=n_s)
    assert np.allclose(prep.expect(values), prep.transition @ values, rtol=0.0, atol=1e-12)
    for a in range(n_a):
        assert np.allclose(prep.expect_one(a, values), prep.transition[a] @ values, atol=1e-12)


def test_a_dense_model_has_no_successor_table() -> None:
    rng = np.random.default_rng(0)
    transition = rng.dirichlet(np.ones(8), size=(2, 8))
    assert SuccessorTable.of(transition) is None


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_the_sparse_sawtooth_is_the_dense_one(seed: int) -> None:
    rng = np.random.default_rng(seed)
    n_s, n_a = 40, 3
    alphas = rng.uniform(5.0, 10.0, size=(n_a, n_s))
    dense = UpperBound(alphas.max(axis=0), alphas)
    sparse = UpperBound(alphas.max(axis=0), alphas, sparse=True)
    # Points of every width, several sharing their first state.
    for width in (1, 2, 3, 3, 5, 8, 8, 20, 40):
        for belief in sparse_beliefs(rng, 6, n_s, width):
            value = float(belief @ alphas.max(axis=0)) - rng.uniform(0.0, 3.0)
            assert dense.add(belief, value) == sparse.add(belief, value)
    dense.set_corners(alphas.max(axis=0) - 0.5)
    sparse.set_corners(alphas.max(axis=0) - 0.5)
    assert len(dense) == len(sparse) > 10
    for width in (1, 3, 8, 25, 40):
        rows = sparse_beliefs(rng, 30, n_s, width) * rng.uniform(0.1, 1.0, size=(30, 1))
        expected = dense.value(rows)
        assert np.allclose(sparse.value(rows), expected, rtol=0.0, atol=1e-12)
        held = SparseRows.of(rows, np.arange(n_s))
        assert np.allclose(dense.value_sparse(held), expected, rtol=0.0, atol=1e-12)


def test_batched_corner_backups_are_the_one_by_one_ones() -> None:
    rng = np.random.default_rng(3)
    model = sparse_model(rng)
    solver = Solver(model)
    run(solver, SolverSettings(precision=1e-6, timeout=0.5))
    before = solver.upper.corners.copy()
    expected = before.copy()
    for s in range(model.n_states):
        unit = np.zeros(model.n_states)
        unit[s] = 1.0
        expected[s] = min(expected[s], float(solver._evaluate(unit).q_upper.max()))
    solver.backup_corners()
    assert np.allclose(solver.upper.corners, expected, rtol=0.0, atol=1e-12)


@pytest.mark.parametrize("seed", [0, 1])
def test_sparse_and_dense_solves_bracket_the_same_value(seed: int) -> None:
    rng = np.random.default_rng(seed)
    model = sparse_model(rng)
    sparse = Solver(model)
    assert sparse.prep.table is not None
    dense = Solver(model)
    dense.prep = dataclasses.replace(dense.prep, table=None)
    dense.upper = UpperBound(dense.upper.corners, dense.upper._alphas)
    for solver in (sparse, dense):
        run(solver, SolverSettings(precision=1e-4, timeout=2.0))
    beliefs = np.vstack([model.initial_belief, sparse_beliefs(rng, 100, model.n_states, 4)])
    for one, other in ((sparse, dense), (dense, sparse)):
        assert np.all(one.lower.value(beliefs) <= other.upper.value(beliefs) + 1e-9)
        assert np.all(one.upper.value(beliefs) >= one.lower.value(beliefs) - 1e-9)
