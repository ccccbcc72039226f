"""py_trees behaviours that can also be ticked without generators (the per-physics-step path).

The tree is ticked once per physics step, thousands of times per episode.
py_trees 2.6's ``tick()`` is a generator per node that yields every ticked
descendant up through every ancestor, formats a debug f-string per node and
checks ``new_status in list(Status)`` on every tick; on this machine that
costs 3-4x the work of the behaviours themselves.  The classes here are
ordinary py_trees behaviours (``tick()``, ``stop()``, ``iterate()``, the
displays and the blackboard are py_trees' own) with one addition:
``tick_fast()`` does what py_trees' ``tick()`` does for that class, directly,
and returns the new status; ``tick_once()`` uses it.

The generator ``tick()`` is left untouched as the reference:
``tests/behaviors/test_fast_tick.py`` checks, on random trees and on whole
fake episodes, that ticking with ``tick_once()`` and iterating py_trees'
``tick()`` leave every behaviour with the same status and feedback after
every tick.  The semantics mirrored are py-trees 2.6.0's (pinned).  Every
node of a tree ticked this way must be one of these classes (or have its
own ``tick_fast``): :func:`check_fast_tickable` says which one is not.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import py_trees
from py_trees.common import Status

_RUNNING, _SUCCESS, _FAILURE, _INVALID = (
    Status.RUNNING,
    Status.SUCCESS,
    Status.FAILURE,
    Status.INVALID,
)


def check_fast_tickable(root: py_trees.behaviour.Behaviour) -> None:
    """Raise ``TypeError`` naming the first behaviour under ``root`` without ``tick_fast``.

    A fast composite ticks its children with ``tick_fast`` directly (the
    ``type: ignore[attr-defined]`` below: py_trees types children as plain
    behaviours; a typed helper or a fallback to py_trees' generator would cost
    a call per node per tick): every node of a fast-ticked tree must have it.
    """
    for node in root.iterate():
        if not callable(getattr(node, "tick_fast", None)):
            raise TypeError(
                f"behaviour {node.name!r} ({type(node).__name__}) has no tick_fast:"
                " build the tree from behaviors.executive.fast_tick classes"
            )


class KeyReader:
    """A blackboard read whose access is checked once, not on every tick.

    ``Client.get`` re-checks the client's access, namespace and remappings on
    every call (≈20 µs right after a physics step has flushed the caches).
    The check is done here at construction; each call then reads the storage.
    While py_trees' activity stream is enabled the read goes through
    ``Client.get`` so that it is recorded like any other.

    Args:
        client: a blackboard client with READ or WRITE access to ``key``.
        key: the absolute key name.

    Raises:
        AttributeError: if ``client`` may not read ``key``.
    """

    def __init__(self, client: py_trees.blackboard.Client, key: str) -> None:
        if key not in client.read and key not in client.write and key not in client.exclusive:
            raise AttributeError(f"client '{client.name}' does not have read access to '{key}'")
        self._client = client
        self._key = key
        self._stored = client.remappings[key]

    def __call__(self) -> Any:
        """The key's current value (KeyError if it was never set)."""
        if py_trees.blackboard.Blackboard.activity_stream is not None:
            return self._client.get(self._key)
        return py_trees.blackboard.Blackboard.storage[self._stored]


def _checked(new_status: object) -> Status:
    # py_trees: a behaviour returning something that is not a Status becomes INVALID
    return new_status if isinstance(new_status, Status) else _INVALID


class _TickOnceFast:
    """``tick_once`` through ``tick_fast`` (put first in the bases, before the py_trees class)."""

    tick_fast: Callable[[], Status]  # every fast class below defines it

    def tick_once(self) -> None:
        """Tick this behaviour (and its subtree) once."""
        self.tick_fast()


class FastBehaviour(_TickOnceFast, py_trees.behaviour.Behaviour):
    """A leaf: ``initialise`` when not running, ``update``, ``stop`` when done."""

    def tick_fast(self) -> Status:
        """py_trees' ``Behaviour.tick`` without the generator."""
        if self.status is not _RUNNING:
            self.initialise()
        new_status = _checked(self.update())
        if new_status is not _RUNNING:
            self.stop(new_status)
        self.status = new_status
        return new_status


class FastSequence(_TickOnceFast, py_trees.composites.Sequence):
    """py_trees' ``Sequence`` (with or without memory), fast-tickable."""

    def tick_fast(self) -> Status:
        """py_trees' ``Sequence.tick`` without the generators."""
        children = self.children
        index = 0
        if self.status is not _RUNNING:
            self.current_child = children[0] if children else None
            for child in children:
                if child.status is not _INVALID:
                    child.stop(_INVALID)
            self.initialise()
        elif self.memory and self.current_child is not None:
            index = children.index(self.current_child)
        else:
            self.current_child = children[0] if children else None
        if not children:
            self.current_child = None
            self.stop(_SUCCESS)
            return _SUCCESS
        last = len(children) - 1
        while True:
            status = children[index].tick_fast()  # type: ignore[attr-defined]
            if status is not _SUCCESS:
                if not self.memory:
                    for later in children[index + 1 :]:
                        if later.status is not _INVALID:
                            later.stop(_INVALID)
                if status is not _RUNNING:
                    self.stop(status)
                else:
                    self.status = status
                return status
            if index == last:
                break
            index += 1
            self.current_child = children[index]
        self.stop(_SUCCESS)
        return _SUCCESS


class FastSelector(_TickOnceFast, py_trees.composites.Selector):
    """py_trees' ``Selector`` (with or without memory), fast-tickable."""

    def tick_fast(self) -> Status:
        """py_trees' ``Selector.tick`` without the generators."""
        children = self.children
        if self.status is not _RUNNING:
            self.current_child = children[0] if children else None
            self.initialise()
        if not children:
            self.current_child = None
            self.stop(_FAILURE)
            return _FAILURE
        index = 0
        if self.memory:
            assert self.current_child is not None
            index = children.index(self.current_child)
            for earlier in children[:index]:
                if earlier.status is not _INVALID:
                    earlier.stop(_INVALID)
        previous = self.current_child
        for child in children[index:]:
            status = child.tick_fast()  # type: ignore[attr-defined]
            if status is _RUNNING or status is _SUCCESS:
                self.current_child = child
                if previous is None or previous != child:
                    # interrupted: invalidate everything of lower priority
                    passed = False
                    for other in children:
                        if passed and other.status is not _INVALID:
                            other.stop(_INVALID)
                        if other == child:
                            passed = True
                if status is _SUCCESS:
                    self.stop(status)
                else:
                    self.status = status
                return status
        self.stop(_FAILURE)
        self.current_child = children[-1]
        return _FAILURE


class FastDecorator(_TickOnceFast, py_trees.decorators.Decorator):
    """py_trees' ``Decorator``: tick the child, then ``update`` decides, fast-tickable."""

    def tick_fast(self) -> Status:
        """py_trees' ``Decorator.tick`` without the generators."""
        if self.status is not _RUNNING:
            self.initialise()
        self.decorated.tick_fast()  # type: ignore[attr-defined]
        new_status = _checked(self.update())
        if new_status is not _RUNNING:
            self.stop(new_status)
        self.status = new_status
        return new_status


class FastEternalGuard(_TickOnceFast, py_trees.decorators.EternalGuard):
    """py_trees' ``EternalGuard``: check the condition on every tick, fast-tickable.

    The condition is evaluated before the child is ticked; when it fails the
    guard (and so its running child) stops with FAILURE.
    """

    def tick_fast(self) -> Status:
        """py_trees' ``EternalGuard.tick`` without the generators."""
        result = self.condition()
        if isinstance(result, Status):
            result = result is not _FAILURE
        elif not isinstance(result, bool):
            raise RuntimeError(
                f"conditional check must return 'bool' or 'common.Status' [{type(result)}]"
            )
        if not result:
            self.stop(_FAILURE)
            return _FAILURE
        if self.status is not _RUNNING:
            self.initialise()
        self.decorated.tick_fast()  # type: ignore[attr-defined]
        new_status = _checked(self.update())
        if new_status is not _RUNNING:
            self.stop(new_status)
        self.status = new_status
        return new_status
