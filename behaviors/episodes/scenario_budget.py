"""The scenario's ``planning_budget``: how much ``planner: pomcp`` / ``pouct`` search per decision.

::

    planner: pomcp                  # or pouct (pomdp-py's online tree searches)
    planning_budget:                # optional; only with pomcp or pouct
      simulations: 1000             # per decision (reproducible), or seconds: 0.5 (not)
      max_depth: 20                 # optional: steps a simulation looks ahead
      exploration: 105.0            # optional: UCB1's constant (default: the reward range)
      particles: 1000               # optional: POMCP's particles
      rollout: mdp                  # optional: mdp | uniform (planning/online/settings.py)

Absent, an online planner gets :class:`planning.online.settings.SearchSettings`'
defaults.  A bad value raises :class:`ExecutiveInputError`
"FILE: planning_budget.FIELD: expected ..., found ...".
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from behaviors.errors import ExecutiveInputError
from planning.online.settings import ALGORITHMS, ROLLOUTS, SearchSettings

FIELD = "planning_budget"
KEYS = ("simulations", "seconds", "max_depth", "exploration", "particles", "rollout")


def _fail(source: str, key: str, expected: str, found: Any) -> ExecutiveInputError:
    where = f"{FIELD}.{key}" if key else FIELD
    return ExecutiveInputError(f"{source}: {where}: expected {expected}, found {found!r}")


def _integer(source: str, data: Mapping[str, Any], key: str, high: int) -> int:
    value = data[key]
    if isinstance(value, bool) or not isinstance(value, int) or not 1 <= value <= high:
        raise _fail(source, key, f"an integer in [1, {high}]", value)
    return value


def _number(source: str, data: Mapping[str, Any], key: str, low: float, high: float) -> float:
    value = data[key]
    if isinstance(value, bool) or not isinstance(value, int | float) or not low < value <= high:
        raise _fail(source, key, f"a number in ({low:g}, {high:g}]", value)
    return float(value)


def planning_budget(data: Mapping[str, Any], planner: str, source: str) -> SearchSettings | None:
    """The checked budget of an online planner (its defaults when absent); None for the others."""
    value = data.get(FIELD)
    if planner not in ALGORITHMS:
        if value is not None:
            raise _fail(source, "", f"no {FIELD} for planner {planner} (only pomcp, pouct)", value)
        return None
    if value is None:
        return SearchSettings()
    if not isinstance(value, Mapping) or set(value) - set(KEYS):
        raise _fail(source, "", f"a mapping of {', '.join(KEYS)}", value)
    if ("simulations" in value) == ("seconds" in value):
        raise _fail(source, "", "exactly one of simulations and seconds", dict(value))
    fields: dict[str, Any] = {"simulations": 0}
    if "simulations" in value:
        fields["simulations"] = _integer(source, value, "simulations", 10_000_000)
    else:
        fields["seconds"] = _number(source, value, "seconds", 0.0, 3600.0)
    if "max_depth" in value:
        fields["max_depth"] = _integer(source, value, "max_depth", 1000)
    if "exploration" in value:
        fields["exploration"] = _number(source, value, "exploration", 0.0, 1e9)
    if "particles" in value:
        fields["particles"] = _integer(source, value, "particles", 1_000_000)
    if "rollout" in value:
        if value["rollout"] not in ROLLOUTS:
            raise _fail(source, "rollout", " or ".join(ROLLOUTS), value["rollout"])
        fields["rollout"] = value["rollout"]
    return SearchSettings(**fields)
