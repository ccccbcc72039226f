"""The executive's view of the clothes model: actions, state and observation indices.

States and observations are ``(n_left, n_right)`` with each count bucketed
into ``0, 1, 2, 3, >3`` (bucket 4 = ">3"); index = ``5 * left + right``
unless the model says otherwise (adapters build :class:`TaskModel` from the
planning package's model and check its state names).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np

from behaviors.executive.ports import Area, FloatArray, PointKind

#: Count buckets per area: 0, 1, 2, 3 and ">3".
BUCKETS = 5
BUCKET_NAMES = ("0", "1", "2", "3", ">3")


def bucket(count: int) -> int:
    """A garment count → its bucket (0..4; 4 means more than three)."""
    if count < 0:
        raise ValueError(f"a garment count cannot be negative, got {count}")
    return min(count, BUCKETS - 1)


@dataclass(frozen=True)
class TaskAction:
    """One POMDP action as the executive executes it.

    Attributes:
        name: the model's action name.
        kind: ``move`` (grasp → lift → leave on the other area) or
            ``remove`` (specialised grasp → lift → leave in the basket).
        source: the area grasped from.
        grasp_point: which perception point to grasp at (``highest`` or
            ``wrinkle``); removes grasp at the highest point.
        depth: ``deep`` or ``shallow``.
        hand: hand configuration name.
    """

    name: str
    kind: Literal["move", "remove"]
    source: Area
    grasp_point: PointKind
    depth: str
    hand: str

    @property
    def target(self) -> Literal["left", "right", "basket"]:
        """Where the garments are left: the other area, or the basket."""
        if self.kind == "remove":
            return "basket"
        return "right" if self.source == "left" else "left"


@dataclass(frozen=True)
class TaskModel:
    """Actions plus the index conventions of a 25-state clothes POMDP.

    Attributes:
        actions: one per POMDP action index.
        n_states: S (25).
    """

    actions: tuple[TaskAction, ...]
    n_states: int = BUCKETS * BUCKETS

    @staticmethod
    def state_index(left_bucket: int, right_bucket: int) -> int:
        """``(left, right)`` buckets → state (and observation) index."""
        return BUCKETS * left_bucket + right_bucket

    @staticmethod
    def state_buckets(index: int) -> tuple[int, int]:
        """State (or observation) index → ``(left, right)`` buckets."""
        return divmod(index, BUCKETS)

    def observation_index(self, seen_left: int, seen_right: int) -> int:
        """Garments seen per area → observation index."""
        return self.state_index(bucket(seen_left), bucket(seen_right))

    @property
    def empty_state(self) -> int:
        """Index of ``(0, 0)``, the empty table."""
        return self.state_index(0, 0)

    def grid(self, belief: FloatArray) -> FloatArray:
        """``(S,)`` belief → ``(5, 5)`` grid, rows = left count, columns = right count."""
        return np.asarray(belief, dtype=np.float64).reshape(BUCKETS, BUCKETS)


def state_label(index: int) -> str:
    """``"(L,R)"`` with bucket names, e.g. ``"(1,>3)"``."""
    left, right = TaskModel.state_buckets(index)
    return f"({BUCKET_NAMES[left]},{BUCKET_NAMES[right]})"
