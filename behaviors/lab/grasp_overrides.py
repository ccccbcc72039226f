"""A command line's ``--grasps FIELD=VALUE,...``: the world's grasp settings overridden.

The fields are :class:`twin.grasp_physics.GraspPhysics`'s (a scenario's ``grasps:``
mapping takes the same); values are numbers, or ``true`` / ``false``.
"""

from __future__ import annotations

from behaviors.errors import ExecutiveInputError
from twin.grasp_physics import grasp_physics_from_mapping

#: One override's value: a number (metres, m², m/s² or a coefficient) or a switch.
Value = float | bool


def parse_grasp_overrides(text: str | None, source: str) -> dict[str, Value]:
    """``"shallow_below_m=0.02,remove_below_m=0.015"`` → ``{field: value}``, checked
    against the grasp settings' names and ranges (``source`` names the option in
    the error).

    Raises:
        ExecutiveInputError: a value that is not a number or a switch.
        TwinInputError: an unknown field or a value out of its range.
    """
    values: dict[str, Value] = {}
    for item in (text or "").split(","):
        if not item.strip():
            continue
        key, _, value = item.partition("=")
        word = value.strip().lower()
        if word in ("true", "false"):
            values[key.strip()] = word == "true"
            continue
        try:
            values[key.strip()] = float(value)
        except ValueError:
            raise ExecutiveInputError(
                f"{source}: {key.strip()}: expected a number, found {value!r}"
            ) from None
    grasp_physics_from_mapping(dict(values), source)
    return values
