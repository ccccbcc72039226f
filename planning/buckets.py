"""Garment-count buckets of the clothes model: ``0, 1, …, K`` and ``>K``.

The count cap ``K`` (a statistics file's ``count_cap``, default
:data:`PAPER_COUNT_CAP` = 3, the paper's) makes ``K + 2`` buckets per area:
bucket ``n <= K`` is exactly ``n`` garments, bucket ``K + 1`` is ``>K``.
States and observations are pairs ``(left, right)`` of buckets, index
``(K + 2) * left + right``; state names are ``L{left}-R{right}`` and
observation names ``seen-L{left}-R{right}``, with ``>K`` written ``gt{K}``
(``L0-Rgt3`` for K = 3, ``L0-Rgt8`` for K = 8).

>>> b = CountBuckets(3)
>>> b.size, b.labels, b.bucket(7), b.index(2, 4), b.state_names[24]
(5, ('0', '1', '2', '3', '>3'), 4, 14, 'Lgt3-Rgt3')
"""

from __future__ import annotations

import math
from dataclasses import dataclass

#: The paper's count cap: buckets 0, 1, 2, 3, >3.
PAPER_COUNT_CAP = 3


@dataclass(frozen=True)
class CountBuckets:
    """The buckets of one count cap.

    Attributes:
        cap: ``K`` >= 1; counts above it share the bucket ``>K``.
    """

    cap: int = PAPER_COUNT_CAP

    def __post_init__(self) -> None:
        if isinstance(self.cap, bool) or not isinstance(self.cap, int) or self.cap < 1:
            raise ValueError(f"a count cap is an integer >= 1, got {self.cap!r}")

    @classmethod
    def for_states(cls, n_states: int) -> CountBuckets:
        """The buckets whose ``(K + 2)²`` pairs are ``n_states`` states.

        Raises:
            ValueError: if ``n_states`` is not a square of at least 3.
        """
        side = math.isqrt(n_states) if n_states >= 0 else 0
        if side * side != n_states or side < 3:
            raise ValueError(f"expected (K + 2)² states with K >= 1, found {n_states}")
        return cls(side - 2)

    @property
    def size(self) -> int:
        """Buckets per area, ``K + 2``."""
        return self.cap + 2

    @property
    def n_pairs(self) -> int:
        """States (and observations), ``(K + 2)²``."""
        return self.size * self.size

    @property
    def labels(self) -> tuple[str, ...]:
        """``("0", …, "K", ">K")``."""
        return (*(str(n) for n in range(self.cap + 1)), f">{self.cap}")

    def bucket(self, count: int) -> int:
        """The bucket (``0 .. K + 1``; ``K + 1`` = ``>K``) of an exact garment count."""
        if count < 0:
            raise ValueError(f"a garment count is >= 0, got {count}")
        return min(count, self.cap + 1)

    def index(self, left: int, right: int) -> int:
        """State (or observation) index of buckets ``(left, right)``, each ``0 .. K + 1``."""
        return self.size * left + right

    def pair(self, index: int) -> tuple[int, int]:
        """State (or observation) index → ``(left, right)`` buckets."""
        left, right = divmod(index, self.size)
        return left, right

    @property
    def state_names(self) -> tuple[str, ...]:
        """``L{left}-R{right}`` in index order (``>K`` written ``gt{K}``)."""
        tags = [label.replace(">", "gt") for label in self.labels]
        return tuple(f"L{left}-R{right}" for left in tags for right in tags)

    @property
    def observation_names(self) -> tuple[str, ...]:
        """``seen-L{left}-R{right}`` in index order."""
        return tuple(f"seen-{name}" for name in self.state_names)


#: The paper's buckets: 0, 1, 2, 3, >3.
PAPER_BUCKETS = CountBuckets(PAPER_COUNT_CAP)
