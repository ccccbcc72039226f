"""Compaction: the vectors kept act like all of them on the beliefs met; it stops in time."""

from __future__ import annotations

import numpy as np
import pytest

from planning.compaction import STEP_PRODUCTS, compact_vectors, wave_size
from planning.policy import AlphaVectorPolicy
from planning.simulate import BeliefAgent, simulate
from planning.solver import SolverSettings, solve
from tests.planning.test_solver import random_model, tiger


class Ticks:
    """A clock that advances by ``tick`` seconds each time it is read."""

    def __init__(self, tick: float) -> None:
        self.now = 0.0
        self.tick = tick
        self.reads = 0

    def __call__(self) -> float:
        self.now += self.tick
        self.reads += 1
        return self.now


def test_compacted_vectors_act_like_all_of_them_on_the_beliefs_met() -> None:
    model = random_model(np.random.default_rng(9), 4, 3, 3, 0.9)
    result = solve(model, SolverSettings(precision=1e-4, timeout=2.0))
    compaction = compact_vectors(model, result.alphas, result.actions, episodes=300, seed=4)
    keep = compaction.keep
    assert compaction.complete and compaction.episodes >= 300
    assert len(keep) <= len(result.alphas) and len(set(keep.tolist())) == len(keep)
    full = AlphaVectorPolicy.for_model(model, result.alphas, result.actions)
    small = AlphaVectorPolicy.for_model(model, result.alphas[keep], result.actions[keep])
    assert small.value(model.initial_belief) == full.value(model.initial_belief)
    # the first wave holds all 300 episodes: it draws what simulate draws with the same seed
    a = simulate(model, BeliefAgent(model, full), 300, seed=4)
    b = simulate(model, BeliefAgent(model, small), 300, seed=4)
    assert np.array_equal(a.returns, b.returns)


def test_a_deadline_already_past_keeps_b0s_vector_only() -> None:
    model = tiger()
    result = solve(model, SolverSettings(precision=1e-2, timeout=5.0))
    compaction = compact_vectors(model, result.alphas, result.actions, deadline=-1.0)
    assert not compaction.complete and compaction.steps == 0 and compaction.episodes == 0
    best = int(np.argmax(result.alphas @ model.initial_belief))
    assert compaction.keep.tolist() == [best]


def test_compaction_stops_within_one_step_of_its_deadline() -> None:
    model = tiger()  # no terminal state: every episode runs the whole horizon (~280 steps)
    result = solve(model, SolverSettings(precision=1e-2, timeout=5.0))
    clock = Ticks(1.0)
    compaction = compact_vectors(
        model, result.alphas, result.actions, episodes=50, deadline=10.0, clock=clock
    )
    assert not compaction.complete
    assert clock.reads == 11  # one read per step: 10 steps before the deadline, one after
    assert compaction.steps == 10 * 50 and compaction.episodes == 0
    assert set(compaction.keep.tolist()) <= set(range(len(result.alphas)))


def test_waves_are_sized_by_the_cost_of_a_step() -> None:
    assert wave_size(25, 500, 625, 2000) == min(2000, STEP_PRODUCTS // (25 * 525))
    assert wave_size(870, 130, 870**2, 2000) == STEP_PRODUCTS // (870 * 1000)
    assert wave_size(870, 130, 1870, 2000) == STEP_PRODUCTS // (870 * 130 + 1870)
    assert wave_size(10**5, 10**5, 10**10, 2000) == 1
    with pytest.raises(ValueError, match="episodes"):
        compact_vectors(tiger(), np.zeros((1, 2)), np.zeros(1, dtype=np.int64), episodes=0)
