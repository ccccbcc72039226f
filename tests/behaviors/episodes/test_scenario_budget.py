"""The scenario's planner pomcp / pouct and its planning_budget: checked, named, wired."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from behaviors.cli import main
from behaviors.episodes.scenario import SCENARIO_DIR, load_scenario, scenario_from_dict
from behaviors.errors import ExecutiveInputError
from planning.online.settings import SearchSettings
from tests.behaviors.conftest import write_scenario


def test_an_online_planner_without_a_budget_gets_the_defaults_and_needs_no_policy(
    tmp_path: Path,
) -> None:
    scenario = load_scenario(write_scenario(tmp_path, planner="pomcp", policy="none.policy"))
    assert scenario.planner == "pomcp" and scenario.planning_budget == SearchSettings()
    assert scenario.to_dict()["planning_budget"] == SearchSettings().to_dict()


def test_a_budget_round_trips_through_the_log_header(tmp_path: Path) -> None:
    budget = {"seconds": 0.25, "max_depth": 12, "exploration": 50, "rollout": "mdp"}
    scenario = load_scenario(write_scenario(tmp_path, planner="pouct", planning_budget=budget))
    assert scenario.planning_budget == SearchSettings(
        simulations=0, seconds=0.25, max_depth=12, exploration=50.0, rollout="mdp"
    )
    again = scenario_from_dict(scenario.to_dict(), source="header", base=tmp_path)
    assert again.planning_budget == scenario.planning_budget


def test_the_other_planners_have_no_budget_in_their_header(tmp_path: Path) -> None:
    scenario = load_scenario(write_scenario(tmp_path))
    assert scenario.planning_budget is None and "planning_budget" not in scenario.to_dict()


@pytest.mark.parametrize(
    ("planner", "budget", "field", "expected"),
    [
        ("pomdp", {"simulations": 10}, "planning_budget", "no planning_budget for planner pomdp"),
        ("pomcp", 100, "planning_budget", "a mapping of simulations, seconds"),
        ("pomcp", {"sims": 100}, "planning_budget", "a mapping of simulations, seconds"),
        ("pomcp", {"max_depth": 5}, "planning_budget", "exactly one of simulations and seconds"),
        ("pouct", {"simulations": 5, "seconds": 1}, "planning_budget", "exactly one of"),
        ("pomcp", {"simulations": 0}, "planning_budget.simulations", "an integer in [1, "),
        ("pomcp", {"simulations": 2.5}, "planning_budget.simulations", "an integer in [1, "),
        ("pouct", {"seconds": -1}, "planning_budget.seconds", "a number in (0, 3600]"),
        ("pomcp", {"simulations": 9, "max_depth": 0}, "planning_budget.max_depth", "[1, 1000]"),
        ("pomcp", {"simulations": 9, "particles": True}, "planning_budget.particles", "[1, "),
        ("pomcp", {"simulations": 9, "rollout": "x"}, "planning_budget.rollout", "uniform or mdp"),
    ],
)
def test_a_bad_budget_is_one_message_naming_file_field_and_expected_value(
    tmp_path: Path, planner: str, budget: object, field: str, expected: str
) -> None:
    path = write_scenario(tmp_path, planner=planner, planning_budget=budget)
    with pytest.raises(ExecutiveInputError) as raised:
        load_scenario(path)
    message = str(raised.value)
    assert message.startswith(f"{path}: {field}: expected ") and expected in message


def test_the_command_line_reports_a_bad_budget_in_one_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = write_scenario(tmp_path, planner="pomcp", planning_budget={"simulations": -5})
    assert main(["run", str(path), "--quiet"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "planning_budget.simulations: expected" in err
    assert "Traceback" not in err


def test_the_wiring_builds_the_online_planners_from_the_planner_stream() -> None:
    from behaviors.episodes.wiring import load_planner

    for name in ("pomcp", "pouct"):
        scenario = load_scenario(SCENARIO_DIR / "default.yaml", {"planner": name})
        with pytest.raises(ValueError, match="planner stream"):
            load_planner(scenario)
        model, planner = load_planner(scenario, rng=np.random.default_rng(0))
        assert planner.name == name
        belief = planner.update(planner.initial_belief(), None, 3).belief
        assert 0 <= planner.action(belief) < len(model.actions)


def test_the_bundled_pomcp_scenario_is_the_default_but_for_its_planner() -> None:
    default = load_scenario(SCENARIO_DIR / "default.yaml").to_dict()
    pomcp = load_scenario(SCENARIO_DIR / "default-pomcp.yaml").to_dict()
    assert pomcp["planner"] == "pomcp" and pomcp.pop("planning_budget")
    assert default.pop("deadline") and "deadline" not in pomcp  # the offline POMDP planner's own
    different = {k for k in default if default[k] != pomcp[k]}
    assert different == {"name", "description", "planner"}
