"""Baselines: MDP ≥ QMDP ≥ FIB ≥ the optimal value ≥ blind policies."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from planning.solver import SolverSettings, solve
from planning.solver.baselines import fib_policy, qmdp_policy, upper_bounds_at_b0
from planning.solver.bounds import blind_alphas, fib_alphas, mdp_q_values, qmdp_alphas
from planning.solver.prepared import Prepared
from tests.planning.test_solver import TIGER_VALUE, random_model, tiger


def test_tiger_search_free_bounds_are_ordered_and_above_the_value() -> None:
    bounds = upper_bounds_at_b0(tiger())
    # QMDP on Tiger: listening never pays when the state is known, so both
    # opening values are 10 / (1 - 0.95) weighted by the belief.
    assert bounds.mdp == pytest.approx(200.0, abs=1e-6)
    assert bounds.mdp >= bounds.qmdp - 1e-9
    assert bounds.qmdp >= bounds.fib - 1e-9
    assert bounds.fib >= TIGER_VALUE


@pytest.mark.parametrize("seed", [0, 1, 2, 3])
def test_bounds_are_ordered_pointwise_on_random_models(seed: int) -> None:
    rng = np.random.default_rng(seed)
    model = random_model(rng, 4, 3, 3, 0.9)
    prep = Prepared.of(model)
    beliefs = rng.dirichlet(np.ones(4), size=300)
    qmdp = (beliefs @ qmdp_alphas(prep).T).max(axis=1)
    fib = (beliefs @ fib_alphas(prep).T).max(axis=1)
    blind = (beliefs @ blind_alphas(prep).T).max(axis=1)
    assert np.all(qmdp >= fib - 1e-9)
    assert np.all(fib >= blind - 1e-9)
    solved = solve(model, SolverSettings(precision=1e-3, timeout=0.5))
    at_b0 = model.initial_belief
    assert (fib_alphas(prep, tolerance=1e-6) @ at_b0).max() >= solved.upper - 1e-9
    assert solved.lower >= (blind_alphas(prep) @ at_b0).max() - 1e-9


def test_mdp_q_values_satisfy_bellman() -> None:
    model = random_model(np.random.default_rng(7), 3, 2, 2, 0.8)
    prep = Prepared.of(model)
    q = mdp_q_values(prep)
    backed = prep.reward + prep.discount * prep.transition @ q.max(axis=0)
    assert np.allclose(q, backed, atol=1e-8)


def test_qmdp_and_fib_policies_have_one_vector_per_action() -> None:
    model = tiger()
    for policy in (qmdp_policy(model), fib_policy(model)):
        assert policy.alphas.shape == (3, 2)
        assert policy.vector_actions.tolist() == [0, 1, 2]
        assert policy.model_digest == model.digest()


@pytest.mark.parametrize("seed", [0, 1])
def test_the_informed_bound_over_successors_is_the_dense_one(seed: int) -> None:
    model = random_model(np.random.default_rng(seed), 8, 3, 4, 0.9)
    transition = np.array(model.transition)
    # three successors per state (the large models have few): the successor form is chosen
    smallest = np.argsort(transition, axis=2)[:, :, :-3]
    np.put_along_axis(transition, smallest, 0.0, axis=2)
    transition /= transition.sum(axis=2, keepdims=True)
    prep = Prepared.of(dataclasses.replace(model, transition=transition))
    dense = fib_alphas(prep, successors_only=False)
    assert np.allclose(fib_alphas(prep), dense, rtol=0.0, atol=1e-9)
    assert np.allclose(fib_alphas(prep, successors_only=True), dense, rtol=0.0, atol=1e-9)
