"""``tick_once`` (the fast path) against py_trees' own generator ``tick`` (the reference).

Two identical trees are ticked side by side, one through ``tick_once`` and
one by iterating py_trees' ``tick()``; after every tick every behaviour must
have the same status, feedback message and current child, and the
behaviours' ``initialise``/``terminate`` calls must have come in the same
order.  Random trees (hypothesis) cover the composites' corner cases; whole
episodes on the scripted fakes cover the executive's tree.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator

import py_trees
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from py_trees.common import Access, Status

from behaviors.episodes.episode import run_episode
from behaviors.executive import keys
from behaviors.executive.fast_tick import (
    FastBehaviour,
    FastDecorator,
    FastEternalGuard,
    FastSelector,
    FastSequence,
    KeyReader,
    check_fast_tickable,
)
from behaviors.executive.tree import TreeConfig, build_tree
from tests.behaviors.fakes import (
    FAKE_MODEL,
    MOVE_LEFT_TO_RIGHT,
    MOVE_RIGHT_TO_LEFT,
    REMOVE_LEFT,
    REMOVE_RIGHT,
    FakePerception,
    FakeTwin,
    GreedyPlanner,
    ScriptedPlanner,
)

STATUSES = (Status.SUCCESS, Status.FAILURE, Status.RUNNING)


class ScriptLeaf(FastBehaviour):
    """Returns ``script[k % len(script)]`` on its k-th update; logs its lifecycle calls."""

    def __init__(self, name: str, script: list[Status], events: list[str]) -> None:
        super().__init__(name=name)
        self.script = script
        self.events = events
        self.updates = 0

    def initialise(self) -> None:
        self.events.append(f"init {self.name}")

    def update(self) -> Status:
        status = self.script[self.updates % len(self.script)]
        self.updates += 1
        self.feedback_message = f"update {self.updates}"
        return status

    def terminate(self, new_status: Status) -> None:
        self.events.append(f"term {self.name} {new_status.name}")


class Invert(FastDecorator):
    """SUCCESS <-> FAILURE of the child, RUNNING as is (a decorator with its own update)."""

    def update(self) -> Status:
        flip = {Status.SUCCESS: Status.FAILURE, Status.FAILURE: Status.SUCCESS}
        return flip.get(self.decorated.status, self.decorated.status)


class ScriptGuard(FastEternalGuard):
    """An eternal guard whose condition follows a script (booleans or statuses), one per check."""

    def __init__(
        self, name: str, child: py_trees.behaviour.Behaviour, script: list[bool | Status]
    ) -> None:
        super().__init__(name=name, child=child, condition=self._check)
        self.script = script
        self.checks = 0

    def _check(self) -> bool | Status:
        result = self.script[self.checks % len(self.script)]
        self.checks += 1
        return result


# A tree description: ("leaf", script) | ("seq"|"sel", memory, [children]) | ("inv"|"guard", ...)
Spec = tuple[object, ...]


def _specs() -> st.SearchStrategy[Spec]:
    leaf = st.tuples(st.just("leaf"), st.lists(st.sampled_from(STATUSES), min_size=1, max_size=5))

    def composite(children: st.SearchStrategy[Spec]) -> st.SearchStrategy[Spec]:
        return st.one_of(
            st.tuples(
                st.sampled_from(["seq", "sel"]),
                st.booleans(),
                st.lists(children, min_size=0, max_size=4),
            ),
            st.tuples(st.just("inv"), children),
            st.tuples(
                st.just("guard"),
                st.lists(st.sampled_from([True, False, *STATUSES]), min_size=1, max_size=4),
                children,
            ),
        )

    return st.recursive(leaf, composite, max_leaves=10)


def _build(spec: Spec, events: list[str], counter: Iterator[int]) -> py_trees.behaviour.Behaviour:
    name = f"n{next(counter)}"
    kind = spec[0]
    if kind == "leaf":
        return ScriptLeaf(name, list(spec[1]), events)  # type: ignore[call-overload]
    if kind in ("seq", "sel"):
        children = [_build(c, events, counter) for c in spec[2]]  # type: ignore[attr-defined]
        cls = FastSequence if kind == "seq" else FastSelector
        return cls(name=name, memory=bool(spec[1]), children=children)
    if kind == "inv":
        return Invert(name=name, child=_build(spec[1], events, counter))  # type: ignore[arg-type]
    child = _build(spec[2], events, counter)  # type: ignore[arg-type]
    return ScriptGuard(name, child, list(spec[1]))  # type: ignore[call-overload]


def _state(root: py_trees.behaviour.Behaviour) -> list[tuple[str, str, str, str]]:
    out = []
    for node in root.iterate():
        current = getattr(node, "current_child", None)
        current_name = "" if current is None else current.name
        out.append((node.name, node.status.name, node.feedback_message, current_name))
    return out


def _stock_tick(root: py_trees.behaviour.Behaviour) -> Callable[[], None]:
    def tick() -> None:
        for _ in root.tick():  # py_trees' own generators all the way down
            pass

    return tick


@settings(max_examples=300, deadline=None)
@given(spec=_specs(), ticks=st.integers(min_value=1, max_value=12))
def test_fast_ticks_match_py_trees_on_random_trees(spec: Spec, ticks: int) -> None:
    fast_events: list[str] = []
    stock_events: list[str] = []
    fast = _build(spec, fast_events, iter(range(10**6)))
    stock = _build(spec, stock_events, iter(range(10**6)))
    for tick in range(ticks):
        fast.tick_once()
        _stock_tick(stock)()
        assert _state(fast) == _state(stock), f"after tick {tick + 1}"
        assert fast_events == stock_events, f"after tick {tick + 1}"


def _episode_trace(
    stock: bool, twin: FakeTwin, planner: ScriptedPlanner, config: TreeConfig
) -> tuple[list[list[tuple[str, str, str, str]]], str, int]:
    root = build_tree(config)
    if stock:
        root.tick_once = _stock_tick(root)  # type: ignore[method-assign]
    trace: list[list[tuple[str, str, str, str]]] = []
    summary = run_episode(
        root,
        twin=twin,
        perception=FakePerception(),
        planner=planner,
        model=FAKE_MODEL,
        on_step=lambda record: None,
        on_tick=lambda: trace.append(_state(root)),
    )
    return trace, summary.outcome, summary.sim_steps


EPISODES: dict[str, Callable[[], tuple[FakeTwin, ScriptedPlanner, TreeConfig]]] = {
    "move then removes": lambda: (
        FakeTwin(right=2),
        ScriptedPlanner([MOVE_RIGHT_TO_LEFT, REMOVE_LEFT, REMOVE_RIGHT]),
        TreeConfig(),
    ),
    "failed and refused grasps": lambda: (
        FakeTwin(right=2, grasps=["fingers closed on nothing", "unreachable point"]),
        ScriptedPlanner([REMOVE_RIGHT, REMOVE_LEFT, REMOVE_RIGHT, MOVE_RIGHT_TO_LEFT]),
        TreeConfig(),
    ),
    "timeout": lambda: (
        FakeTwin(right=1, motion_steps=1000),
        ScriptedPlanner([REMOVE_RIGHT, MOVE_LEFT_TO_RIGHT]),
        TreeConfig(motion_timeout_s=0.05, step_budget=2),
    ),
    "physics fault": lambda: (
        FakeTwin(right=2, fault_at_step=11),
        ScriptedPlanner([MOVE_RIGHT_TO_LEFT, MOVE_LEFT_TO_RIGHT]),
        TreeConfig(),
    ),
    "settle fails, budget": lambda: (
        FakeTwin(right=3, fail_settle=True),
        GreedyPlanner([]),
        TreeConfig(step_budget=5),
    ),
}


@pytest.mark.parametrize("name", sorted(EPISODES))
def test_fast_ticks_match_py_trees_on_whole_fake_episodes(name: str) -> None:
    fast = _episode_trace(False, *EPISODES[name]())
    stock = _episode_trace(True, *EPISODES[name]())
    assert len(fast[0]) == len(stock[0]) > 0
    for tick, (a, b) in enumerate(zip(fast[0], stock[0], strict=True)):
        assert a == b, f"{name}: first difference after tick {tick + 1}"
    assert fast[1:] == stock[1:]


def test_the_executive_tree_is_fast_tickable_and_a_stock_child_is_named() -> None:
    check_fast_tickable(build_tree(TreeConfig()))
    mixed = FastSequence(
        name="root", memory=True, children=[py_trees.behaviours.Success(name="stock leaf")]
    )
    with pytest.raises(TypeError, match="'stock leaf' \\(Success\\) has no tick_fast"):
        check_fast_tickable(mixed)


def test_key_reader_checks_access_once_and_records_reads_in_the_activity_stream() -> None:
    writer = py_trees.blackboard.Client(name="writer")
    writer.register_key(key=keys.ACTION, access=Access.WRITE)
    writer.set(keys.ACTION, 3)
    reader = py_trees.blackboard.Client(name="reader")
    with pytest.raises(AttributeError, match="'reader' does not have read access"):
        KeyReader(reader, keys.ACTION)
    reader.register_key(key=keys.ACTION, access=Access.READ)
    read = KeyReader(reader, keys.ACTION)
    assert read() == 3
    writer.set(keys.ACTION, 1)
    assert read() == 1
    py_trees.blackboard.Blackboard.enable_activity_stream()
    try:
        assert read() == 1
        stream = py_trees.blackboard.Blackboard.activity_stream
        assert stream is not None
        assert [(i.client_name, i.key) for i in stream.data][-1] == ("reader", keys.ACTION)
    finally:
        py_trees.blackboard.Blackboard.disable_activity_stream()
