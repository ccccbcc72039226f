"""The planner adapters on a small real POMDP built here (two states, Tiger-like)."""

from __future__ import annotations

import numpy as np

from behaviors.planners import MdpPlanner, PomdpPlanner
from planning.model import POMDP


def _model() -> POMDP:
    # states: garment under (0) or not (1); actions: look (0), act (1); observations name states
    transition = np.array([np.eye(2), np.eye(2)])
    observation = np.array([[[0.8, 0.2], [0.2, 0.8]], [[1.0, 0.0], [0.0, 1.0]]])
    return POMDP(
        states=("under", "clear"),
        actions=("look", "act"),
        observations=("under", "clear"),
        transition=transition,
        observation=observation,
        reward=np.array([[-1.0, -1.0], [-10.0, 5.0]]),
        discount=0.95,
        initial_belief=np.array([0.5, 0.5]),
    )


class _Threshold:
    """Act when P(clear) >= 0.9, else look."""

    def action(self, belief: np.ndarray) -> int:
        return 1 if belief[1] >= 0.9 else 0


def test_pomdp_planner_applies_bayes_rule() -> None:
    planner = PomdpPlanner(_model(), _Threshold())
    b0 = planner.initial_belief()
    assert planner.update(b0, None, 1).belief.tolist() == [0.5, 0.5]  # prior kept
    b1 = planner.update(b0, 0, 1)
    assert np.allclose(b1.belief, [0.2, 0.8]) and b1.note == ""
    b2 = planner.update(b1.belief, 0, 1)
    assert np.allclose(b2.belief, [0.04 / 0.68, 0.64 / 0.68])
    assert planner.action(b1.belief) == 0 and planner.action(b2.belief) == 1


def test_pomdp_planner_notes_the_floor_recovery() -> None:
    planner = PomdpPlanner(_model(), _Threshold(), floor=0.01)
    certain = np.array([1.0, 0.0])
    step = planner.update(certain, 1, 1)  # 'act' observes exactly: 'clear' impossible from 'under'
    assert step.note == "zero-likelihood observation: floor 0.01 recovery"
    assert np.allclose(step.belief, [0.0, 1.0])


def test_mdp_planner_takes_the_observation_as_the_state() -> None:
    model = _model()
    q = np.array([[0.0, 1.0], [2.0, 0.5]])  # best action: state 0 -> act, state 1 -> look
    planner = MdpPlanner(model, q)
    step = planner.update(planner.initial_belief(), 0, 1)
    assert step.belief.tolist() == [0.0, 1.0]
    assert planner.action(step.belief) == 0
    assert planner.action(planner.update(step.belief, None, 0).belief) == 1
