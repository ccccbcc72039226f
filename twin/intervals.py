"""Confidence intervals for the rates the benchmarks and experiments print."""

from __future__ import annotations

import math
from collections.abc import Sequence


def wilson(successes: int, n: int, z: float = 1.96) -> tuple[float, float]:
    """Wilson score interval (low, high) for a rate of ``successes`` in ``n``."""
    if n == 0:
        return 0.0, 1.0
    p = successes / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return float(max(0.0, centre - half)), float(min(1.0, centre + half))


def wilson_percent(successes: int, n: int) -> tuple[float, float]:
    """:func:`wilson`'s 95 % interval in percent (low, high)."""
    low, high = wilson(successes, n)
    return 100.0 * low, 100.0 * high


#: Student's t quantile t(0.975, df) for small df (below 5 the series below is poor).
_T975_SMALL = {1: 12.706, 2: 4.303, 3: 3.182, 4: 2.776}


def t_quantile_975(df: int) -> float:
    """t(0.975, df): exact to 3 decimals for df < 5, else a Cornish-Fisher series (within 0.003)."""
    if df < 1:
        raise ValueError(f"degrees of freedom must be >= 1, got {df}")
    if df in _T975_SMALL:
        return _T975_SMALL[df]
    z = 1.959964
    return (
        z
        + (z**3 + z) / (4 * df)
        + (5 * z**5 + 16 * z**3 + 3 * z) / (96 * df**2)
        + (3 * z**7 + 19 * z**5 + 17 * z**3 - 15 * z) / (384 * df**3)
    )


def mean_interval(values: Sequence[float]) -> tuple[float, float]:
    """Student-t 95 % interval (low, high) of the mean of ``values`` (a point for n < 2)."""
    n = len(values)
    if n == 0:
        return math.nan, math.nan
    mean = math.fsum(values) / n
    if n < 2:
        return mean, mean
    var = math.fsum((v - mean) ** 2 for v in values) / (n - 1)
    half = t_quantile_975(n - 1) * math.sqrt(var / n)
    return mean - half, mean + half
