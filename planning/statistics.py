"""Statistics files: the measured (or assumed) tables the clothes model is built from.

A statistics file is YAML (JSON is accepted too: ``.json`` files are read as
JSON) with these fields (``models/paper.yaml`` is a complete example)::

    format: clothsep-statistics/1     # required
    count_cap: 3                      # optional, an integer 1..MAX_COUNT_CAP (default 3,
                                      #   the paper's): buckets 0..K, >K per area
    name: paper                       # optional, free text
    provenance: "..."                 # optional, free text: where it all came from
    discount: 0.95                    # optional, in (0, 1)
    rewards:                          # optional; these are the defaults (the paper's)
      remove_several: -100.0          #   a remove that takes 2 or more garments
      remove_one: 1.0                 #   a remove that takes exactly one ...
      remove_last: 5.0                #   ... which was the last garment on the table
      otherwise: -1.0                 #   moves, and removes that take nothing
    initial_belief:                   # optional; default: all on the right, uniform 1..>K
      left: [1, 0, 0, 0, 0]           #   P(n_left), buckets 0, 1, 2, 3, >3 (K = 3) ...
      right: [0, 0.25, 0.25, 0.25, 0.25]  # ... independent of P(n_right)
      # or  table: (K+2)x(K+2) [n_left][n_right]
    more_than_cap: {4: 0.5, 5: 0.5}   # optional; default {K+1: 1.0}; see below
    smoothing: {alpha: 1.0}           # optional; additive smoothing of count tables
    actions: paper                    # optional; or a list of {kind, source, point,
                                      #   depth, hand[, name]} (see clothes_actions)
    grasp:                            # required: one table per action, by action name
      "move R->L wrinkle shallow/config-3": TABLE
      ...
    observe:                          # required: one table per area
      left: TABLE
      right: TABLE

A ``TABLE`` is ``{units, table, source[, trials][, notes]}``: ``table`` is
(K+2)×(K+2) (5×5 for K = 3), **rows = garments present** (0, 1, …, K, >K)
and columns = garments taken (grasp) or seen (observe); ``units`` is
``probability`` (rows sum to 1), ``percent`` (rows sum to 100) — both within
a relative :data:`ROW_TOLERANCE`, then renormalised — or ``counts`` (raw
trial counts, non-negative integers).
``source`` says where the numbers come from and ``trials`` how many trials
(``null`` if unknown; for counts it is the total count, and must match if
given).

Smoothing rule (counts only, applied when the model is built): additive
(Laplace) smoothing with ``alpha`` (default 1.0) over the *possible* cells of
the row — every cell for observe tables; for grasp tables only ``k <= n``
(nobody takes 3 garments from 2), so ``P(k | n) = (c_nk + alpha) /
(sum_k' c_nk' + alpha * #possible)``.  A row with no trials and ``alpha = 0``
is an error.  Impossible grasp cells (``k > n`` for n = 0..K) must be 0 in
every unit.

``more_than_cap`` is the modelling choice for the catch-all ``>K``: the
distribution of the actual number of garments (each ``m > K``) when an area
is in ``>K``, used when garments are taken from it (taking ``k`` leaves
``m - k`` with probability ``P(m)``, re-bucketed).  A grasp column ``>K``
means ``K + 1`` garments taken.  Adding garments to an area in ``>K`` keeps
it in ``>K``.  Files with ``count_cap`` 3 may call it ``more_than_three``
(its name before the cap was a parameter).

Every problem raises :class:`~planning.errors.PlanningInputError` naming the
file, the field (action or area) and the cell — a table of the wrong size
for the file's ``count_cap`` says the size expected.
"""

from __future__ import annotations

import json
import math
import os
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from types import MappingProxyType
from typing import Any

import numpy as np
import yaml

from planning.buckets import PAPER_COUNT_CAP, CountBuckets
from planning.clothes_actions import (
    AREAS,
    DEPTHS,
    PAPER_ACTIONS,
    POINTS,
    REMOVE_DEPTH,
    REMOVE_HAND,
    REMOVE_POINT,
    ActionSpec,
    default_name,
)
from planning.errors import PlanningInputError
from planning.model import FloatArray

FORMAT = "clothsep-statistics/1"
#: The largest ``count_cap`` read.  The model's arrays are dense: transition and
#: observation are each ``A · (K + 2)⁴`` float64, 41 MB apiece for 22 actions at K = 20.
MAX_COUNT_CAP = 20
#: The ``>K`` distribution's name before K was a parameter (accepted for K = 3).
OLD_MORE_THAN_CAP = "more_than_three"
#: Relative tolerance on a probability/percent row's sum (0.1 %).
ROW_TOLERANCE = 1e-3
UNITS = ("probability", "percent", "counts")

_TOP_FIELDS = (
    "format",
    "count_cap",
    "name",
    "provenance",
    "discount",
    "rewards",
    "initial_belief",
    "more_than_cap",
    OLD_MORE_THAN_CAP,
    "smoothing",
    "actions",
    "grasp",
    "observe",
)


@dataclass(frozen=True)
class TableSource:
    """Where one table's numbers came from.

    Attributes:
        source: free text (a paper table, a calibration run, an assumption).
        trials: number of trials behind the table, ``None`` if not stated.
        units: ``"probability"``, ``"percent"`` or ``"counts"`` as written in the file.
        smoothing_alpha: the additive smoothing applied (counts only), else ``None``.
        notes: free text.
    """

    source: str
    trials: int | None
    units: str
    smoothing_alpha: float | None = None
    notes: str = ""


@dataclass(frozen=True, eq=False)
class Table:
    """A conditional table over garment buckets.

    Attributes:
        probabilities: ``(K + 2, K + 2)`` float64; ``[n, j]`` = P(j | n present),
            buckets 0..K, >K; rows sum to 1.
        origin: provenance.
    """

    probabilities: FloatArray
    origin: TableSource


@dataclass(frozen=True)
class Rewards:
    """Immediate rewards of the clothes model (the paper's by default)."""

    remove_several: float = -100.0
    remove_one: float = 1.0
    remove_last: float = 5.0
    otherwise: float = -1.0


@dataclass(frozen=True, eq=False)
class Statistics:
    """A parsed, validated statistics file (tables already smoothed/normalised).

    Attributes:
        path: the file (for messages and provenance).
        count_cap: ``K`` >= 1: buckets 0..K and >K.
        name: the file's ``name``.
        provenance: the file's ``provenance`` text.
        discount: in (0, 1).
        rewards: the reward values.
        initial_belief: ``(K + 2, K + 2)`` float64 ``[n_left, n_right]``, sums to 1.
        more_than_cap: ``((m, P(m)), ...)``, m > K, the actual count behind ``>K``.
        smoothing_alpha: additive smoothing of count tables.
        actions: the action set.
        grasp: ``grasp[a]`` the table of ``actions[a]`` (P(k taken | n present)).
        observe: ``{"left": table, "right": table}`` (P(n seen | n present)).
    """

    path: str
    count_cap: int
    name: str
    provenance: str
    discount: float
    rewards: Rewards
    initial_belief: FloatArray
    more_than_cap: tuple[tuple[int, float], ...]
    smoothing_alpha: float
    actions: tuple[ActionSpec, ...]
    grasp: tuple[Table, ...]
    observe: Mapping[str, Table]

    @property
    def buckets(self) -> CountBuckets:
        """The count buckets of ``count_cap``."""
        return CountBuckets(self.count_cap)


class _Reader:
    def __init__(self, source: str, buckets: CountBuckets) -> None:
        self.source = source
        self.buckets = buckets

    def fail(self, field: str, message: str) -> PlanningInputError:
        return PlanningInputError(f"{self.source}: {field}: {message}")

    def mapping(self, value: Any, field: str, allowed: tuple[str, ...]) -> dict[str, Any]:
        if value is None:
            raise self.fail(field, "expected a mapping, missing")
        if not isinstance(value, dict):
            raise self.fail(field, f"expected a mapping, found {type(value).__name__}")
        for key in value:
            if key not in allowed:
                raise self.fail(field, f"expected only fields {', '.join(allowed)}, found {key!r}")
        return value

    def number(self, value: Any, field: str) -> float:
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise self.fail(field, f"expected a number, found {value!r}")
        if not math.isfinite(value):
            raise self.fail(field, f"expected a finite number, found {value!r}")
        return float(value)

    def text(self, value: Any, field: str) -> str:
        if not isinstance(value, str):
            raise self.fail(field, f"expected text, found {value!r}")
        return value

    def distribution(self, value: Any, field: str, size: int) -> FloatArray:
        if not isinstance(value, list) or len(value) != size:
            raise self.fail(field, f"expected a list of {size} probabilities, found {value!r}")
        probs = np.array([self.number(v, f"{field}[{i}]") for i, v in enumerate(value)])
        if (probs < 0).any():
            raise self.fail(field, f"expected non-negative probabilities, found {value!r}")
        total = float(probs.sum())
        if abs(total - 1.0) > ROW_TOLERANCE:
            raise self.fail(
                field, f"expected probabilities summing to 1 (±{ROW_TOLERANCE:g}), sum is {total!r}"
            )
        result: FloatArray = probs / total
        return result

    # -- tables --------------------------------------------------------
    def table(self, value: Any, field: str, grasp: bool, alpha: float) -> Table:
        spec = self.mapping(value, field, ("units", "table", "source", "trials", "notes"))
        for key in ("units", "table", "source"):
            if key not in spec:
                raise self.fail(field, f"expected a {key!r} field, missing")
        units = spec["units"]
        if units not in UNITS:
            raise self.fail(
                f"{field}.units", f"expected one of {', '.join(UNITS)}, found {units!r}"
            )
        source = self.text(spec["source"], f"{field}.source")
        notes = self.text(spec.get("notes", ""), f"{field}.notes")
        trials = spec.get("trials")
        if trials is not None and (
            isinstance(trials, bool) or not isinstance(trials, int) or trials < 0
        ):
            raise self.fail(f"{field}.trials", f"expected a count or null, found {trials!r}")
        rows = spec["table"]
        size, labels = self.buckets.size, self.buckets.labels
        span = f"0..{labels[-2]}, {labels[-1]}; count_cap {self.buckets.cap}"
        if not isinstance(rows, list) or len(rows) != size:
            found = f"{len(rows)} rows" if isinstance(rows, list) else repr(rows)
            raise self.fail(
                f"{field}.table", f"expected {size} rows (garments present {span}), found {found}"
            )
        column = "taken" if grasp else "seen"
        cells = np.zeros((size, size))
        possible = np.ones((size, size), dtype=bool)
        if grasp:
            possible = np.tril(possible)  # k <= n ...
            possible[-1, :] = True  # ... and anything can be taken from >K
        for n, row in enumerate(rows):
            if not isinstance(row, list) or len(row) != size:
                raise self.fail(
                    f"{field}.table row {n} ({labels[n]} present)",
                    f"expected {size} numbers (garments {column} {span}), found {row!r}",
                )
            for j, raw in enumerate(row):
                cell = (
                    f"{field}.table row {n} ({labels[n]} present), "
                    f"column {j} ({labels[j]} {column})"
                )
                x = self.number(raw, cell)
                if x < 0 or (units == "probability" and x > 1) or (units == "percent" and x > 100):
                    raise self.fail(cell, f"expected a value in range for {units}, found {raw!r}")
                if units == "counts" and x != int(x):
                    raise self.fail(cell, f"expected a whole number of trials, found {raw!r}")
                if x != 0 and not possible[n, j]:
                    raise self.fail(
                        cell,
                        f"expected 0 (cannot take {labels[j]} of {labels[n]}), found {raw!r}",
                    )
                cells[n, j] = x
        smoothing: float | None = None
        if units == "counts":
            smoothing = alpha
            total = int(cells.sum())
            if trials is not None and trials != total:
                raise self.fail(
                    f"{field}.trials", f"expected the total count {total}, found {trials}"
                )
            trials = total
            smoothed = cells + alpha * possible
            sums = smoothed.sum(axis=1)
            for n in range(size):
                if sums[n] <= 0:
                    raise self.fail(
                        f"{field}.table row {n} ({labels[n]} present)",
                        "expected at least one trial (or smoothing alpha > 0), found none",
                    )
            probabilities = smoothed / sums[:, None]
        else:
            scale = 100.0 if units == "percent" else 1.0
            sums = cells.sum(axis=1)
            for n in range(size):
                if abs(sums[n] - scale) > ROW_TOLERANCE * scale:
                    raise self.fail(
                        f"{field}.table row {n} ({labels[n]} present)",
                        f"expected {units} summing to {scale:g} (±{ROW_TOLERANCE * scale:g}), "
                        f"sum is {float(sums[n])!r}",
                    )
            probabilities = cells / sums[:, None]
        probabilities.setflags(write=False)
        return Table(probabilities, TableSource(source, trials, units, smoothing, notes))

    # -- sections ------------------------------------------------------
    def count_cap(self, value: Any) -> int:
        if isinstance(value, bool) or not isinstance(value, int) or not 1 <= value <= MAX_COUNT_CAP:
            raise self.fail(
                "count_cap", f"expected an integer from 1 to {MAX_COUNT_CAP}, found {value!r}"
            )
        return value

    def actions(self, value: Any) -> tuple[ActionSpec, ...]:
        if value is None or value == "paper":
            return PAPER_ACTIONS
        if not isinstance(value, list) or not value:
            raise self.fail("actions", f"expected 'paper' or a non-empty list, found {value!r}")
        specs: list[ActionSpec] = []
        for i, item in enumerate(value):
            field = f"actions[{i}]"
            raw = self.mapping(item, field, ("name", "kind", "source", "point", "depth", "hand"))
            kind = raw.get("kind")
            if kind not in ("move", "remove"):
                raise self.fail(f"{field}.kind", f"expected 'move' or 'remove', found {kind!r}")
            source = raw.get("source")
            if source not in AREAS:
                raise self.fail(f"{field}.source", f"expected 'left' or 'right', found {source!r}")
            defaults = {"point": REMOVE_POINT, "depth": REMOVE_DEPTH, "hand": REMOVE_HAND}
            if kind == "move":
                for key in ("point", "depth", "hand"):
                    if key not in raw:
                        raise self.fail(field, f"expected a {key!r} field for a move, missing")
            point = raw.get("point", defaults["point"])
            depth = raw.get("depth", defaults["depth"])
            hand = self.text(raw.get("hand", defaults["hand"]), f"{field}.hand")
            if point not in POINTS:
                raise self.fail(f"{field}.point", f"expected one of {POINTS}, found {point!r}")
            if depth not in DEPTHS:
                raise self.fail(f"{field}.depth", f"expected one of {DEPTHS}, found {depth!r}")
            name = raw.get("name", default_name(kind, source, point, depth, hand))
            name = self.text(name, f"{field}.name")
            if any(spec.name == name for spec in specs):
                raise self.fail(f"{field}.name", f"expected a unique name, {name!r} repeats")
            specs.append(ActionSpec(name, kind, source, point, depth, hand))
        return tuple(specs)

    def initial_belief(self, value: Any) -> FloatArray:
        size, cap = self.buckets.size, self.buckets.cap
        if value is None:
            rest = [1.0 / (cap + 1)] * (cap + 1)
            value = {"left": [1.0] + [0.0] * (cap + 1), "right": [0.0, *rest]}
        spec = self.mapping(value, "initial_belief", ("left", "right", "table"))
        if "table" in spec:
            if len(spec) != 1:
                raise self.fail("initial_belief", "expected either 'table' or 'left'/'right'")
            rows = spec["table"]
            if not isinstance(rows, list) or len(rows) != size:
                raise self.fail(
                    "initial_belief.table",
                    f"expected {size} rows (n_left 0..>{cap}, count_cap {cap})",
                )
            for n, row in enumerate(rows):
                if not isinstance(row, list) or len(row) != size:
                    raise self.fail(
                        f"initial_belief.table row {n}", f"expected {size} numbers, found {row!r}"
                    )
            flat = [x for row in rows for x in row]
            table = self.distribution(flat, "initial_belief.table", size * size)
            return table.reshape(size, size)
        if set(spec) != {"left", "right"}:
            raise self.fail("initial_belief", "expected both 'left' and 'right' (or 'table')")
        left = self.distribution(spec["left"], "initial_belief.left", size)
        right = self.distribution(spec["right"], "initial_belief.right", size)
        result: FloatArray = np.outer(left, right)
        return result

    def more_than_cap(self, top: dict[str, Any]) -> tuple[tuple[int, float], ...]:
        cap = self.buckets.cap
        field = "more_than_cap"
        if OLD_MORE_THAN_CAP in top:
            if field in top:
                raise self.fail(field, f"expected either {field} or {OLD_MORE_THAN_CAP}, not both")
            if cap != 3:
                raise self.fail(
                    OLD_MORE_THAN_CAP, f"expected only with count_cap 3 (here {cap}): use {field}"
                )
            field = OLD_MORE_THAN_CAP
        value = top.get(field)
        if value is None:
            return ((cap + 1, 1.0),)
        if not isinstance(value, dict) or not value:
            raise self.fail(field, f"expected a mapping count -> probability, found {value!r}")
        counts: list[int] = []
        for key in value:
            try:
                m = int(key)
            except (TypeError, ValueError):
                m = -1
            if isinstance(key, bool) or m <= cap or str(m) != str(key).strip():
                raise self.fail(field, f"expected counts of {cap + 1} or more, found {key!r}")
            counts.append(m)
        probs = self.distribution(list(value.values()), field, len(value))
        return tuple(sorted(zip(counts, (float(p) for p in probs), strict=True)))

    def rewards(self, value: Any) -> Rewards:
        if value is None:
            return Rewards()
        fields = ("remove_several", "remove_one", "remove_last", "otherwise")
        spec = self.mapping(value, "rewards", fields)
        given = {k: self.number(v, f"rewards.{k}") for k, v in spec.items()}
        return Rewards(**given)


def parse_statistics(data: Any, source: str = "<statistics>") -> Statistics:
    """Validate the loaded content of a statistics file (see the module docstring)."""
    first = _Reader(source, CountBuckets())  # reads what comes before the buckets
    top = first.mapping(data, "top level", _TOP_FIELDS)
    if top.get("format") != FORMAT:
        raise first.fail("format", f"expected {FORMAT!r}, found {top.get('format')!r}")
    r = _Reader(source, CountBuckets(first.count_cap(top.get("count_cap", PAPER_COUNT_CAP))))
    discount = r.number(top.get("discount", 0.95), "discount")
    if not 0.0 < discount < 1.0:
        raise r.fail("discount", f"expected a number in (0, 1), found {discount!r}")
    smoothing = r.mapping(top.get("smoothing", {}), "smoothing", ("alpha",))
    alpha = r.number(smoothing.get("alpha", 1.0), "smoothing.alpha")
    if alpha < 0:
        raise r.fail("smoothing.alpha", f"expected a number >= 0, found {alpha!r}")
    actions = r.actions(top.get("actions"))
    names = [a.name for a in actions]
    grasp_raw = r.mapping(top.get("grasp"), "grasp", tuple(names))
    for name in names:
        if name not in grasp_raw:
            raise r.fail(f"grasp[{name}]", "expected a table for this action, missing")
    grasp = tuple(r.table(grasp_raw[n], f"grasp[{n}]", True, alpha) for n in names)
    observe_raw = r.mapping(top.get("observe"), "observe", AREAS)
    for area in AREAS:
        if area not in observe_raw:
            raise r.fail(f"observe[{area}]", "expected a table for this area, missing")
    observe: dict[str, Table] = {
        a: r.table(observe_raw[a], f"observe[{a}]", False, alpha) for a in AREAS
    }
    return Statistics(
        path=source,
        count_cap=r.buckets.cap,
        name=r.text(top.get("name", ""), "name"),
        provenance=r.text(top.get("provenance", ""), "provenance"),
        discount=discount,
        rewards=r.rewards(top.get("rewards")),
        initial_belief=r.initial_belief(top.get("initial_belief")),
        more_than_cap=r.more_than_cap(top),
        smoothing_alpha=alpha,
        actions=actions,
        grasp=grasp,
        observe=MappingProxyType(observe),
    )


def load_data(path: str | os.PathLike[str]) -> Any:
    """The content of a YAML or JSON file (``.json`` as JSON), or PlanningInputError."""
    try:
        text = Path(path).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as error:
        raise PlanningInputError(f"{path}: expected a readable text file ({error})") from None
    try:
        if str(path).endswith(".json"):
            return json.loads(text)
        loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)  # the C parser when built
        return yaml.load(text, Loader=loader)  # a safe loader
    except json.JSONDecodeError as error:
        raise PlanningInputError(
            f"{path}: line {error.lineno}: expected valid JSON ({error.msg})"
        ) from None
    except yaml.YAMLError as error:
        mark = getattr(error, "problem_mark", None)
        where = f"line {mark.line + 1}: " if mark is not None else ""
        problem = getattr(error, "problem", None) or "syntax error"
        raise PlanningInputError(f"{path}: {where}expected valid YAML ({problem})") from None


def read_statistics(path: str | os.PathLike[str]) -> Statistics:
    """Read and validate a statistics file."""
    return parse_statistics(load_data(path), source=str(path))
