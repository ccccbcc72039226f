"""Stray cloth (outside both areas) from perception to the episode log; the planner is told
of it only when both areas are seen empty (never "the table is empty" while cloth lies on it)."""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path
from typing import Any

import numpy as np

from behaviors.episodes.episode import NodeStatus, StepRecord
from behaviors.episodes.episode_log import dumps, read_log, step_from_line, step_line
from behaviors.episodes.frames import caption
from behaviors.episodes.scenario import Scenario, load_scenario
from behaviors.episodes.session import Components, SeedStreams, run_scenario
from behaviors.episodes.wiring import PerceptionAdapter
from behaviors.executive.leaves import told_to_planner
from behaviors.executive.ports import GraspPoint, GroundTruth, Percept
from tests.behaviors.fakes import FakePerception, fake_builder
from tests.perception.scenes import shoot, strip, table


def _steps(path: Path) -> list[dict[str, Any]]:
    """The step lines of an episode log."""
    return [obj for obj in read_log(path) if obj["type"] == "step"]


def _record(**changes: object) -> StepRecord:
    record = StepRecord(
        step=1, sim_steps=100, sim_time_s=0.4, seen=(0, 2), observation=2,
        belief=(0.0,) * 2 + (1.0,) + (0.0,) * 22, belief_note="", action=3,
        action_name="move R->L highest shallow",
        grasp_point=(0.05, -0.1, 0.02), reward=-1.0, removed=0,
        truth=GroundTruth(left=0, right=2, basket=0, elsewhere=0),
        tree=(NodeStatus(0, "Sequence", "root", "SUCCESS", ""),), outcome=None, reason="",
        stray_seen=1, stray_area_m2=0.0072,
    )  # fmt: skip
    return dataclasses.replace(record, **changes)  # type: ignore[arg-type]


def test_a_step_record_with_stray_cloth_round_trips_through_a_log_line() -> None:
    record = _record()
    obj = json.loads(dumps(step_line(record)))
    assert obj["stray_seen"] == 1 and obj["stray_area_m2"] == 0.0072
    assert step_from_line(obj) == record


def test_an_older_log_line_without_stray_fields_loads_with_none_seen() -> None:
    obj = json.loads(dumps(step_line(_record())))
    del obj["stray_seen"], obj["stray_area_m2"]
    record = step_from_line(obj)
    assert (record.stray_seen, record.stray_area_m2) == (0, 0.0)
    assert record == _record(stray_seen=0, stray_area_m2=0.0)


def test_percept_fakes_default_to_no_stray_cloth() -> None:
    percept = Percept(1, 2, {})
    assert (percept.stray_seen, percept.stray_area_m2) == (0, 0.0)


def test_the_caption_names_stray_garments_only_when_there_are_some() -> None:
    assert caption(_record())[1].startswith("seen L=0 R=2 stray=1; ")
    assert caption(_record(stray_seen=0))[1].startswith("seen L=0 R=2; ")


def _stray_builder(scenario: Scenario, seeds: SeedStreams) -> Components:
    parts = fake_builder(scenario, seeds)
    return dataclasses.replace(parts, perception=FakePerception(stray=(2, 0.0125)))


def test_every_logged_step_records_what_perception_saw_outside_the_areas(
    scenario_file: Path, tmp_path: Path
) -> None:
    scenario = load_scenario(scenario_file)
    plain, stray = tmp_path / "plain.jsonl", tmp_path / "stray.jsonl"
    with plain.open("w", encoding="utf-8") as log:
        run_scenario(scenario, fake_builder, log=log)
    with stray.open("w", encoding="utf-8") as log:
        run_scenario(scenario, _stray_builder, log=log)
    plain_steps, stray_steps = _steps(plain), _steps(stray)
    assert all((s["stray_seen"], s["stray_area_m2"]) == (0, 0.0) for s in plain_steps)
    assert all((s["stray_seen"], s["stray_area_m2"]) == (2, 0.0125) for s in stray_steps)
    # Logged only: the planner sees the same observations and plans the same actions.
    keep = ("observation", "action", "belief", "seen")
    assert [[s[k] for k in keep] for s in plain_steps] == [
        [s[k] for k in keep] for s in stray_steps
    ]


def test_the_perception_adapter_carries_stray_cloth_into_the_percept() -> None:
    frame = shoot(strip(strip(table(), -0.03, 0.03, y=0.2), 0.15, 0.35, colour=2))
    percept = PerceptionAdapter(np.random.default_rng(0)).perceive(frame)
    assert (percept.seen_left, percept.seen_right, percept.stray_seen) == (0, 1, 1)
    assert abs(percept.stray_area_m2 - 0.0072) < 0.0008


def test_the_adapter_says_which_area_stray_cloth_is_nearer_and_where_its_highest_point_is() -> None:
    # Synthetic table: the left area ends at x = -0.05, the right begins at +0.05.
    frame = shoot(strip(table(), -0.045, 0.015, y=0.2))
    percept = PerceptionAdapter(np.random.default_rng(0)).perceive(frame)
    assert (percept.seen_left, percept.seen_right) == (0, 0)
    assert percept.stray_seen == 1 and percept.stray_near == (1, 0)
    point = percept.stray_points[("left", "highest")]
    assert -0.05 < point.x < 0.0 and abs(point.y - 0.2) < 0.07
    assert percept.stray_points[("left", "wrinkle")] == point


_STRAY_POINT = GraspPoint(0.0, -0.36, 0.02)
_AREA_POINT = GraspPoint(0.3, 0.1, 0.03)


def test_with_both_areas_seen_empty_stray_garments_are_told_in_the_nearer_area() -> None:
    percept = Percept(
        0, 0, {}, stray_seen=2, stray_area_m2=0.01, stray_near=(0, 2),
        stray_points={("right", "highest"): _STRAY_POINT, ("right", "wrinkle"): _STRAY_POINT},
    )  # fmt: skip
    seen, points, note = told_to_planner(percept)
    assert seen == (0, 2)
    assert points == {("right", "highest"): _STRAY_POINT, ("right", "wrinkle"): _STRAY_POINT}
    assert "stray" in note


def test_stray_cloth_beside_garments_seen_on_an_area_is_logged_only() -> None:
    points = {("left", "highest"): _AREA_POINT}
    percept = Percept(
        1, 0, points, stray_seen=1, stray_near=(0, 1),
        stray_points={("right", "highest"): _STRAY_POINT},
    )  # fmt: skip
    assert told_to_planner(percept) == ((1, 0), points, "")


def test_an_empty_table_without_stray_cloth_is_told_empty() -> None:
    assert told_to_planner(Percept(0, 0, {})) == ((0, 0), {}, "")


def _stray_nearer_right_builder(scenario: Scenario, seeds: SeedStreams) -> Components:
    parts = fake_builder(scenario, seeds)
    stray = FakePerception(stray=(1, 0.004), stray_near=(0, 1))
    return dataclasses.replace(parts, perception=stray)


def test_an_episode_never_ends_as_goal_while_stray_cloth_is_seen(
    scenario_file: Path, tmp_path: Path
) -> None:
    scenario = load_scenario(scenario_file)
    plain = run_scenario(scenario, fake_builder)
    assert plain.outcome == "goal"
    path = tmp_path / "stray.jsonl"
    with path.open("w", encoding="utf-8") as log:
        summary = run_scenario(scenario, _stray_nearer_right_builder, log=log)
    assert summary.outcome != "goal"
    steps = _steps(path)
    assert steps and all(s["seen"] != [0, 0] for s in steps)
    told = [s for s in steps if "stray cloth told" in json.dumps(s["tree"])]
    assert told  # once the areas were empty, the stray garment was told in the right area
