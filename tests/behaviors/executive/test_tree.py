"""The tree against the scripted fakes: exact status traces, one letter per tick.

Letters: S success, F failure, R running, - invalid.  Motions take 2 physics
steps; a motion that starts in the tick where the previous one finished
waits one tick (lockstep: one physics step per tick), so a whole move or
remove (grasp, lift, leave, settle) takes 8 ticks.
"""

from __future__ import annotations

import py_trees
import pytest

from behaviors.episodes.episode import StepRecord, Summary, run_episode
from behaviors.executive.clock import LockstepError
from behaviors.executive.tree import TreeConfig, build_tree
from tests.behaviors.fakes import (
    FAKE_MODEL,
    MOVE_LEFT_TO_RIGHT,
    MOVE_RIGHT_TO_LEFT,
    REMOVE_LEFT,
    REMOVE_RIGHT,
    FakePerception,
    FakeTwin,
    ScriptedPlanner,
)

LETTER = {"SUCCESS": "S", "FAILURE": "F", "RUNNING": "R", "INVALID": "-"}
TRACED = ("Cycle", "Perceive", "Plan", "Grasp", "Remove grasp", "Move branch", "Remove branch")


def _run(
    twin: FakeTwin,
    planner: ScriptedPlanner,
    config: TreeConfig,
    perception: FakePerception | None = None,
) -> tuple[Summary, list[StepRecord], dict[str, str]]:
    root = build_tree(config)
    nodes: dict[str, py_trees.behaviour.Behaviour] = {n.name: n for n in root.iterate()}
    traces = {name: "" for name in TRACED}
    records: list[StepRecord] = []

    def on_tick() -> None:
        for name in TRACED:
            traces[name] += LETTER[nodes[name].status.name]

    summary = run_episode(
        root,
        twin=twin,
        perception=perception or FakePerception(),
        planner=planner,
        model=FAKE_MODEL,
        on_step=records.append,
        on_tick=on_tick,
    )
    return summary, records, traces


def test_dispatch_redecides_after_every_plan_step() -> None:
    twin = FakeTwin(right=2)
    planner = ScriptedPlanner([MOVE_RIGHT_TO_LEFT, REMOVE_LEFT, REMOVE_RIGHT])
    summary, records, traces = _run(twin, planner, TreeConfig(goal_threshold=0.95))
    # move (8 ticks), remove left (8), remove right (8), then the goal tick.
    assert traces["Move branch"] == "RRRRRRRS" + "F" * 8 + "F" * 8 + "-"
    assert traces["Remove branch"] == "-" * 8 + "RRRRRRRS" + "RRRRRRRS" + "-"
    # a finished motion keeps SUCCESS until its sequence restarts
    assert traces["Grasp"] == "RSSSSSSS" + "-" * 8 + "-" * 8 + "-"
    assert traces["Remove grasp"] == "-" * 8 + "RSSSSSSS" + "RSSSSSSS" + "-"
    assert traces["Plan"] == "S" * 24 + "-"
    assert traces["Cycle"] == "RRRRRRRS" * 3 + "F"
    assert twin.calls == [
        ("grasp", "right"),
        ("lift", "right"),
        ("leave", "left"),
        ("settle", "right"),
        ("remove_grasp", "left"),
        ("lift", "left"),
        ("leave", "basket"),
        ("settle", "left"),
        ("remove_grasp", "right"),
        ("lift", "right"),
        ("leave", "basket"),
        ("settle", "right"),
    ]
    assert [r.action for r in records] == [MOVE_RIGHT_TO_LEFT, REMOVE_LEFT, REMOVE_RIGHT, None]
    assert [r.reward for r in records] == [-1.0, 1.0, 5.0, None]
    assert summary.outcome == "goal"
    assert summary.garments_removed == 2
    assert summary.first_removal_action == 2
    # lockstep: every tick but the last stepped the physics exactly once
    assert twin.steps == summary.sim_steps == 24


def test_failed_grasp_goes_back_to_perceive() -> None:
    twin = FakeTwin(right=1, grasps=["fingers closed on nothing"])
    planner = ScriptedPlanner([REMOVE_RIGHT, REMOVE_RIGHT])
    summary, records, traces = _run(twin, planner, TreeConfig())
    # failed remove grasp (2 ticks) -> Cycle fails -> next tick starts at Perceive
    assert traces["Remove grasp"] == "RF" + "RSSSSSSS" + "-"
    assert traces["Cycle"] == "RF" + "RRRRRRRS" + "F"
    assert traces["Perceive"] == "SS" + "S" * 8 + "S"
    assert records[0].tree[[n.name for n in records[0].tree].index("Remove grasp")].message == (
        "fingers closed on nothing"
    )
    assert records[0].reward == -1.0 and records[0].removed == 0
    # the belief update after the failure was told which action was tried
    assert planner.updates[1][0] == REMOVE_RIGHT
    assert summary.outcome == "goal" and summary.actions == 2


def test_missing_grasp_point_fails_without_stepping() -> None:
    twin = FakeTwin(left=0, right=1)
    planner = ScriptedPlanner([REMOVE_LEFT, REMOVE_RIGHT])
    summary, records, traces = _run(twin, planner, TreeConfig())
    assert traces["Remove grasp"] == "F" + "RSSSSSSS" + "-"
    node = next(n for n in records[0].tree if n.name == "Remove grasp")
    assert node.message == "no highest grasp point in the left area"
    assert twin.calls[0] == ("remove_grasp", "right")  # nothing started for the refused grasp
    assert summary.sim_steps == 1 + 8  # the refused tick idled the physics once


def test_budget_truncates() -> None:
    twin = FakeTwin(right=3)
    planner = ScriptedPlanner([MOVE_RIGHT_TO_LEFT, MOVE_LEFT_TO_RIGHT] * 5)
    summary, records, traces = _run(twin, planner, TreeConfig(step_budget=3))
    assert traces["Cycle"] == "RRRRRRRS" * 3 + "F"
    assert summary.outcome == "truncated"
    assert summary.actions == 3 and len(records) == 4
    assert records[-1].action is None
    assert records[-1].reason == "step budget of 3 actions used up"


def test_moves_that_take_several_garments_are_counted() -> None:
    twin = FakeTwin(right=3, grasps=[2, 1, 1])
    planner = ScriptedPlanner([MOVE_RIGHT_TO_LEFT, MOVE_LEFT_TO_RIGHT, MOVE_RIGHT_TO_LEFT])
    summary, _, _ = _run(twin, planner, TreeConfig(step_budget=3))
    assert (summary.moves, summary.moves_taking_several) == (3, 1)


def test_remove_of_two_garments_fails_the_episode() -> None:
    twin = FakeTwin(right=3, grasps=[2])
    planner = ScriptedPlanner([REMOVE_RIGHT])
    summary, records, _ = _run(twin, planner, TreeConfig())
    assert summary.outcome == "failed"
    assert records[-1].removed == 2 and records[-1].reward == -100.0
    assert summary.reason == "a remove put 2 garments in the basket"


def test_remove_of_two_fails_even_when_a_later_motion_fails() -> None:
    twin = FakeTwin(right=3, grasps=[2], fail_settle=True)
    summary, records, traces = _run(twin, ScriptedPlanner([REMOVE_RIGHT]), TreeConfig())
    assert traces["Cycle"] == "RRRRRRRF"  # the settle failed; the referee still scores
    assert summary.outcome == "failed" and records[-1].removed == 2


def test_the_tree_never_reads_ground_truth() -> None:
    twin = FakeTwin(right=2)
    root = build_tree(TreeConfig())
    runner_reads: list[int] = []

    def on_tick() -> None:
        runner_reads.append(twin.truth_reads)

    run_episode(
        root,
        twin=twin,
        perception=FakePerception(),
        planner=ScriptedPlanner([MOVE_RIGHT_TO_LEFT, REMOVE_LEFT, REMOVE_RIGHT]),
        model=FAKE_MODEL,
        on_step=lambda record: None,
        on_tick=on_tick,
    )
    # reads happen between ticks (runner: once at the start, once per planning step), never in one
    assert runner_reads[0] == 1 and runner_reads[7] == 1 and runner_reads[8] == 2
    assert twin.truth_reads == 1 + 4
    for node in root.iterate():
        for board in node.blackboards:
            assert not any(key.startswith("/truth") for key in board.read | board.write)


def test_physics_fault_aborts() -> None:
    twin = FakeTwin(right=2, fault_at_step=4)
    planner = ScriptedPlanner([MOVE_RIGHT_TO_LEFT])
    summary, records, _ = _run(twin, planner, TreeConfig())
    assert summary.outcome == "aborted"
    assert "fake_watchdog" in summary.reason and "Lift" in summary.reason
    assert summary.sim_steps == 4 and len(records) == 1


def test_sim_time_timeout_fails_a_stuck_motion() -> None:
    twin = FakeTwin(right=1, motion_steps=1000)
    planner = ScriptedPlanner([REMOVE_RIGHT])
    config = TreeConfig(motion_timeout_s=0.05, step_budget=1)
    summary, records, traces = _run(twin, planner, config)
    # dt = 0.01 s: after its 5th step the grasp has run 0.05 s and is cancelled
    assert traces["Remove grasp"] == "RRRR-" + "-"
    timeout = next(n for n in records[0].tree if n.name.startswith("Remove grasp <="))
    assert timeout.status == "FAILURE"
    assert timeout.message.startswith("timed out after 0.050 s")
    assert twin.cancelled == 1
    assert summary.outcome == "truncated"


def test_tree_is_built_without_ports() -> None:
    root = build_tree(TreeConfig())
    names = [n.name for n in root.iterate()]
    assert "Dispatch" in names and "Perceive" in names and "Settle" in names
    dispatch = next(n for n in root.iterate() if n.name == "Dispatch")
    assert isinstance(dispatch, py_trees.composites.Selector) and not dispatch.memory


def test_motion_refused_without_a_step_idles_the_physics_once() -> None:
    twin = FakeTwin(right=1, grasps=["unreachable: out of reach"])
    planner = ScriptedPlanner([REMOVE_RIGHT, REMOVE_RIGHT])
    summary, records, traces = _run(twin, planner, TreeConfig())
    assert traces["Remove grasp"] == "F" + "RSSSSSSS" + "-"
    assert twin.steps == summary.sim_steps == 1 + 8  # tick 1 stepped idle, not twice, not never
    assert records[0].reward == -1.0


def test_two_physics_steps_in_one_tick_break_lockstep() -> None:
    twin = FakeTwin(right=1, steps_per_call=2)
    with pytest.raises(LockstepError, match="2 physics steps in one tick"):
        _run(twin, ScriptedPlanner([REMOVE_RIGHT]), TreeConfig())
