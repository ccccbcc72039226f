"""The belief's evolution over an episode as a PNG (after the paper's Fig. 6).

One column per planning step; in it the ``top`` most probable states are
drawn at their state's row with their (rounded) probability; the most
probable one in bold.  The action taken at each step labels the column.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

from behaviors.episodes.episode import StepRecord
from behaviors.episodes.figures import plt, write_figure_png
from behaviors.episodes.render import most_probable
from behaviors.executive.task import state_label


def write_belief_png(records: Sequence[StepRecord], path: Path, top: int = 3) -> None:
    """Draw the belief evolution of ``records`` to ``path`` (atomically)."""
    n_states = len(records[0].belief) if records else 0
    labels = [state_label(i, n_states) for i in range(n_states)]
    row = {label: i for i, label in enumerate(labels)}
    fig, ax = plt.subplots(figsize=(max(4.0, 1.1 * len(records) + 2.0), 7.0))
    for record in records:
        for rank, (label, p) in enumerate(most_probable(record.belief, top)):
            if p < 0.005:
                continue
            y = row[label]
            ax.scatter([record.step], [y], s=60 + 500 * p, alpha=0.35 + 0.65 * p, color="tab:blue")
            ax.annotate(
                f"{p:.2f}",
                (record.step, y),
                xytext=(8, 0),
                textcoords="offset points",
                va="center",
                fontsize=8,
                fontweight="bold" if rank == 0 else "normal",
            )
    ax.set_yticks(range(len(labels)), labels, fontsize=7)
    ax.set_ylabel("state (garments left, right)")
    ax.set_xticks(
        [r.step for r in records],
        [f"{r.step}\n{r.action if r.action is not None else '-'}" for r in records],
        fontsize=7,
    )
    ax.set_xlabel("planning step / action index")
    ax.set_title("Belief evolution (most probable states)")
    ax.set_xlim(-0.5, max(len(records) - 0.5, 0.5))
    ax.grid(axis="y", alpha=0.2)
    fig.tight_layout()
    write_figure_png(fig, path)
