"""The executive's behaviour tree (built without any simulator; ``clothsep tree`` prints it).

::

    [-] Cycle (sequence, memory)                     one planning step per pass
        --> Perceive                                 frame -> seen per area, grasp points
        --> Update belief                            b <- update(b, a, o)
        --> Table not empty?                         goal guard
        --> Within budget?                           truncation guard
        --> Plan                                     writes /plan/action
        [o] Dispatch (selector, no memory)           re-decided on every tick
            -^- Move branch (eternal guard: is the action a move?)
                [-] Move (sequence, memory)
                    Grasp -> Lift -> Leave on other area -> Settle (each with a sim-time timeout)
            -^- Remove branch (eternal guard: is the action a remove?)
                [-] Remove (sequence, memory)
                    Remove grasp -> Lift -> Leave in basket -> Settle

Every node is fast-tickable (:mod:`behaviors.executive.fast_tick`): the runner's
``tick_once`` does what py_trees' generator ``tick`` does, without the
generators.  The runner ticks the root until ``/episode/outcome`` is set; a pass that
fails (a motion failed) simply starts again at Perceive on the next tick.
The runner, not the tree, scores each pass from ground truth (a remove that
put two or more garments in the basket ends the episode *failed*).
"""

from __future__ import annotations

from dataclasses import dataclass

import py_trees

from behaviors.executive import leaves
from behaviors.executive.fast_tick import FastSelector, FastSequence
from behaviors.executive.motions import MotionLeaf
from behaviors.executive.ports import MotionKind
from behaviors.executive.timeout import SimTimeout


@dataclass(frozen=True)
class TreeConfig:
    """What the tree needs to know about an episode.

    Attributes:
        goal_threshold: P(table empty) at or above which the episode ends as *goal*.
        step_budget: number of actions after which the episode is *truncated*.
        motion_timeout_s: simulated seconds after which a running motion fails.
    """

    goal_threshold: float = 0.95
    step_budget: int = 40
    motion_timeout_s: float = 20.0


def _motion(name: str, kind: MotionKind, config: TreeConfig) -> py_trees.behaviour.Behaviour:
    return SimTimeout(
        name=f"{name} <= {config.motion_timeout_s:g} s",
        child=MotionLeaf(name=name, kind=kind),
        timeout_s=config.motion_timeout_s,
    )


def _branch(
    kind: str, label: str, steps: list[py_trees.behaviour.Behaviour]
) -> py_trees.behaviour.Behaviour:
    motions = FastSequence(name=label, memory=True, children=steps)
    return leaves.KindGuard(name=f"{label} branch", child=motions, kind=kind)


def build_tree(config: TreeConfig) -> py_trees.behaviour.Behaviour:
    """The whole executive; no port is touched until ``setup``."""
    move = _branch(
        "move",
        "Move",
        [
            _motion("Grasp", "grasp", config),
            _motion("Lift", "lift", config),
            _motion("Leave on other area", "leave", config),
            _motion("Settle", "settle", config),
        ],
    )
    remove = _branch(
        "remove",
        "Remove",
        [
            _motion("Remove grasp", "remove_grasp", config),
            _motion("Lift", "lift", config),
            _motion("Leave in basket", "leave", config),
            _motion("Settle", "settle", config),
        ],
    )
    dispatch = FastSelector(name="Dispatch", memory=False, children=[move, remove])
    return FastSequence(
        name="Cycle",
        memory=True,
        children=[
            leaves.Perceive(name="Perceive"),
            leaves.UpdateBelief(name="Update belief"),
            leaves.GoalGuard(name="Table not empty?", threshold=config.goal_threshold),
            leaves.BudgetGuard(name="Within budget?", budget=config.step_budget),
            leaves.Plan(name="Plan"),
            dispatch,
        ],
    )
