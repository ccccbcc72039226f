"""Reading a batch's summary: the episode rows of an ``episodes.jsonl``."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from behaviors.errors import ExecutiveInputError


def read_rows(results: Path) -> list[dict[str, Any]]:
    """The episode rows of ``results/episodes.jsonl``, or of ``results`` if it is a file."""
    path = results if results.is_file() else results / "episodes.jsonl"
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        message = f"{path}: no such file (is {results} an experiment's --out?)"
        raise ExecutiveInputError(message) from None
    rows = []
    for number, line in enumerate(text.splitlines(), start=1):
        try:
            obj = json.loads(line)
        except json.JSONDecodeError:
            raise ExecutiveInputError(f"{path}: line {number}: not a JSON object") from None
        if isinstance(obj, dict) and obj.get("type") == "episode":
            rows.append(obj)
    if not rows:
        raise ExecutiveInputError(f"{path}: episodes: expected at least one, found none")
    return rows
