"""The scenario's deadline (the POMDP planner counts its actions left): checked, wired."""

from __future__ import annotations

from pathlib import Path

import pytest

from behaviors.episodes.scenario import SCENARIO_DIR, load_scenario, scenario_from_dict
from behaviors.episodes.scenario_deadline import Deadline
from behaviors.episodes.wiring import load_planner
from behaviors.errors import ExecutiveInputError
from behaviors.executive.planners import DeadlinePlanner
from tests.behaviors.conftest import write_scenario


def test_a_deadline_round_trips_through_the_log_header(tmp_path: Path) -> None:
    path = write_scenario(tmp_path, deadline={"actions_left": 6, "rollouts": 200})
    scenario = load_scenario(path)
    assert scenario.deadline == Deadline(actions_left=6, rollouts=200)
    again = scenario_from_dict(scenario.to_dict(), source="header", base=tmp_path)
    assert again.deadline == scenario.deadline


def test_without_one_the_header_is_as_before(tmp_path: Path) -> None:
    scenario = load_scenario(write_scenario(tmp_path))
    assert scenario.deadline is None and "deadline" not in scenario.to_dict()


@pytest.mark.parametrize(
    ("overrides", "field", "expected"),
    [
        ({"planner": "mdp"}, "deadline", "no deadline for planner mdp (only pomdp)"),
        ({"deadline": 8}, "deadline", "a mapping of actions_left and rollouts"),
        ({"deadline": {"actions_left": 8}}, "deadline", "a mapping of actions_left and"),
        ({"deadline": {"actions_left": 0, "rollouts": 5}}, "deadline.actions_left", "[1, 30]"),
        ({"deadline": {"actions_left": 31, "rollouts": 5}}, "deadline.actions_left", "[1, 30]"),
        ({"deadline": {"actions_left": 3, "rollouts": 2.5}}, "deadline.rollouts", "an integer"),
    ],
)
def test_a_bad_deadline_is_one_message_naming_file_field_and_expected_value(
    tmp_path: Path, overrides: dict[str, object], field: str, expected: str
) -> None:
    overrides = dict(overrides)
    if "deadline" not in overrides:
        overrides["deadline"] = {"actions_left": 3, "rollouts": 10}
    path = write_scenario(tmp_path, **overrides)
    with pytest.raises(ExecutiveInputError) as raised:
        load_scenario(path)
    message = str(raised.value)
    assert message.startswith(str(path)) and f"{field}: expected" in message
    assert expected in message


def test_a_planner_override_drops_the_pomdps_deadline_but_the_file_cannot_name_both(
    tmp_path: Path,
) -> None:
    path = write_scenario(tmp_path, deadline={"actions_left": 6, "rollouts": 200})
    for planner in ("mdp", "greedy", "oracle"):
        scenario = load_scenario(path, {"planner": planner})
        assert scenario.planner == planner and scenario.deadline is None
    assert load_scenario(path, {"planner": "pomdp"}).deadline == Deadline(6, 200)
    with pytest.raises(ExecutiveInputError, match="no deadline for planner mdp"):
        load_scenario(path, {"planner": "mdp", "deadline": {"actions_left": 6, "rollouts": 9}})
    both = write_scenario(tmp_path, planner="mdp", deadline={"actions_left": 6, "rollouts": 9})
    with pytest.raises(ExecutiveInputError, match="no deadline for planner mdp"):
        load_scenario(both)


def test_the_bundled_deadline_scenarios_build_the_counting_planner() -> None:
    import numpy as np

    for name in (
        "laundry-3-partial",
        "laundry-3-total",
        "histogram-3-total",
        "laundry-3-partial-learned",
    ):
        scenario = load_scenario(SCENARIO_DIR / f"{name}-deadline.yaml")
        assert scenario.deadline == Deadline(actions_left=8, rollouts=500)
        _, planner = load_planner(scenario, rng=np.random.default_rng(0))
        assert isinstance(planner.inner, DeadlinePlanner)  # type: ignore[attr-defined]
