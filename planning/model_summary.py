"""What ``clothsep model check`` prints about a model: sizes, digest, a few entries of each table.

The text shows the start belief and each table (transition, observation,
reward) by its non-zero entries, in index order, one per line: the first
:data:`FEW` of each and how many more there are, or, with ``every``
(``--all``), all of them.  A 870-state ``.pomdp`` file's summary stays a
screen long.  The JSON (:func:`summary`) carries the sizes and the whole start
belief, as it always has.
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

import numpy as np

from planning.model import POMDP

#: Non-zero entries of the start belief and of each table shown without ``every``.
FEW = 5
#: Each table's label, what an entry is, and its array's name on :class:`POMDP`.
TABLES = (
    ("transition", "P(s' | s, a)", "transition"),
    ("observation", "P(o | s', a)", "observation"),
    ("reward", "R(s, a)", "reward"),
)


def summary(model: POMDP, source: str) -> dict[str, Any]:
    """What ``model check --json`` reports: sizes, discount, start belief (non-zero
    entries, state name → probability), terminal states and the digest."""
    start = {
        model.states[s]: float(model.initial_belief[s])
        for s in np.flatnonzero(model.initial_belief)
    }
    return {
        "file": source,
        "states": model.n_states,
        "actions": model.n_actions,
        "observations": model.n_observations,
        "discount": float(model.discount),
        "terminal_states": [model.states[s] for s in np.flatnonzero(model.terminal)],
        "start_belief": start,
        "digest": model.digest(),
    }


def _entries(model: POMDP, table: str, limit: int | None) -> Iterator[str]:
    """The first ``limit`` (None: all) non-zero entries of one table, as text:
    ``state p``, ``action: state -> next state p``, ``action: next state sees
    observation p``, ``action: state reward``."""
    array = getattr(model, table)
    for flat in np.flatnonzero(array)[:limit]:
        index = np.unravel_index(flat, array.shape)
        value = f"{float(array[index]):.4g}"
        if table == "initial_belief":
            yield f"{model.states[index[0]]} {value}"
        elif table == "reward":
            yield f"{model.actions[index[0]]}: {model.states[index[1]]} {value}"
        elif table == "transition":
            a, s, t = (int(i) for i in index)
            yield f"{model.actions[a]}: {model.states[s]} -> {model.states[t]} {value}"
        else:
            a, s, o = (int(i) for i in index)
            yield f"{model.actions[a]}: {model.states[s]} sees {model.observations[o]} {value}"


def _section(model: POMDP, label: str, what: str, table: str, every: bool) -> list[str]:
    """A table's line (its non-zero entries of its size, what an entry is), then its first
    :data:`FEW` non-zero entries (``every``: all), one per line, and how many are left out."""
    array = getattr(model, table)
    nonzero = int(np.count_nonzero(array))
    size = " × ".join(str(n) for n in array.shape)
    lines = [f"  {label:<13} {nonzero} of {size} non-zero, {what}"]
    lines += [f"    {entry}" for entry in _entries(model, table, None if every else FEW)]
    if not every and nonzero > FEW:
        lines.append(f"    … {nonzero - FEW} more")
    return lines


def render_text(model: POMDP, every: bool = False) -> list[str]:
    """The start belief's and each table's lines of the summary (``every``: all entries)."""
    lines = _section(model, "start belief", "P(s)", "initial_belief", every)
    for label, what, table in TABLES:
        lines += _section(model, label, what, table, every)
    return lines


def more_hidden(model: POMDP) -> bool:
    """Does the short summary leave entries out (so ``--all`` would show more)?"""
    tables = ("initial_belief", *(table for _, _, table in TABLES))
    return any(np.count_nonzero(getattr(model, t)) > FEW for t in tables)
