"""Scenario files: valid ones load; each invalid field gets one message naming file and field."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import pytest

from behaviors.cli import main
from behaviors.episodes.scenario import PROJECT_ROOT, load_scenario, scenario_from_dict
from behaviors.errors import ExecutiveInputError
from tests.behaviors.conftest import write_scenario


def test_valid_scenario_loads(scenario_file: Path) -> None:
    scenario = load_scenario(scenario_file)
    assert scenario.seed == 11 and len(scenario.garments) == 3
    assert scenario.garments[1].colour == (40, 200, 40)
    assert scenario.model == (scenario_file.parent / "model.yaml").resolve()
    assert scenario.camera_noise.depth_std_m == 0.001


def test_round_trip_through_plain_data(scenario_file: Path) -> None:
    scenario = load_scenario(scenario_file)
    again = scenario_from_dict(scenario.to_dict(), source="x", base=PROJECT_ROOT)
    assert again.to_dict() == scenario.to_dict()


def test_retiring_basket_garments_is_in_the_header_only_when_asked(tmp_path: Path) -> None:
    plain = load_scenario(write_scenario(tmp_path))
    assert plain.retire_in_basket is False and "retire_in_basket" not in plain.to_dict()
    (tmp_path / "on").mkdir()
    retiring = load_scenario(write_scenario(tmp_path / "on", retire_in_basket=True))
    assert retiring.to_dict()["retire_in_basket"] is True
    again = scenario_from_dict(retiring.to_dict(), source="x", base=PROJECT_ROOT)
    assert again.retire_in_basket is True


def test_parking_resting_cloth_is_in_the_header_only_when_asked(tmp_path: Path) -> None:
    from behaviors.episodes.wiring import twin_config

    plain = load_scenario(write_scenario(tmp_path))
    assert plain.park_resting is False and "park_resting" not in plain.to_dict()
    assert twin_config(plain, 1).park_resting is False
    (tmp_path / "on").mkdir()
    parking = load_scenario(write_scenario(tmp_path / "on", park_resting=True))
    assert parking.to_dict()["park_resting"] is True and twin_config(parking, 1).park_resting
    again = scenario_from_dict(parking.to_dict(), source="x", base=PROJECT_ROOT)
    assert again.park_resting is True


def test_a_greedy_scenario_loads_without_a_policy_and_wires_the_diagnostic(
    tmp_path: Path,
) -> None:
    from behaviors.episodes.scenario import PLANNERS, SCENARIO_DIR
    from behaviors.episodes.wiring import load_planner
    from behaviors.executive.planners import GREEDY_NAME

    assert "greedy" in PLANNERS
    path = write_scenario(tmp_path, planner="greedy", policy="no-such.policy")
    assert load_scenario(path).planner == "greedy"  # the policy file need not exist
    scenario = load_scenario(SCENARIO_DIR / "default.yaml", {"planner": "greedy"})
    model, planner = load_planner(scenario)
    assert planner.name == GREEDY_NAME and "diagnostic" in planner.name
    seen = planner.update(planner.initial_belief(), None, 5 * 0 + 3).belief  # 3 seen, right
    assert model.actions[planner.action(seen)].kind == "remove"
    assert model.actions[planner.action(seen)].source == "right"


def test_the_perception_mode_is_in_the_header_only_when_not_the_default(tmp_path: Path) -> None:
    plain = load_scenario(write_scenario(tmp_path))
    assert plain.perception == "project" and "perception" not in plain.to_dict()
    explicit = load_scenario(write_scenario(tmp_path, perception="project"))
    assert explicit == dataclasses.replace(plain, source=explicit.source)
    assert explicit.to_dict() == plain.to_dict()  # the same header as without the field
    paper = load_scenario(write_scenario(tmp_path, perception="colour-histogram"))
    assert paper.perception == "colour-histogram"
    assert paper.to_dict()["perception"] == "colour-histogram"
    again = scenario_from_dict(paper.to_dict(), source="x", base=PROJECT_ROOT)
    assert again.perception == "colour-histogram" and again.to_dict() == paper.to_dict()
    assert paper.pile_recipe() == plain.pile_recipe()  # the same pile, seen otherwise


def test_a_bad_perception_mode_is_one_message_naming_the_field(tmp_path: Path) -> None:
    path = write_scenario(tmp_path, perception="histogram")
    with pytest.raises(ExecutiveInputError) as raised:
        load_scenario(path)
    assert str(raised.value) == (
        f"{path}: perception: expected project or colour-histogram, found 'histogram'"
    )


@pytest.mark.parametrize(
    ("override", "field", "expected"),
    [
        ({"occlusion": "some"}, "occlusion", "partial or total"),
        ({"planner": "qmdp"}, "planner", "pomdp or mdp"),
        ({"seed": -1}, "seed", "an integer"),
        ({"step_budget": 0}, "step_budget", "an integer in [1, 10000]"),
        ({"goal_threshold": 1.5}, "goal_threshold", "a number in (0, 1]"),
        ({"garments": []}, "garments", "a list of 1 to 10"),
        ({"garments": [{"size_m": [0.3], "colour": [1, 2, 3]}]}, "garments[0].size_m", ""),
        ({"garments": [{"size_m": [0.3, 0.2], "colour": [1, 2, 300]}]}, "garments[0].colour", ""),
        ({"model": "nowhere.yaml"}, "model", "an existing file"),
        ({"colour": "red"}, "colour", "one of the fields"),
        ({"retire_in_basket": "yes"}, "retire_in_basket", "true or false"),
        ({"park_resting": 1}, "park_resting", "true or false"),
        ({"perception": 3}, "perception", "project or colour-histogram"),
    ],
)
def test_invalid_field_is_named(
    tmp_path: Path, override: dict[str, object], field: str, expected: str
) -> None:
    path = write_scenario(tmp_path, **override)
    with pytest.raises(ExecutiveInputError) as raised:
        load_scenario(path)
    message = str(raised.value)
    assert message.startswith(f"{path}: {field}: ")
    assert expected in message


def test_cli_reports_one_line_and_exits_2(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = write_scenario(tmp_path, occlusion="heavy")
    assert main(["run", str(path), "--quiet"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and f"{path}: occlusion:" in err and "Traceback" not in err


def test_not_yaml_is_reported(tmp_path: Path) -> None:
    path = tmp_path / "bad.yaml"
    path.write_text("seed: [1,\n")
    with pytest.raises(ExecutiveInputError, match="not valid YAML"):
        load_scenario(path)


def test_mdp_planner_needs_no_policy_file(tmp_path: Path) -> None:
    path = write_scenario(tmp_path, policy="not-solved-yet.policy")
    with pytest.raises(ExecutiveInputError, match="policy: expected an existing file"):
        load_scenario(path)
    scenario = load_scenario(path, {"planner": "mdp"})
    assert scenario.planner == "mdp" and not scenario.policy.exists()


def test_the_pile_recipe_names_seed_garments_and_occlusion_and_nothing_else() -> None:
    k3 = load_scenario(PROJECT_ROOT / "scenarios" / "twin-8-partial.yaml", {"seed": 1011})
    k8 = load_scenario(PROJECT_ROOT / "scenarios" / "twin-8-partial-k8.yaml", {"seed": 1011})
    assert k3.model != k8.model  # another model and policy, the same piles
    assert k3.pile_recipe() == k8.pile_recipe()
    assert len(k3.pile_recipe()) == 64 and int(k3.pile_recipe(), 16) >= 0
    other_seed = load_scenario(PROJECT_ROOT / "scenarios" / "twin-8-partial.yaml", {"seed": 1012})
    assert other_seed.pile_recipe() != k3.pile_recipe()
    total = dataclasses.replace(k3, occlusion="total")
    fewer = dataclasses.replace(k3, garments=k3.garments[:-1])
    assert len({k3.pile_recipe(), total.pile_recipe(), fewer.pile_recipe()}) == 3


def test_overrides_are_validated_too(tmp_path: Path) -> None:
    with pytest.raises(ExecutiveInputError, match="seed: expected an integer"):
        load_scenario(write_scenario(tmp_path), {"seed": -3})


@pytest.mark.parametrize(
    "path", sorted((PROJECT_ROOT / "scenarios").glob("*.yaml")), ids=lambda p: p.stem
)
def test_every_bundled_scenario_loads_with_a_policy_solved_for_its_model(path: Path) -> None:
    from planning.clothes import load_clothes_model
    from planning.policy import load_policy

    scenario = load_scenario(path)
    assert scenario.name == path.stem
    model = load_clothes_model(scenario.model)
    if scenario.planner == "pomdp":
        load_policy(scenario.policy, model.pomdp)  # refuses a policy solved for another model
