"""How ``clothsep solve`` spends its time limit: the phases and their shares.

The limit ``T`` (seconds) starts once the model is set up (parsed, its arrays
laid out, the blind-policy and fast-informed bounds computed: the set-up is
timed and reported apart, not budgeted).  Within ``T``:

- **search** until ``search_share · T`` (trials and sweeps, both bounds);
- **compaction** until ``(1 − writing_share) · T``: its own share plus
  whatever the search left (a search that reaches its precision early leaves
  more); it keeps the vectors found by then;
- **writing** the policy file in the rest.

Each phase reads the clock between steps of bounded cost, so it ends within
one step of its deadline; writing costs time in proportion to the vectors
kept times the states (about 1 s per million numbers on one core).
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Budget:
    """The time limit and its split.

    Attributes:
        seconds: ``T``, the limit of search + compaction + writing (seconds).
        compaction_share: share of ``T`` kept for compaction, in [0, 1).
        writing_share: share of ``T`` kept for writing the file, in [0, 1).
    """

    seconds: float
    compaction_share: float = 0.10
    writing_share: float = 0.05

    def __post_init__(self) -> None:
        if not self.seconds > 0:
            raise ValueError(f"Budget.seconds: expected a positive number, found {self.seconds}")
        if not 0 <= self.compaction_share + self.writing_share < 1:
            raise ValueError("Budget: compaction_share + writing_share must be in [0, 1)")

    @property
    def search_seconds(self) -> float:
        """Seconds after the start by which the search ends."""
        return self.seconds * (1.0 - self.compaction_share - self.writing_share)

    @property
    def compaction_end(self) -> float:
        """Seconds after the start by which compaction ends."""
        return self.seconds * (1.0 - self.writing_share)


@dataclass(frozen=True)
class Phases:
    """Seconds each phase of one solve took (wall clock, or the clock given).

    Attributes:
        setup: parsing the file and setting up the solver (not budgeted).
        search: the point-based search.
        compaction: simulating episodes to choose the vectors kept.
        writing: building the policy and writing its file.
    """

    setup: float
    search: float
    compaction: float
    writing: float

    @property
    def budgeted(self) -> float:
        """Search + compaction + writing: what the budget limits (seconds)."""
        return self.search + self.compaction + self.writing

    def as_dict(self) -> dict[str, float]:
        """``{"setup": …, "search": …, "compaction": …, "writing": …}`` (seconds)."""
        return {
            "setup": self.setup,
            "search": self.search,
            "compaction": self.compaction,
            "writing": self.writing,
        }
