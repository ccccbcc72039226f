"""Checking draws against the probabilities they were drawn with."""

from __future__ import annotations

import numpy as np


def assert_frequencies(draws: np.ndarray, p: np.ndarray) -> None:
    """Each outcome's count within five binomial standard deviations of ``n p``, plus five
    (so that an outcome of tiny probability may turn up a few times: Poisson's tail)."""
    n = len(draws)
    counts = np.bincount(draws, minlength=len(p))
    tolerance = 5 * np.sqrt(n * p * (1 - p)) + 5
    assert np.all(np.abs(counts - n * p) <= tolerance), (counts, n * p)
