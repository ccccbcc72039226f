"""Model checks: is a :class:`~planning.model.POMDP` fit to hand to a solver?

:func:`check_model` verifies, and raises
:class:`~planning.errors.PlanningInputError` naming the source, the array and
the offending cell otherwise:

- names: non-empty, distinct, and the array shapes match them (the record
  itself checks shapes);
- every probability is finite and in [0, 1], and every distribution
  (``transition[a, s, :]``, ``observation[a, s2, :]``, ``initial_belief``) sums
  to 1 within :data:`SUM_TOLERANCE` (absolute);
- rewards are finite; the discount is in (0, 1);
- each state marked ``terminal`` is absorbing (``transition[a, s, s] = 1``
  within the tolerance) with reward exactly 0 under every action.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from planning.errors import PlanningInputError
from planning.model import POMDP

#: Absolute tolerance on the sum of each distribution.  Loose enough for files
#: that write probabilities with 6 decimals (``0.333333`` three times).
SUM_TOLERANCE = 1e-5


def _distribution_errors(
    array: NDArray[np.float64], label: str, axes: tuple[tuple[str, ...], ...]
) -> str | None:
    """First problem of an array whose last axis is a distribution, or None."""
    bad = ~np.isfinite(array) | (array < 0.0) | (array > 1.0 + SUM_TOLERANCE)
    if bad.any():
        index = tuple(int(i) for i in np.argwhere(bad)[0])
        where = ", ".join(names[i] for names, i in zip(axes, index, strict=True))
        return f"{label}[{where}]: expected a probability in [0, 1], found {array[index]!r}"
    sums = np.atleast_1d(array.sum(axis=-1))
    off = np.abs(sums - 1.0) > SUM_TOLERANCE
    if off.any():
        index = tuple(int(i) for i in np.argwhere(off)[0])
        cell = ""
        if array.ndim > 1:
            cell = "[" + ", ".join(n[i] for n, i in zip(axes[:-1], index, strict=True)) + ", :]"
        total = float(sums[index])
        return (
            f"{label}{cell}: expected probabilities summing to 1 (±{SUM_TOLERANCE:g}), "
            f"sum is {total!r}"
        )
    return None


def check_model(model: POMDP, source: str = "<model>") -> None:
    """Raise :class:`PlanningInputError` if ``model`` is not a valid POMDP.

    Args:
        model: the model to check.
        source: names the model in the message (a file path, usually).
    """
    for kind, names in (
        ("states", model.states),
        ("actions", model.actions),
        ("observations", model.observations),
    ):
        if not names:
            raise PlanningInputError(f"{source}: {kind}: expected at least one, found none")
        if len(set(names)) != len(names):
            dup = next(n for n in names if names.count(n) > 1)
            raise PlanningInputError(f"{source}: {kind}: expected distinct names, {dup!r} repeats")
    if not (isinstance(model.discount, float | int) and 0.0 < model.discount < 1.0):
        raise PlanningInputError(
            f"{source}: discount: expected a number in (0, 1), found {model.discount!r}"
        )
    checks = (
        (model.transition, "transition", (model.actions, model.states, model.states)),
        (model.observation, "observation", (model.actions, model.states, model.observations)),
        (model.initial_belief, "initial_belief", (model.states,)),
    )
    for array, label, axes in checks:
        problem = _distribution_errors(np.asarray(array), label, axes)
        if problem is not None:
            raise PlanningInputError(f"{source}: {problem}")
    finite = np.isfinite(model.reward)
    if not finite.all():
        a, s = (int(i) for i in np.argwhere(~finite)[0])
        raise PlanningInputError(
            f"{source}: reward[{model.actions[a]}, {model.states[s]}]: expected a finite "
            f"number, found {model.reward[a, s]!r}"
        )
    for s in (int(i) for i in np.flatnonzero(model.terminal)):
        for a, name in enumerate(model.actions):
            stay = float(model.transition[a, s, s])
            if not math.isclose(stay, 1.0, abs_tol=SUM_TOLERANCE) or model.reward[a, s] != 0.0:
                raise PlanningInputError(
                    f"{source}: terminal[{model.states[s]}]: expected an absorbing state with "
                    f"zero reward, but under {name!r} it stays with probability {stay!r} "
                    f"and rewards {float(model.reward[a, s])!r}"
                )


def terminal_states(model: POMDP) -> NDArray[np.bool_]:
    """``(S,)`` bool: states absorbing (``T[a, s, s] == 1``) with zero reward under every action."""
    stay = np.diagonal(model.transition, axis1=1, axis2=2)  # (A, S)
    return np.asarray(np.all((stay == 1.0) & (model.reward == 0.0), axis=0))
