"""``clothsep bench separation``: the twin's scripted trials, each rate with its interval.

The trials and their counts are the twin's (:mod:`twin.separation`); this
module only writes each kind's ``(successes, trials)`` as the bench prints
it, ``"14/16 = 88% [64%, 97%]"`` (the rate and its Wilson 95 % interval,
:mod:`behaviors.lab.stats`), in place, so the figures keep their order.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from behaviors.lab.stats import wilson
from twin import separation


def rate_text(successes: int, trials: int) -> str:
    """``"3/4 = 75% [30%, 95%]"``: the count, the rate and its Wilson 95 % interval."""
    low, high = wilson(successes, trials)
    return f"{successes}/{trials} = {successes / max(1, trials):.0%} [{low:.0%}, {high:.0%}]"


def with_intervals(figures: dict[str, Any]) -> dict[str, Any]:
    """:func:`twin.separation.summarise`'s figures, each kind's counts as :func:`rate_text`."""
    return {
        key: rate_text(*value) if key in separation.KINDS else value
        for key, value in figures.items()
    }


def run(repeats: int, only: Sequence[str] = (), world: str | None = None) -> dict[str, Any]:
    """``repeats`` trials of each kind (``only``: just these), in ``world`` (default clean)."""
    return with_intervals(separation.run(repeats, only, world))
