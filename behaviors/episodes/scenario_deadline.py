"""The scenario's ``deadline``: the POMDP planner counts the actions it has left.

::

    planner: pomdp
    deadline:                       # optional; only with pomdp
      actions_left: 8               # in the last 8 actions of step_budget ...
      rollouts: 500                 # ... compare every action on 500 rollouts of the model

In the episode's last ``actions_left`` actions the planner takes the action
most likely, by rollouts on the model, to separate every garment before
``step_budget`` runs out (behaviors/executive/planners.py, ``DeadlinePlanner``;
planning/deadline.py).  Absent, the planner is the policy alone.  A bad value
raises :class:`ExecutiveInputError` "FILE: deadline.FIELD: expected ..., found ...".
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from behaviors.errors import ExecutiveInputError

FIELD = "deadline"
KEYS = ("actions_left", "rollouts")


@dataclass(frozen=True)
class Deadline:
    """From how many actions left the planner decides on rollouts, and how many per action."""

    actions_left: int
    rollouts: int

    def to_dict(self) -> dict[str, int]:
        """As written in a scenario file and a log header."""
        return {"actions_left": self.actions_left, "rollouts": self.rollouts}


def _fail(source: str, key: str, expected: str, found: Any) -> ExecutiveInputError:
    where = f"{FIELD}.{key}" if key else FIELD
    return ExecutiveInputError(f"{source}: {where}: expected {expected}, found {found!r}")


def deadline(
    data: Mapping[str, Any], planner: str, step_budget: int, source: str
) -> Deadline | None:
    """The checked ``deadline`` field, or None when absent."""
    value = data.get(FIELD)
    if value is None:
        return None
    if planner != "pomdp":
        raise _fail(source, "", f"no {FIELD} for planner {planner} (only pomdp)", value)
    if not isinstance(value, Mapping) or set(value) != set(KEYS):
        raise _fail(source, "", f"a mapping of {' and '.join(KEYS)}", value)
    limits = {"actions_left": step_budget, "rollouts": 100_000}
    checked: dict[str, int] = {}
    for key in KEYS:
        number = value[key]
        high = limits[key]
        if isinstance(number, bool) or not isinstance(number, int) or not 1 <= number <= high:
            raise _fail(source, key, f"an integer in [1, {high}]", number)
        checked[key] = number
    return Deadline(**checked)
