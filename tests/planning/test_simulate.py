"""Simulation on the model: determinism, honesty of the lower bound, the MDP baseline."""

from __future__ import annotations

import numpy as np

from planning.clothes import ClothesModel
from planning.model import POMDP
from planning.policy import AlphaVectorPolicy
from planning.simulate import (
    BeliefAgent,
    TrustingAgent,
    bayes_update,
    observed_states,
    simulate,
)
from planning.solver import SolverSettings, solve
from planning.solver.baselines import mdp_baseline, qmdp_policy
from tests.planning.test_solver import random_model, tiger


def test_same_seed_same_returns_and_different_seed_differs() -> None:
    model = tiger()
    agent = BeliefAgent(model, qmdp_policy(model))
    a = simulate(model, agent, 50, seed=3, max_steps=30)
    b = simulate(model, agent, 50, seed=3, max_steps=30)
    c = simulate(model, agent, 50, seed=4, max_steps=30)
    assert np.array_equal(a.returns, b.returns)
    assert not np.array_equal(a.returns, c.returns)
    assert a.seed == 3 and a.max_steps == 30 and np.all(a.steps == 30)


def test_lower_bound_is_honest_on_tiger() -> None:
    model = tiger()
    result = solve(model, SolverSettings(precision=1e-2, timeout=10.0))
    policy = AlphaVectorPolicy.for_model(model, result.alphas, result.actions)
    sim = simulate(model, BeliefAgent(model, policy), 4000, seed=11)
    assert sim.mean + sim.ci95 >= result.lower


def test_lower_bound_is_honest_on_a_random_model() -> None:
    model = random_model(np.random.default_rng(5), 4, 3, 3, 0.9)
    result = solve(model, SolverSettings(precision=1e-3, timeout=1.0))
    policy = AlphaVectorPolicy.for_model(model, result.alphas, result.actions)
    sim = simulate(model, BeliefAgent(model, policy), 4000, seed=2)
    assert sim.mean + sim.ci95 >= result.lower
    assert sim.mean - sim.ci95 <= result.upper


def test_batched_bayes_update_matches_the_formula() -> None:
    model = random_model(np.random.default_rng(1), 3, 2, 2, 0.9)
    beliefs = np.array([[0.2, 0.3, 0.5], [1.0, 0.0, 0.0], [0.1, 0.8, 0.1]])
    actions = np.array([0, 1, 0])
    obs = np.array([1, 0, 0])
    updated = bayes_update(model, beliefs, actions, obs)
    for e in range(3):
        expected = (beliefs[e] @ model.transition[actions[e]]) * model.observation[
            actions[e], :, obs[e]
        ]
        assert np.allclose(updated[e], expected / expected.sum())


def _fully_observable(model: POMDP) -> POMDP:
    eye = np.tile(np.eye(model.n_states), (model.n_actions, 1, 1))
    return POMDP(
        states=model.states,
        actions=model.actions,
        observations=model.states,
        transition=np.array(model.transition),
        observation=eye,
        reward=np.array(model.reward),
        discount=model.discount,
        initial_belief=np.eye(model.n_states)[0],
    )


def test_trusting_agent_is_mdp_optimal_when_it_sees_the_state() -> None:
    model = _fully_observable(random_model(np.random.default_rng(2), 3, 2, 3, 0.8))
    assert observed_states(model).tolist() == [[0, 1, 2], [0, 1, 2]]
    agent = mdp_baseline(model)
    assert isinstance(agent, TrustingAgent)
    sim = simulate(model, agent, 4000, seed=0)
    v_mdp = agent.q.max(axis=0)[0]
    assert abs(sim.mean - v_mdp) <= sim.ci95 + 1e-9


def test_cap_eight_model_simulates_seeded_and_the_trusting_agent_reads_its_names(
    k8: ClothesModel,
) -> None:
    model = k8.pomdp
    agent = BeliefAgent(model, qmdp_policy(model))
    a = simulate(model, agent, 40, seed=2, max_steps=60)
    b = simulate(model, agent, 40, seed=2, max_steps=60)
    assert np.array_equal(a.returns, b.returns) and np.array_equal(a.steps, b.steps)
    assert a.returns.shape == (40,) and np.all(np.isfinite(a.returns))
    # every observation names the state with the same buckets: seen-L3-Rgt8 -> L3-Rgt8
    named = observed_states(model)
    o = model.observations.index("seen-L3-Rgt8")
    assert model.states[int(named[0, o])] == "L3-Rgt8"
