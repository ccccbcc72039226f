"""How much an online planner searches per decision, and how (no pomdp-py import).

A budget is a number of simulations (reproducible: the same stream gives the
same tree) or a number of seconds of wall-clock time (as many simulations as
fit: not reproducible, the machine's speed decides).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Literal

OnlineAlgorithm = Literal["pomcp", "pouct"]
Rollout = Literal["uniform", "mdp"]
#: pomdp-py's two tree searches: POMCP keeps a particle belief from its
#: simulations, POUCT searches from the Bayes belief it is given.
ALGORITHMS: tuple[OnlineAlgorithm, ...] = ("pomcp", "pouct")

DEFAULT_SIMULATIONS = 1000
DEFAULT_MAX_DEPTH = 20
DEFAULT_PARTICLES = 1000
#: ``mdp`` (the default): the MDP policy's action in the simulated state (value
#: iteration on the model); ``uniform``: every action equally likely (the textbook rollout).
#: On the clothes model uniform rollouts mislead the search: a rollout that removes at
#: random pays -100 on a pile (docs/planning.md, "Online planners").
ROLLOUTS: tuple[Rollout, ...] = ("uniform", "mdp")


@dataclass(frozen=True)
class SearchSettings:
    """One decision's search.

    Attributes:
        simulations: simulations per decision (0 when ``seconds`` is the budget).
        seconds: wall-clock seconds per decision (0.0 when ``simulations`` is).
        max_depth: steps a simulation looks ahead (tree and rollout together).
        exploration: UCB1's exploration constant, in reward units; None: the
            model's reward range ``max R - min R`` (Silver & Veness's choice).
        particles: POMCP's particle count (ignored by POUCT).
        rollout: how a simulation goes on past the tree's leaves (:data:`ROLLOUTS`).

    Raises:
        ValueError: not exactly one of ``simulations`` and ``seconds`` positive,
            or a depth or particle count below 1.
    """

    simulations: int = DEFAULT_SIMULATIONS
    seconds: float = 0.0
    max_depth: int = DEFAULT_MAX_DEPTH
    exploration: float | None = None
    particles: int = DEFAULT_PARTICLES
    rollout: Rollout = "mdp"

    def __post_init__(self) -> None:
        if (self.simulations > 0) == (self.seconds > 0.0):
            raise ValueError(
                f"expected exactly one of simulations and seconds positive, found "
                f"simulations={self.simulations}, seconds={self.seconds}"
            )
        if self.max_depth < 1 or self.particles < 1:
            raise ValueError(
                f"max_depth and particles must be >= 1, found {self.max_depth}, {self.particles}"
            )
        if self.rollout not in ROLLOUTS:
            raise ValueError(f"rollout: expected {' or '.join(ROLLOUTS)}, found {self.rollout!r}")

    @property
    def reproducible(self) -> bool:
        """True for a simulation budget (a time budget depends on the machine's speed)."""
        return self.simulations > 0

    def to_dict(self) -> dict[str, Any]:
        """The settings as scenario data (the budget's one key, then the others)."""
        data: dict[str, Any] = (
            {"simulations": self.simulations} if self.simulations else {"seconds": self.seconds}
        )
        data["max_depth"] = self.max_depth
        if self.exploration is not None:
            data["exploration"] = self.exploration
        data["particles"] = self.particles
        data["rollout"] = self.rollout
        return data
