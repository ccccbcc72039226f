"""Where the executive lets go of a garment it moves: offset by where it was held."""

from __future__ import annotations

from behaviors.episodes.episode import run_episode
from behaviors.executive.placing import drop_offset
from behaviors.executive.ports import GraspPoint
from behaviors.executive.tree import TreeConfig, build_tree
from tests.behaviors.fakes import (
    FAKE_MODEL,
    MOVE_RIGHT_TO_LEFT,
    REMOVE_LEFT,
    FakePerception,
    FakeTwin,
    ScriptedPlanner,
)


def test_the_offset_is_the_grasp_point_from_the_cloths_centre() -> None:
    assert drop_offset(GraspPoint(0.62, -0.10, 0.03), (0.58, -0.21)) == (0.04, 0.11)
    assert drop_offset(GraspPoint(0.62, -0.10, 0.03), None) == (0.0, 0.0)


def test_a_move_lets_go_offset_by_where_it_grasped_and_a_remove_over_the_basket() -> None:
    twin = FakeTwin(left=0, right=1)
    run_episode(
        build_tree(TreeConfig()),
        twin=twin,
        perception=FakePerception(),
        planner=ScriptedPlanner([MOVE_RIGHT_TO_LEFT, REMOVE_LEFT]),
        model=FAKE_MODEL,
        on_step=lambda record: None,
    )
    leaves = [r for r in twin.requests if r.kind == "leave"]
    assert [r.place for r in leaves] == ["left", "basket"]
    # the fake sees the highest point at y = 0, the cloth centred at y = -0.04
    assert leaves[0].drop_offset_m == (0.0, 0.04)
    assert leaves[1].drop_offset_m == (0.0, 0.0)
