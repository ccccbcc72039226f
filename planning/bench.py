"""Benchmarks of planning (``clothsep bench planning``)."""

from __future__ import annotations

from typing import Any


def run(repeats: int) -> dict[str, Any]:
    """Measure planning's figures; each value is a median over ``repeats`` runs."""
    return {"repeats": repeats}
