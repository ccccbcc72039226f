"""The intervals and tests the project prints, from :mod:`scipy.stats`.

Every figure printed with its uncertainty is computed here, by the library:

- :func:`wilson`, :func:`wilson_percent`: the Wilson score 95 % interval of a
  rate, ``scipy.stats.binomtest(k, n).proportion_ci(method="wilson")``;
- :func:`t_quantile_975`, :func:`mean_interval`: the Student-t 95 % interval
  of a mean, with ``scipy.stats.t.ppf``;
- :func:`sign_test_p`: the exact two-sided sign test (McNemar's, exact) on
  discordant pairs, ``scipy.stats.binomtest(k, d, 0.5)``.

scipy is imported when a figure is first computed, not with this module: a
command that prints none (``clothsep --help``) does not pay for its import
(≈ 0.9 s).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

#: The confidence level of every interval printed.
LEVEL = 0.95


def wilson(successes: int, n: int) -> tuple[float, float]:
    """Wilson score 95 % interval (low, high), 0..1, of ``successes`` in ``n`` trials.

    (0, 1) for ``n = 0`` (nothing known).

    Raises:
        ValueError: ``successes`` outside 0..n.
    """
    if not 0 <= successes <= n:
        raise ValueError(f"successes: expected 0..{n}, found {successes}")
    if n == 0:
        return 0.0, 1.0
    from scipy.stats import binomtest

    ci = binomtest(successes, n).proportion_ci(confidence_level=LEVEL, method="wilson")
    return float(ci.low), float(ci.high)


def wilson_percent(successes: int, n: int) -> tuple[float, float]:
    """:func:`wilson`'s interval in percent (low, high), 0..100."""
    low, high = wilson(successes, n)
    return 100.0 * low, 100.0 * high


def t_quantile_975(df: int) -> float:
    """Student's t 0.975 quantile for ``df`` degrees of freedom (12.706 for 1, → 1.960).

    Raises:
        ValueError: ``df`` < 1.
    """
    if df < 1:
        raise ValueError(f"degrees of freedom must be >= 1, got {df}")
    from scipy.stats import t

    return float(t.ppf(0.5 + LEVEL / 2, df))


def mean_interval(values: Sequence[float]) -> tuple[float, float]:
    """Student-t 95 % interval (low, high) of the mean of ``values``, in their units.

    A point (the mean) for one value, (nan, nan) for none.
    """
    n = len(values)
    if n == 0:
        return math.nan, math.nan
    mean = math.fsum(values) / n
    if n < 2:
        return mean, mean
    var = math.fsum((v - mean) ** 2 for v in values) / (n - 1)
    half = t_quantile_975(n - 1) * math.sqrt(var / n)
    return mean - half, mean + half


def sign_test_p(only_a: int, only_b: int) -> float:
    """Exact two-sided sign-test p-value of ``only_a`` against ``only_b`` discordant pairs.

    Under "no difference" each of the d = ``only_a + only_b`` pairs is a fair
    coin: p = min(1, 2 · P(X ≤ min(only_a, only_b))), X ~ Binomial(d, ½); 1.0
    when there are none.  Symmetric in its arguments.

    Raises:
        ValueError: a negative count.
    """
    if only_a < 0 or only_b < 0:
        raise ValueError(f"discordant counts must be >= 0, got {only_a}, {only_b}")
    d = only_a + only_b
    if d == 0:
        return 1.0
    from scipy.stats import binomtest

    return float(binomtest(min(only_a, only_b), d, 0.5).pvalue)
