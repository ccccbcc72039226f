"""The clothes-separation actions: what each one does, as data.

A *move* grasps garments in its ``source`` area at a grasp point (the highest
point above the table, or the most wrinkled point), with a depth modifier and
a hand configuration, lifts, and leaves what it carries on the *other* area.
A *remove* grasps in its ``source`` area with the specialised single-garment
grasp — at the **highest** point, **shallow**, hand configuration ``pinch``
(the grasp most likely to lift exactly the top garment) — and leaves what it
carries in the basket.

The paper's action set (section III-B, Fig. 3) is the default,
:data:`PAPER_ACTIONS`, in the paper's numbering: the action numbers it
discusses (0–19 moves, Table I's action 9 = ``{wrinkle}{lifted{finger 3}}``,
the dominated actions 4, 5, 8, 9, 13, 14, 15, 18, 19 of section V-A) fit only
this order:

- 0–9 grasp on the right (``R->L``: the task starts with every garment on the
  right, and the paper calls ``{height}{lifted{finger 1}}`` = action 3 useful
  "on that side"), 10–19 the same on the left (``L->R``);
- within a direction, 0–4 ``highest`` (the paper's "height"), 5–9 ``wrinkle``;
- within a point, the 5 grasp modifiers: ``deep/config-1``,
  ``deep/config-2``, ``deep/config-4``, ``shallow/config-1``,
  ``shallow/config-3`` — the paper's "low" (deep) and "lifted" (shallow)
  point modifiers with finger configurations 1, 2, 4 and 1, 3 (our reading
  of its garbled action-set formula, the only one consistent with the action
  numbers above);
- 20 ``remove L``, 21 ``remove R`` (the paper does not number these).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

Kind = Literal["move", "remove"]
Area = Literal["left", "right"]
Point = Literal["highest", "wrinkle"]
Depth = Literal["deep", "shallow"]

AREAS: tuple[Area, Area] = ("left", "right")
KINDS: tuple[Kind, Kind] = ("move", "remove")
POINTS: tuple[Point, Point] = ("highest", "wrinkle")
DEPTHS: tuple[Depth, Depth] = ("deep", "shallow")

#: The specialised grasp of every remove action (see the module docstring).
REMOVE_POINT: Point = "highest"
REMOVE_DEPTH: Depth = "shallow"
REMOVE_HAND = "pinch"

_ARROW = {"right": "R->L", "left": "L->R"}
_LETTER = {"left": "L", "right": "R"}


@dataclass(frozen=True)
class ActionSpec:
    """One action of the clothes model.

    Attributes:
        name: readable and unique, e.g. ``move R->L wrinkle shallow/config-3``
            or ``remove L``.
        kind: ``"move"`` (to the other area) or ``"remove"`` (to the basket).
        source: the area grasped from, ``"left"`` or ``"right"``.
        grasp_point: ``"highest"`` or ``"wrinkle"`` (removes: ``"highest"``).
        depth: ``"deep"`` (the paper's "low": more garments) or ``"shallow"``
            (the paper's "lifted": fails more often).
        hand: hand configuration name (``config-1`` … ``config-4`` after the
            paper's Fig. 3; removes use ``pinch``).
    """

    name: str
    kind: Kind
    source: Area
    grasp_point: Point
    depth: Depth
    hand: str

    @property
    def destination(self) -> str:
        """Where what is grasped is left: the other area, or ``"basket"``."""
        if self.kind == "remove":
            return "basket"
        return "left" if self.source == "right" else "right"


def default_name(kind: str, source: str, grasp_point: str, depth: str, hand: str) -> str:
    """The readable name of an action: ``move R->L wrinkle shallow/config-3``, ``remove L``."""
    if kind == "remove":
        return f"remove {_LETTER[source]}"
    return f"move {_ARROW[source]} {grasp_point} {depth}/{hand}"


def move(source: Area, grasp_point: Point, depth: Depth, hand: str) -> ActionSpec:
    """A move action with its default name."""
    return ActionSpec(
        default_name("move", source, grasp_point, depth, hand),
        "move",
        source,
        grasp_point,
        depth,
        hand,
    )


def remove(source: Area) -> ActionSpec:
    """A remove action (the specialised grasp) with its default name."""
    return ActionSpec(
        default_name("remove", source, REMOVE_POINT, REMOVE_DEPTH, REMOVE_HAND),
        "remove",
        source,
        REMOVE_POINT,
        REMOVE_DEPTH,
        REMOVE_HAND,
    )


#: The paper's 5 grasp modifiers (depth, hand configuration), in its order.
PAPER_MODIFIERS: tuple[tuple[Depth, str], ...] = (
    ("deep", "config-1"),
    ("deep", "config-2"),
    ("deep", "config-4"),
    ("shallow", "config-1"),
    ("shallow", "config-3"),
)

_PAPER_SOURCES: tuple[Area, Area] = ("right", "left")

#: The paper's 22 actions in its numbering (see the module docstring).
PAPER_ACTIONS: tuple[ActionSpec, ...] = (
    *(
        move(source, point, depth, hand)
        for source in _PAPER_SOURCES
        for point in POINTS
        for depth, hand in PAPER_MODIFIERS
    ),
    remove("left"),
    remove("right"),
)
