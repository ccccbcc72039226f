"""Text views: the tree (with or without statuses), the belief as a grid, the summary."""

from __future__ import annotations

import sys
from collections.abc import Sequence

import numpy as np

from behaviors.episodes.episode import NodeStatus, StepRecord, Summary, describe_observation
from behaviors.executive.task import state_label
from planning.buckets import CountBuckets

KIND_SYMBOLS = {
    "sequence_with_memory": "{-}",
    "selector_with_memory": "{o}",
    "sequence_without_memory": "[-]",
    "selector_without_memory": "[o]",
    "parallel": "/_/",
    "decorator": "-^-",
    "behaviour": "-->",
}
UNICODE_STATUS = {"SUCCESS": "✓", "FAILURE": "✕", "RUNNING": "*", "INVALID": "-"}
ASCII_STATUS = {"SUCCESS": "o", "FAILURE": "x", "RUNNING": "*", "INVALID": "-"}


def terminal_has_unicode() -> bool:
    """Can stdout encode the unicode status symbols?"""
    encoding = getattr(sys.stdout, "encoding", None) or "ascii"
    try:
        "✓✕".encode(encoding)
    except (UnicodeError, LookupError):
        return False
    return True


def render_tree(
    nodes: Sequence[NodeStatus], *, show_status: bool = True, unicode: bool = False
) -> str:
    """The tree, one behaviour a line (py_trees' kind symbols).

    ASCII: indented by depth.  Unicode: box-drawing branches (├── └── │).
    """
    marks = UNICODE_STATUS if unicode else ASCII_STATUS
    prefixes = _branch_prefixes(nodes) if unicode else ["    " * n.depth for n in nodes]
    lines = []
    for node, prefix in zip(nodes, prefixes, strict=True):
        line = prefix + KIND_SYMBOLS.get(node.kind, "-->") + " " + node.name
        if show_status:
            line += f" [{marks.get(node.status, '?')}]"
            if node.message:
                line += f" -- {node.message}"
        lines.append(line)
    return "\n".join(lines)


def _is_last_child(nodes: Sequence[NodeStatus], index: int) -> bool:
    depth = nodes[index].depth
    for later in nodes[index + 1 :]:
        if later.depth < depth:
            return True
        if later.depth == depth:
            return False
    return True


def _branch_prefixes(nodes: Sequence[NodeStatus]) -> list[str]:
    prefixes: list[str] = []
    open_levels: list[bool] = []  # per ancestor depth: does it have siblings still to come?
    for i, node in enumerate(nodes):
        if node.depth == 0:
            prefixes.append("")
            open_levels = []
            continue
        del open_levels[node.depth - 1 :]
        last = _is_last_child(nodes, i)
        stem = "".join("│   " if more else "    " for more in open_levels)
        prefixes.append(stem + ("└── " if last else "├── "))
        open_levels.append(not last)
    return prefixes


def render_belief(belief: Sequence[float]) -> str:
    """The belief as a grid: rows = garments on the left, columns = on the right."""
    buckets = CountBuckets.for_states(len(belief))
    names, size = buckets.labels, buckets.size
    grid = np.asarray(belief, dtype=np.float64).reshape(size, size)
    best = int(np.argmax(grid))
    header = "L\\R  " + "".join(f"{name:>7}" for name in names)
    rows = [header]
    for left in range(size):
        cells = []
        for right in range(size):
            mark = "*" if buckets.index(left, right) == best else " "
            cells.append(f"{grid[left, right]:6.3f}{mark}")
        rows.append(f"{names[left]:>3}  " + "".join(cells))
    return "\n".join(rows)


def render_step(record: StepRecord, *, unicode: bool = False) -> str:
    """A planning step: tree with statuses, observation, belief, action, outcome."""
    parts = [
        f"=== planning step {record.step}  (sim step {record.sim_steps},"
        f" t={record.sim_time_s:.3f} s) ===",
        render_tree(record.tree, unicode=unicode),
        f"observation: {describe_observation(record)}",
        "belief (after update):" + (f"  [{record.belief_note}]" if record.belief_note else ""),
        render_belief(record.belief),
    ]
    if record.action is not None:
        point = (
            "no grasp point"
            if record.grasp_point is None
            else "grasp at ({:.3f}, {:.3f}, {:.3f}) m".format(*record.grasp_point)
        )
        parts.append(
            f"action: a={record.action} {record.action_name}; {point};"
            f" reward {record.reward:g}; removed {record.removed}"
        )
    if record.outcome is not None:
        parts.append(f"episode ends: {record.outcome} ({record.reason})")
    return "\n".join(parts)


def render_summary(summary: Summary) -> str:
    """The end-of-episode summary, one figure a line."""
    first = "none" if summary.first_removal_action is None else str(summary.first_removal_action)
    rows = [
        ("outcome", f"{summary.outcome} ({summary.reason})"),
        ("actions", str(summary.actions)),
        ("distinct actions", str(summary.distinct_actions)),
        ("first removal at action", first),
        ("garments removed", f"{summary.garments_removed} of {summary.garments_total}"),
        ("all separated (truth)", "yes" if summary.separated else "no"),
        ("lost off the table", str(summary.garments_lost)),
        ("stray (in no area)", str(summary.garments_stray)),
        ("total reward", f"{summary.total_reward:g}"),
        ("planning steps", str(summary.planning_steps)),
        ("simulation", f"{summary.sim_steps} steps, {summary.sim_time_s:.3f} s"),
    ]
    width = max(len(k) for k, _ in rows)
    return "\n".join(f"{k:<{width}}  {v}" for k, v in rows)


def most_probable(belief: Sequence[float], count: int = 3) -> list[tuple[str, float]]:
    """The ``count`` most probable states with their probabilities."""
    order = np.argsort(-np.asarray(belief), kind="stable")[:count]
    return [(state_label(int(i), len(belief)), float(belief[int(i)])) for i in order]
