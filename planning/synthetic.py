"""A synthetic statistics file for any count cap K (solver benchmarks and tests).

Not a measurement and not the paper: tables made by rules, so that the
clothes model can be built at any size ``(K + 2)²`` states with the paper's
22 actions.  Rows are garments present ``n`` (bucket ``>K`` counted as
``K + 1``), as in every statistics file:

- grasp ``P(k taken | n)``: ``P(0) = fail`` (shallow 0.25, deep 0.08,
  remove 0.05); the rest, ``1 - fail``, over ``k = 1..n`` in proportion to
  ``extra^(k - 1)``, where ``extra`` is how likely one more garment comes
  along (deep 0.25 / 0.35 / 0.45 for config-1 / -2 / -4, shallow 0.10 /
  0.15 for config-1 / -3, +0.05 at the most wrinkled point, remove 0.08);
- observe ``P(j seen | n)``, both areas: 0 garments are always seen as 0;
  otherwise ``n`` with 0.7, one fewer with 0.2 (a hidden garment), one more
  with 0.1 (a garment seen as two), the mass of a neighbour outside
  ``1..K + 1`` kept on ``n``;
- ``>K`` is ``K + 1`` or ``K + 2`` garments, equally likely; the start belief
  is the default (all on the right, uniform over ``1..>K``).

>>> data = synthetic_statistics(8)
>>> data["count_cap"], len(data["observe"]["left"]["table"])
(8, 10)
"""

from __future__ import annotations

from typing import Any

from planning.clothes_actions import PAPER_ACTIONS, ActionSpec
from planning.statistics import FORMAT

_FAIL = {"shallow": 0.25, "deep": 0.08}
_EXTRA = {
    ("deep", "config-1"): 0.25,
    ("deep", "config-2"): 0.35,
    ("deep", "config-4"): 0.45,
    ("shallow", "config-1"): 0.10,
    ("shallow", "config-3"): 0.15,
}
_REMOVE_FAIL, _REMOVE_EXTRA = 0.05, 0.08
_WRINKLE_EXTRA = 0.05
_SEEN_RIGHT, _SEEN_FEWER, _SEEN_MORE = 0.7, 0.2, 0.1


def _grasp_row(n: int, size: int, fail: float, extra: float) -> list[float]:
    """``P(k taken | n present)``, ``k = 0..size - 1``."""
    row = [0.0] * size
    if n == 0:
        row[0] = 1.0
        return row
    weights = [extra ** (k - 1) for k in range(1, n + 1)]
    total = sum(weights)
    row[0] = fail
    for k, w in enumerate(weights, start=1):
        row[k] = (1.0 - fail) * w / total
    return row


def _grasp_table(spec: ActionSpec, size: int) -> list[list[float]]:
    if spec.kind == "remove":
        fail, extra = _REMOVE_FAIL, _REMOVE_EXTRA
    else:
        fail = _FAIL[spec.depth]
        extra = _EXTRA[(spec.depth, spec.hand)]
        extra += _WRINKLE_EXTRA if spec.grasp_point == "wrinkle" else 0.0
    return [_grasp_row(n, size, fail, extra) for n in range(size)]


def _observe_table(size: int) -> list[list[float]]:
    table = []
    for n in range(size):
        row = [0.0] * size
        if n == 0:
            row[0] = 1.0
        else:
            row[n] += _SEEN_RIGHT
            row[n - 1 if n > 1 else n] += _SEEN_FEWER
            row[n + 1 if n + 1 < size else n] += _SEEN_MORE
        table.append(row)
    return table


def synthetic_statistics(cap: int) -> dict[str, Any]:
    """The content of a statistics file with ``count_cap`` ``cap`` (module docstring)."""
    size = cap + 2
    source = f"synthetic (planning.synthetic), count_cap {cap}"

    def table(rows: list[list[float]]) -> dict[str, Any]:
        return {"units": "probability", "source": source, "trials": None, "table": rows}

    observe = table(_observe_table(size))
    return {
        "format": FORMAT,
        "count_cap": cap,
        "name": f"synthetic-k{cap}",
        "provenance": f"{source}: rule-made tables, not measurements",
        "more_than_cap": {cap + 1: 0.5, cap + 2: 0.5},
        "actions": "paper",
        "grasp": {spec.name: table(_grasp_table(spec, size)) for spec in PAPER_ACTIONS},
        "observe": {"left": observe, "right": observe},
    }
