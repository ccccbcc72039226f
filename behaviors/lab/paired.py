"""Two setups on the same piles: a paired comparison of their batches.

Two Table III rows run on the same seeds met the same piles (the seed draws
the pile), so the fair question is not whether their intervals overlap but,
pile by pile, which one separated it.  On the seeds both ran:

- *both*, *only A*, *only B*, *neither*: piles separated (the summary's
  ``separated``, from ground truth) by both setups, by one, by none;
- an exact two-sided sign test (McNemar's, exact) on the discordant piles:
  under "no difference" each discordant pile is a fair coin, so
  p = P(a split at least as uneven as the one seen | Binomial(d, 1/2));
- the mean paired difference in actions per episode, B minus A, with its
  Student-t 95 % interval.

Seeds only one side ran are listed and left out of every figure.  The two
sides must be the same piles: a shared seed whose rows both carry a ``pile``
(the pile's recipe: seed, garments and occlusion, hashed; rows written since
it was added) must carry the same one, and one whose garment counts differ
is refused (rows without ``pile`` are checked by that alone).
"""

from __future__ import annotations

import json
import math
from collections.abc import Sequence
from dataclasses import asdict, dataclass
from typing import Any

from behaviors.lab.stats import mean_interval, sign_test_p, wilson_percent


@dataclass(frozen=True)
class PairedComparison:
    """Setups A and B over the seeds both ran.

    Attributes:
        a, b: the two scenarios' names.
        seeds: the shared seeds, ascending.
        a_separated, b_separated: piles each separated, of ``len(seeds)``.
        a_interval, b_interval: their Wilson 95 % intervals, percent.
        both, only_a, only_b, neither: the 2 × 2 table of separated piles.
        p_value: exact two-sided sign test on ``only_a`` against ``only_b``.
        actions_difference: mean actions per episode, B minus A, paired.
        actions_interval: its Student-t 95 % interval (a point for one seed).
        only_in_a, only_in_b: seeds one side ran and the other did not.
    """

    a: str
    b: str
    seeds: tuple[int, ...]
    a_separated: int
    b_separated: int
    a_interval: tuple[float, float]
    b_interval: tuple[float, float]
    both: int
    only_a: int
    only_b: int
    neither: int
    p_value: float
    actions_difference: float
    actions_interval: tuple[float, float]
    only_in_a: tuple[int, ...]
    only_in_b: tuple[int, ...]


def compare(
    rows_a: Sequence[dict[str, Any]],
    rows_b: Sequence[dict[str, Any]],
    sources: tuple[str, str] = ("A", "B"),
) -> PairedComparison:
    """Pair two batches' episode rows (one scenario each) on their shared seeds.

    ``sources`` name the two batches in messages (e.g. their files).

    Raises:
        ValueError: a batch holds no row, more than one scenario, a row without
            the fields compared or one seed twice, the two share no seed, or a
            shared seed's rows name different piles (the message names the batch,
            the field and what was expected).
    """
    a_name, by_seed_a = _by_seed(rows_a, sources[0])
    b_name, by_seed_b = _by_seed(rows_b, sources[1])
    seeds = tuple(sorted(by_seed_a.keys() & by_seed_b.keys()))
    if not seeds:
        raise ValueError(
            f"{sources[0]} and {sources[1]}: seeds: expected some in common, found none "
            f"(A ran {_span(sorted(by_seed_a))}, B ran {_span(sorted(by_seed_b))})"
        )
    for seed in seeds:
        for field in ("garments_total", "pile"):
            found = (by_seed_a[seed].get(field), by_seed_b[seed].get(field))
            if field == "pile" and None in found:
                continue
            if found[0] != found[1]:
                raise ValueError(
                    f"{sources[0]} and {sources[1]}: seed {seed}: {field}: expected the "
                    f"same pile on both sides, found {found[0]} and {found[1]}"
                )
    sep_a = [bool(by_seed_a[s]["separated"]) for s in seeds]
    sep_b = [bool(by_seed_b[s]["separated"]) for s in seeds]
    only_a = sum(x and not y for x, y in zip(sep_a, sep_b, strict=True))
    only_b = sum(y and not x for x, y in zip(sep_a, sep_b, strict=True))
    both = sum(x and y for x, y in zip(sep_a, sep_b, strict=True))
    differences = [float(by_seed_b[s]["actions"]) - float(by_seed_a[s]["actions"]) for s in seeds]
    n = len(seeds)
    return PairedComparison(
        a=a_name,
        b=b_name,
        seeds=seeds,
        a_separated=sum(sep_a),
        b_separated=sum(sep_b),
        a_interval=wilson_percent(sum(sep_a), n),
        b_interval=wilson_percent(sum(sep_b), n),
        both=both,
        only_a=only_a,
        only_b=only_b,
        neither=n - both - only_a - only_b,
        p_value=sign_test_p(only_a, only_b),
        actions_difference=math.fsum(differences) / n,
        actions_interval=mean_interval(differences),
        only_in_a=tuple(sorted(by_seed_a.keys() - by_seed_b.keys())),
        only_in_b=tuple(sorted(by_seed_b.keys() - by_seed_a.keys())),
    )


#: Each compared field of an episode row → the type it must have.
_FIELDS: dict[str, type] = {
    "scenario": str,
    "seed": int,
    "separated": bool,
    "actions": int,
}


def _by_seed(rows: Sequence[dict[str, Any]], source: str) -> tuple[str, dict[int, dict[str, Any]]]:
    for number, row in enumerate(rows, start=1):
        for field, kind in _FIELDS.items():
            value = row.get(field)
            if not isinstance(value, kind) or (kind is int and isinstance(value, bool)):
                raise ValueError(
                    f"{source}: episode {number}: {field}: expected {_type_name(kind)}, "
                    f"found {value!r}"
                )
    names = sorted({str(r["scenario"]) for r in rows})
    if len(names) != 1:
        found = ", ".join(names) if names else "none"
        raise ValueError(f"{source}: scenario: expected one, found {found}")
    by_seed: dict[int, dict[str, Any]] = {}
    for row in rows:
        seed = int(row["seed"])
        if seed in by_seed:
            raise ValueError(f"{source}: seed {seed}: expected once, found twice")
        by_seed[seed] = row
    return names[0], by_seed


def _type_name(kind: type) -> str:
    return {str: "a string", int: "an integer", bool: "true or false"}.get(kind, kind.__name__)


def _span(seeds: Sequence[int]) -> str:
    """``1011-1022`` for a run of consecutive seeds, else the list (shortened past 8)."""
    if not seeds:
        return "none"
    if list(seeds) == list(range(seeds[0], seeds[-1] + 1)):
        return f"{seeds[0]}-{seeds[-1]}" if len(seeds) > 1 else str(seeds[0])
    shown = ", ".join(str(s) for s in seeds[:8])
    return shown + (f", ... ({len(seeds)} seeds)" if len(seeds) > 8 else "")


def render_text(c: PairedComparison) -> str:
    """The comparison as the lines ``clothsep compare`` prints."""
    n = len(c.seeds)
    width = max(len(c.a), len(c.b))
    low, high = c.actions_interval
    actions = f"{c.actions_difference:+.1f}"
    if n > 1:
        actions += f" (95 % {low:+.1f} to {high:+.1f})"
    lines = [
        f"paired on the {n} seed{'s' if n != 1 else ''} both ran ({_span(c.seeds)}):",
        f"  A {c.a:<{width}}  separated {c.a_separated} of {n}"
        f" ({c.a_interval[0]:.0f}-{c.a_interval[1]:.0f} %)",
        f"  B {c.b:<{width}}  separated {c.b_separated} of {n}"
        f" ({c.b_interval[0]:.0f}-{c.b_interval[1]:.0f} %)",
        f"  both {c.both}, only A {c.only_a}, only B {c.only_b}, neither {c.neither}",
        f"  exact sign test on the {c.only_a + c.only_b} discordant piles:"
        f" p = {c.p_value:.3g} (two-sided){_verdict(c)}",
        f"  actions per episode, B minus A: {actions}",
    ]
    for side, seeds in (("A", c.only_in_a), ("B", c.only_in_b)):
        if seeds:
            lines.append(f"  left out, only {side} ran: {_span(seeds)}")
    return "\n".join(lines) + "\n"


def _verdict(c: PairedComparison) -> str:
    if c.p_value >= 0.05:
        return ": not a difference at the 5 % level"
    better = c.b if c.only_b > c.only_a else c.a
    return f": {better} separates more at the 5 % level"


def to_json(c: PairedComparison) -> str:
    """The comparison as one JSON object (intervals as [low, high]), one line."""
    return json.dumps(asdict(c), sort_keys=True) + "\n"
