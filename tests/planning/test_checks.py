"""check_model: distributions, indices, rewards, discount, terminal states."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

from planning.checks import SUM_TOLERANCE, check_model, terminal_states
from planning.errors import PlanningInputError
from planning.model import POMDP


def _model(**changes: Any) -> POMDP:
    fields: dict[str, Any] = {
        "states": ("a", "b"),
        "actions": ("go",),
        "observations": ("x", "y"),
        "transition": np.array([[[0.5, 0.5], [0.0, 1.0]]]),
        "observation": np.array([[[0.9, 0.1], [0.2, 0.8]]]),
        "reward": np.array([[-1.0, 0.0]]),
        "discount": 0.9,
        "initial_belief": np.array([1.0, 0.0]),
    }
    fields.update(changes)
    return POMDP(**fields)


def test_valid_model_passes_and_terminal_states_are_found() -> None:
    model = _model()
    check_model(model)
    np.testing.assert_array_equal(terminal_states(model), [False, True])


def test_sums_within_tolerance_pass() -> None:
    check_model(_model(initial_belief=np.array([1.0 - SUM_TOLERANCE / 2, 0.0])))


@pytest.mark.parametrize(
    ("changes", "fragment"),
    [
        ({"transition": np.array([[[0.5, 0.4], [0.0, 1.0]]])}, "transition[go, a, :]"),
        ({"observation": np.array([[[0.9, 0.1], [1.2, -0.2]]])}, "observation[go, b, x]"),
        ({"initial_belief": np.array([0.5, 0.4])}, "initial_belief: expected"),
        ({"reward": np.array([[np.inf, 0.0]])}, "reward[go, a]: expected a finite"),
        ({"discount": 1.0}, "discount: expected a number in (0, 1)"),
        ({"discount": 0.0}, "discount: expected a number in (0, 1)"),
        ({"states": ("a", "a")}, "states: expected distinct names"),
        ({"terminal": np.array([True, False])}, "terminal[a]: expected an absorbing state"),
        ({"transition": np.array([[[np.nan, 1.0], [0.0, 1.0]]])}, "transition[go, a, a]"),
    ],
)
def test_problems_are_named(changes: dict[str, Any], fragment: str) -> None:
    with pytest.raises(PlanningInputError) as raised:
        check_model(_model(**changes), source="m.pomdp")
    message = str(raised.value)
    assert message.startswith("m.pomdp: ") and fragment in message, message


def test_terminal_with_reward_is_rejected() -> None:
    model = _model(reward=np.array([[-1.0, 2.0]]), terminal=np.array([False, True]))
    with pytest.raises(PlanningInputError, match=r"rewards 2\.0"):
        check_model(model)
