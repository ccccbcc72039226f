"""Action-value dominance on a model built so that one action is dominated."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from planning.cassandra import parse_pomdp
from planning.clothes import ClothesModel
from planning.dominance import (
    analyze,
    belief_sweep,
    plot_action_values,
    q_values,
    reachable_beliefs,
)
from planning.policy import AlphaVectorPolicy
from planning.solver import SolverSettings, solve
from planning.solver.baselines import qmdp_policy
from tests.planning.test_solver import TIGER

#: Tiger with a fourth action, "listen-badly": costs more than listening and hears nothing.
TIGER_PLUS = (
    TIGER.replace(
        "actions: listen open-left open-right", "actions: listen open-left open-right bad"
    )
    + "\nT: bad\nidentity\nO: bad\nuniform\nR: bad : * : * : * -2\n"
)


def _solved() -> tuple:  # type: ignore[type-arg]
    model = parse_pomdp(TIGER_PLUS, "tiger-plus")
    result = solve(model, SolverSettings(precision=1e-2, timeout=10.0))
    return model, AlphaVectorPolicy.for_model(model, result.alphas, result.actions)


def test_dominated_action_is_found_and_others_are_optimal_somewhere() -> None:
    model, policy = _solved()
    beliefs = reachable_beliefs(model, policy, np.random.default_rng(0), episodes=100, steps=10)
    assert np.allclose(beliefs[0], model.initial_belief)
    reports = analyze(model, policy, beliefs)
    by_name = {r.name: r for r in reports}
    bad = by_name["bad"]
    assert not bad.ever_optimal
    assert bad.dominated_by == 0 and bad.margin > 0.0  # listening is always better
    for name in ("listen", "open-left", "open-right"):
        assert by_name[name].ever_optimal
        assert by_name[name].dominated_by is None
    assert abs(sum(r.optimal_share for r in reports) - 1.0) < 1e-9


def test_q_values_max_is_the_one_step_lookahead_of_the_policy() -> None:
    model, policy = _solved()
    b = np.array([[0.5, 0.5], [0.9, 0.1]])
    q = q_values(model, policy, b)
    assert q.shape == (2, 4)
    # Looking ahead one step on a (near-)converged value cannot lose value.
    assert np.all(q.max(axis=1) >= np.array([policy.value(x) for x in b]) - 1e-6)


def test_plot_is_written(tmp_path: Path) -> None:
    model, policy = _solved()
    rng = np.random.default_rng(1)
    sweep, starts = belief_sweep(model, policy, rng, episodes=2, points=5)
    assert starts[0] == 0 and np.allclose(sweep.sum(axis=1), 1.0)
    reports = analyze(model, policy, reachable_beliefs(model, policy, rng, 50, 5))
    out = tmp_path / "values.png"
    plot_action_values(model, policy, reports, str(out), rng)
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_cap_eight_analysis_covers_every_action(k8: ClothesModel) -> None:
    model = k8.pomdp
    policy = qmdp_policy(model)
    beliefs = reachable_beliefs(model, policy, np.random.default_rng(0), episodes=20, steps=8)
    assert beliefs.shape[1] == 100 and np.allclose(beliefs.sum(axis=1), 1.0)
    reports = analyze(model, policy, beliefs)
    assert [r.action for r in reports] == list(range(22))
    assert abs(sum(r.optimal_share for r in reports) - 1.0) < 1e-9
