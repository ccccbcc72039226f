"""pomdp-py draws from Python's global ``random``: seed it from a numpy stream, per call.

pomdp-py 1.3.5 samples a particle (``Particles.random``: ``random.choice``), a
histogram (``Histogram.random``: ``random.choices``), a random rollout
(``random.sample``) and reinvigorates particles with the global ``random``
module, which it offers no way to replace.  :func:`global_random_from` makes
those draws a function of the caller's ``numpy.random.Generator``: for the
duration of the block the global generator is seeded with an integer drawn
from the stream, and afterwards it is put back exactly as it was, so code
outside the block neither sees nor disturbs it.
"""

from __future__ import annotations

import random
from collections.abc import Iterator
from contextlib import contextmanager

import numpy as np


@contextmanager
def global_random_from(rng: np.random.Generator) -> Iterator[None]:
    """Python's global ``random`` seeded from ``rng`` (one draw) in the block, restored after."""
    saved = random.getstate()
    random.seed(int(rng.integers(0, 2**63)))
    try:
        yield
    finally:
        random.setstate(saved)
