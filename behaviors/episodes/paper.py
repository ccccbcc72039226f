"""The paper's Table III (Monsó, Alenyà & Torras, IROS 2012, section IV-B), as data.

Real-robot figures over the paper's runs; a scenario names the row it
reproduces with its ``paper_row`` field and ``clothsep experiment`` prints
that row beside the twin's.  Diversity is the paper's "% of the 22 actions
used" per episode.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class PaperRow:
    """One row of the paper's Table III.

    Attributes:
        label: the row as the paper names it.
        goal_percent: goal reached, % of the runs.
        actions: mean actions per run.
        diversity_percent: mean % of the model's 22 actions used per run.
        first_removal: mean action number of the first removal.
    """

    label: str
    goal_percent: float
    actions: float
    diversity_percent: float
    first_removal: float


PAPER_TABLE_III: dict[str, PaperRow] = {
    "pomdp-3-partial": PaperRow("POMDP, 3 garments, partial occlusion", 90.0, 12.1, 36.0, 3.8),
    "mdp-3-partial": PaperRow("MDP, 3 garments, partial occlusion", 80.0, 7.8, 32.0, 2.9),
    "pomdp-3-total": PaperRow("POMDP, 3 garments, total occlusion", 70.0, 15.3, 41.0, 5.0),
    "mdp-3-total": PaperRow("MDP, 3 garments, total occlusion", 20.0, 6.0, 32.0, 3.0),
    "pomdp-5-partial": PaperRow("POMDP, 5 garments, partial occlusion", 40.0, 14.25, 36.0, 3.75),
}

#: The paper's Table II diagonal: % of the frames in which its colour-histogram count
#: saw exactly the garments present, per row 0, 1, 2, 3, >3 present (real robot,
#: number of frames not stated; ``models/paper.yaml`` holds the whole table).
PAPER_TABLE_II_RIGHT_PERCENT: tuple[float, ...] = (100.0, 79.0, 71.0, 48.0, 58.5)
