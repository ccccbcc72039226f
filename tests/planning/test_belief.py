"""The Bayes belief update and its zero-likelihood recovery."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from planning.belief import (
    ZeroLikelihoodError,
    observation_probabilities,
    update,
    update_with_floor,
)
from planning.clothes import build_clothes_model
from planning.errors import PlanningInputError
from planning.model import POMDP
from planning.statistics import parse_statistics
from planning.synthetic import synthetic_statistics


def _random_model(seed: int, n_s: int, n_a: int, n_o: int, sparse: bool) -> POMDP:
    rng = np.random.default_rng(seed)
    t = rng.dirichlet(np.ones(n_s), size=(n_a, n_s))
    o = rng.dirichlet(np.ones(n_o), size=(n_a, n_s))
    if sparse:  # zero out cells, keep one per row
        t = t * (rng.random(t.shape) < 0.4)
        t[..., 0] += 1e-3
        t /= t.sum(axis=-1, keepdims=True)
        o = o * (rng.random(o.shape) < 0.4)
        o[..., -1] += 1e-3
        o /= o.sum(axis=-1, keepdims=True)
    return POMDP(
        states=tuple(f"s{i}" for i in range(n_s)),
        actions=tuple(f"a{i}" for i in range(n_a)),
        observations=tuple(f"o{i}" for i in range(n_o)),
        transition=t,
        observation=o,
        reward=np.zeros((n_a, n_s)),
        discount=0.95,
        initial_belief=np.full(n_s, 1.0 / n_s),
    )


@settings(max_examples=60, deadline=None)
@given(
    seed=st.integers(0, 2**32 - 1),
    n_s=st.integers(1, 8),
    n_a=st.integers(1, 4),
    n_o=st.integers(1, 6),
    sparse=st.booleans(),
    steps=st.integers(1, 6),
)
def test_belief_stays_a_distribution(
    seed: int, n_s: int, n_a: int, n_o: int, sparse: bool, steps: int
) -> None:
    model = _random_model(seed, n_s, n_a, n_o, sparse)
    rng = np.random.default_rng(seed + 1)
    belief = rng.dirichlet(np.ones(n_s))
    for _ in range(steps):
        action = int(rng.integers(n_a))
        probs = observation_probabilities(model, belief, action)
        observation = int(rng.choice(n_o, p=probs / probs.sum()))
        belief = update(model, belief, action, observation)
        assert belief.shape == (n_s,)
        assert np.all(np.isfinite(belief)) and np.all(belief >= 0.0)
        assert belief.sum() == pytest.approx(1.0, abs=1e-12)


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), n_s=st.integers(2, 10), n_a=st.integers(1, 3))
def test_identity_observations_concentrate_belief_on_true_state(
    seed: int, n_s: int, n_a: int
) -> None:
    rng = np.random.default_rng(seed)
    model = _random_model(seed, n_s, n_a, n_s, sparse=False)
    model = POMDP(
        states=model.states,
        actions=model.actions,
        observations=model.observations,
        transition=model.transition,
        observation=np.broadcast_to(np.eye(n_s), (n_a, n_s, n_s)).copy(),
        reward=model.reward,
        discount=model.discount,
        initial_belief=model.initial_belief,
    )
    belief = rng.dirichlet(np.ones(n_s))
    state = int(rng.choice(n_s, p=belief))
    for _ in range(3):
        action = int(rng.integers(n_a))
        state = int(rng.choice(n_s, p=model.transition[action, state]))
        belief = update(model, belief, action, observation=state)
        expected = np.zeros(n_s)
        expected[state] = 1.0
        np.testing.assert_array_equal(belief, expected)


def _two_state_model() -> POMDP:
    return POMDP(
        states=("empty", "full"),
        actions=("look",),
        observations=("none", "some"),
        transition=np.array([np.eye(2)]),
        observation=np.array([[[1.0, 0.0], [0.2, 0.8]]]),
        reward=np.zeros((1, 2)),
        discount=0.9,
        initial_belief=np.array([1.0, 0.0]),
    )


def test_zero_likelihood_raises_named_error() -> None:
    model = _two_state_model()
    with pytest.raises(ZeroLikelihoodError, match="'some'") as raised:
        update(model, np.array([1.0, 0.0]), 0, 1)
    assert (raised.value.action, raised.value.observation) == (0, 1)
    assert isinstance(raised.value, ValueError)
    assert not isinstance(raised.value, PlanningInputError)


def test_floor_recovers_and_says_so() -> None:
    model = _two_state_model()
    belief, recovered = update_with_floor(model, np.array([1.0, 0.0]), 0, 1, floor=0.01)
    assert recovered
    np.testing.assert_array_equal(belief, [0.0, 1.0])
    exact, recovered = update_with_floor(model, np.array([0.5, 0.5]), 0, 1)
    assert not recovered
    np.testing.assert_array_equal(exact, update(model, np.array([0.5, 0.5]), 0, 1))


def test_floor_cannot_recover_an_observation_impossible_everywhere() -> None:
    model = _two_state_model()
    model = POMDP(
        states=model.states,
        actions=model.actions,
        observations=model.observations,
        transition=model.transition,
        observation=np.array([[[1.0, 0.0], [1.0, 0.0]]]),
        reward=model.reward,
        discount=model.discount,
        initial_belief=model.initial_belief,
    )
    with pytest.raises(ZeroLikelihoodError):
        update_with_floor(model, np.array([0.5, 0.5]), 0, 1)


def test_bad_indices_and_shapes_are_value_errors() -> None:
    model = _two_state_model()
    with pytest.raises(ValueError, match="action index"):
        update(model, np.array([0.5, 0.5]), 3, 0)
    with pytest.raises(ValueError, match="observation index"):
        update(model, np.array([0.5, 0.5]), 0, -1)
    with pytest.raises(ValueError, match="shape"):
        update(model, np.array([1.0]), 0, 0)
    with pytest.raises(ValueError, match="floor"):
        update_with_floor(model, np.array([0.5, 0.5]), 0, 0, floor=0.0)


@pytest.mark.parametrize("cap", [3, 8])
def test_clothes_belief_update_is_bayes_rule_for_any_count_cap(cap: int) -> None:
    model = build_clothes_model(parse_statistics(synthetic_statistics(cap), f"k{cap}")).pomdp
    b = model.initial_belief
    a = model.actions.index("move R->L wrinkle shallow/config-3")
    o = model.observations.index("seen-L1-R2")
    joint = (b @ model.transition[a]) * model.observation[a, :, o]
    np.testing.assert_allclose(update(model, b, a, o), joint / joint.sum(), rtol=1e-12)
    # a move keeps every garment on the table, and garments present are never all
    # missed (synthetic tables): seeing none at all is impossible
    with pytest.raises(ZeroLikelihoodError):
        update(model, b, a, model.observations.index("seen-L0-R0"))
