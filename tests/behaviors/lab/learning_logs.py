"""Synthetic episode and calibration logs, and count-only base files, for the learning tests."""

from __future__ import annotations

import json
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import yaml

from planning.clothes_actions import PAPER_ACTIONS

PLACES = ("left", "right", "basket", "elsewhere", "stray")


def truth(places: Sequence[str], with_places: bool = True) -> dict[str, Any]:
    """A log's truth object for garments at ``places``."""
    out: dict[str, Any] = {p: sum(x == p for x in places) for p in PLACES}
    if with_places:
        out["places"] = list(places)
    return out


def episode(
    path: Path,
    steps: Sequence[tuple[str, tuple[int, int], Sequence[str]]],
    outcome: str | None = "goal",
    with_places: bool = True,
    start: Sequence[str] | None = None,
) -> Path:
    """Write an episode log: per step ``(action_name or "", seen, places at its end)``.

    ``outcome`` is the summary's (``None``: no summary, a log cut short);
    ``start``, the places of a ``start`` line (``None``: none, as in older logs).
    """
    lines: list[dict[str, Any]] = [
        {
            "type": "header",
            "format": "clothsep-episode/1",
            "scenario": {"name": "synthetic"},
            "seed": 0,
            "model_sha256": None,
            "policy_sha256": None,
        }
    ]
    if start is not None:
        lines.append({"type": "start", "truth": truth(start, with_places)})
    for i, (action, seen, places) in enumerate(steps):
        lines.append(
            {
                "type": "step",
                "step": i,
                "action_name": action,
                "action": None,
                "seen": list(seen),
                "truth": truth(places, with_places),
            }
        )
    if outcome is not None:
        lines.append({"type": "summary", "outcome": outcome})
    path.write_text("".join(json.dumps(obj, sort_keys=True) + "\n" for obj in lines))
    return path


def calibration(path: Path, trials: Sequence[dict[str, Any]]) -> Path:
    """Write a calibration trial log holding ``trials`` (each a trial's fields)."""
    header = {"type": "header", "format": "clothsep-calibration/1", "seed": 1}
    lines = [header, *({"type": "trial", **t} for t in trials), {"type": "summary"}]
    path.write_text("".join(json.dumps(obj, sort_keys=True) + "\n" for obj in lines))
    return path


def trial(
    kind: str, area: str, present: int, taken: int | None, seen: tuple[int, int], note: str = ""
) -> dict[str, Any]:
    """One calibration trial's fields (nothing in the other area)."""
    return {
        "kind": kind,
        "area": area,
        "present": present,
        "present_other": 0,
        "taken": taken,
        "seen_left": seen[0],
        "seen_right": seen[1],
        "note": note,
        "handled": area == "left",
        "index": 0,
        "occlusion": "partial",
        "seed": 0,
    }


def zero_base(path: Path, alpha: float = 1.0, actions: Any = "paper") -> Path:
    """A statistics file with every table all-zero counts (the prior is the smoothing alone)."""
    zeros = [[0] * 5 for _ in range(5)]
    names = [a.name for a in PAPER_ACTIONS] if actions == "paper" else [a["name"] for a in actions]

    def table() -> dict[str, Any]:
        return {"units": "counts", "source": "none", "table": [list(r) for r in zeros]}

    doc = {
        "format": "clothsep-statistics/1",
        "name": "zero",
        "smoothing": {"alpha": alpha},
        "actions": actions,
        "grasp": {name: table() for name in names},
        "observe": {"left": table(), "right": table()},
    }
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    return path
