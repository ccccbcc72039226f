"""The counting bench's figures as text and as a PNG of its confusion matrices.

Works on the JSON-ready figures of :func:`behaviors.lab.counting.summarise`, so a
saved ``--json`` output can be drawn again (also one saved before the perception
modes: its one mode is the project's).  Figures of two modes print their
matrices side by side, the project's on the left.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from behaviors.lab.counting_piles import MAX_PILE
from planning.buckets import PAPER_BUCKETS

_TITLES = {"partial": "partial occlusion", "total": "total occlusion", "all": "all piles"}
#: How each perception mode is named in the report.
_MODE_TITLES = {
    "project": "project's count",
    "colour-histogram": "colour histogram (the paper's count)",
}
#: Between two modes' matrices side by side.
_GAP = "  |"


def _percent(share: float | None) -> str:
    return "   —" if share is None else f"{100 * share:3.0f} %"


def _labels(figures: dict[str, Any]) -> list[str]:
    """The buckets' labels (figures written before the count cap was an option: K = 3)."""
    return list(figures.get("bucket_labels", PAPER_BUCKETS.labels))


def _has_paper(figures: dict[str, Any]) -> bool:
    """Do the rows against present carry the paper's Table II (count cap 3 only)?"""
    return any(
        "paper_percent" in row
        for group in figures["groups"].values()
        for row in group["right_vs_present"]
    )


def _by_mode(figures: dict[str, Any]) -> dict[str, dict[str, Any]]:
    """Each perception mode's groups (figures from before the modes: the project's alone)."""
    by_mode: dict[str, dict[str, Any]] = figures.get(
        "groups_by_mode", {"project": figures["groups"]}
    )
    return by_mode


def _matrix(
    group: dict[str, Any], truth: str, labels: list[str], with_paper: bool = True
) -> list[str]:
    """Rows of one ``seen × truth`` matrix with each row's accuracy (and the paper's, where
    the rows carry it — K = 3 — and ``with_paper``)."""
    rows = group[f"right_vs_{truth}"]
    paper = with_paper and any("paper_percent" in row for row in rows)
    head = f"  {'seen × ' + truth:<18}" + "".join(f"{b:>5}" for b in labels)
    head += "   right  [95 % interval]" + ("   paper" if paper else "")
    lines = [head]
    for label, counts, row in zip(labels, group[f"seen_x_{truth}"], rows, strict=True):
        line = f"  {truth + ' ' + label:<18}" + "".join(f"{c:>5}" for c in counts)
        interval = f"[{100 * row['low']:3.0f}, {100 * row['high']:3.0f}]"
        line += f"   {_percent(row['share'])}  {interval if row['total'] else '':<15}"
        if paper:
            line += f"  {row['paper_percent']:5.1f} %"
        lines.append(line.rstrip())
    return lines


def _side_by_side(blocks: list[list[str]]) -> list[str]:
    """Text blocks of equal height joined line by line, each padded to its widest line."""
    widths = [max(len(line) for line in block) for block in blocks]
    out = []
    for parts in zip(*blocks, strict=True):
        cells = [part.ljust(width) for part, width in zip(parts[:-1], widths, strict=False)]
        out.append(_GAP.join([*cells, parts[-1]]).rstrip())
    return out


def _group_lines(groups: dict[str, dict[str, Any]], name: str, labels: list[str]) -> list[str]:
    """One occlusion group's matrices: one mode's stacked, several modes' side by side
    (the paper's Table II once, after the last mode)."""
    modes = list(groups)
    if len(modes) == 1:
        group = groups[modes[0]][name]
        return _matrix(group, "present", labels) + _matrix(group, "visible", labels)
    lines = []
    for truth in ("present", "visible"):
        blocks = [
            _matrix(groups[mode][name], truth, labels, with_paper=mode == modes[-1])
            for mode in modes
        ]
        lines += _side_by_side(
            [[f"  {_MODE_TITLES.get(m, m)}:", *b] for m, b in zip(modes, blocks, strict=True)]
        )
    return lines


def text(figures: dict[str, Any]) -> str:
    """The bench's report: per occlusion group, seen × present and seen × visible."""
    area_cm2 = figures["visible_min_area_m2"] * 1e4
    lines = [
        f"counting bench: {figures['piles']} piles (seed {figures['seed']}), "
        f"{figures['discarded']} discarded; 2 samples per pile (left and right area)"
        + ("; handled: each pile first carried to the left area" if figures.get("handled") else ""),
        f"world: {figures.get('world', 'clean')}"
        + (
            " (garments drawn like laundry, a Kinect v1 camera)"
            if figures.get("world") == "laundry"
            else ""
        ),
        f"visible = at least {area_cm2:.0f} cm² of a garment seen in the area "
        f"(VISIBLE_MIN_AREA_M2 = {figures['visible_min_area_m2']} m², perception's own floor)",
        "rows: the truth; columns: garments perception saw (raw count, bucketed)"
        + ("; paper: Table II, real robot" if _has_paper(figures) else ""),
    ]
    by_mode = _by_mode(figures)
    modes = list(by_mode)
    if modes != ["project"]:
        named = " | ".join(
            m + (" (the paper's count)" if m == "colour-histogram" else "") for m in modes
        )
        together = ", side by side on the same frames" if len(modes) > 1 else ""
        lines.append(f"perception: {named}{together}")
    labels = _labels(figures)
    largest = figures.get("largest", MAX_PILE)  # figures from before --largest: 1-6
    if largest != MAX_PILE or len(labels) != len(PAPER_BUCKETS.labels):
        lines.append(
            f"piles of 1-{largest} garments; counts bucketed 0..{len(labels) - 2}, "
            f"{labels[-1]} (count cap {len(labels) - 2})"
        )
    for name, group in figures["groups"].items():
        lines += ["", f"{_TITLES[name]}: {group['piles']} piles, {group['samples']} samples"]
        lines += _group_lines(by_mode, name, labels)
    notes = [
        f"pile {p['index']} ({p['garments']} garments, {p['occlusion']}): {p['note']}"
        for p in figures["pile_results"]
        if p["note"]
    ]
    if notes:
        lines += ["", *notes]
    return "\n".join(lines)


def write_png(figures: dict[str, Any], path: Path) -> None:
    """Draw both matrices of every group (rows: against present, against visible; those of
    each perception mode in turn) to ``path``.

    Cells are shaded by the row's share (0..1) and labelled with their counts.
    """
    from behaviors.episodes.figures import plt, write_figure_png

    by_mode = _by_mode(figures)
    labels = _labels(figures)
    scale = max(1.0, len(labels) / 5)
    n_cols = len(figures["groups"])
    n_rows = 2 * len(by_mode)
    fig, axes = plt.subplots(
        n_rows, n_cols, figsize=(4.2 * scale * n_cols, 4.0 * scale * n_rows), squeeze=False
    )
    cells = [
        (mode, name, group, truth)
        for mode, groups in by_mode.items()
        for truth in ("present", "visible")
        for name, group in groups.items()
    ]
    for k, (mode, name, group, truth) in enumerate(cells):
        row, col = divmod(k, n_cols)
        ax = axes[row][col]
        counts = np.asarray(group[f"seen_x_{truth}"], dtype=np.float64)
        totals = counts.sum(axis=1, keepdims=True)
        share = np.divide(counts, totals, out=np.zeros_like(counts), where=totals > 0)
        ax.imshow(share, cmap="Blues", vmin=0.0, vmax=1.0)
        for (i, j), c in np.ndenumerate(counts):
            colour = "white" if share[i, j] > 0.6 else "black"
            ax.text(j, i, f"{int(c)}", ha="center", va="center", color=colour, fontsize=9)
        ax.set_xticks(range(len(labels)), labels)
        ax.set_yticks(range(len(labels)), labels)
        ax.set_xlabel("garments seen")
        ax.set_ylabel(f"garments {truth}")
        title = f"{_TITLES[name]} ({group['piles']} piles)"
        if len(by_mode) > 1:
            title += f"\n{_MODE_TITLES.get(mode, mode)}"
        ax.set_title(title, fontsize=10)
    fig.suptitle(
        f"clothsep bench counting: {figures['piles']} piles, seed {figures['seed']} "
        + ("handled " if figures.get("handled") else "")
        + f"(visible: >= {figures['visible_min_area_m2'] * 1e4:.0f} cm² seen)"
    )
    fig.tight_layout()
    write_figure_png(fig, path)
