"""Benchmarks of planning (``clothsep bench planning``).

Figures (medians over ``repeats`` runs):

- ``build_paper_model_ms_median``: read ``models/paper.yaml`` and build the
  clothes POMDP (parse, validate, build, check);
- ``import_hallway_ms_median``: read and check Hallway's ``.pomdp`` (60
  states, 5 actions, 21 observations), if the file is found (``None`` and a
  note otherwise);
- ``belief_update_us_median``: one belief update on the paper model (each
  run times a batch of updates and divides; target ≤ 20 µs).
"""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

from planning.belief import update, updater
from planning.cassandra import read_pomdp
from planning.clothes import load_clothes_model

_ROOT = Path(__file__).resolve().parents[1]
PAPER_MODEL = _ROOT / "models" / "paper.yaml"
#: Where Hallway's .pomdp is looked for, in order.
HALLWAY_CANDIDATES = (_ROOT / "models" / "benchmarks" / "Hallway.pomdp",)
_BATCH = 2000


def _median_seconds(fn: Callable[[], object], repeats: int, batch: int = 1) -> float:
    times = []
    for _ in range(max(1, repeats)):
        start = time.perf_counter()
        for _ in range(batch):
            fn()
        times.append((time.perf_counter() - start) / batch)
    return statistics.median(times)


def run(repeats: int) -> dict[str, Any]:
    """Measure planning's figures; each value is a median over ``repeats`` runs."""
    figures: dict[str, Any] = {"repeats": repeats}
    build = _median_seconds(lambda: load_clothes_model(PAPER_MODEL), repeats)
    figures["build_paper_model_ms_median"] = build * 1e3
    hallway = next((p for p in HALLWAY_CANDIDATES if p.exists()), None)
    if hallway is None:
        figures["import_hallway_ms_median"] = None
        figures["note"] = "Hallway.pomdp not found in " + ", ".join(map(str, HALLWAY_CANDIDATES))
    else:
        figures["import_hallway_ms_median"] = (
            _median_seconds(lambda: read_pomdp(hallway), repeats) * 1e3
        )
    model = load_clothes_model(PAPER_MODEL).pomdp
    updater(model)  # the per-model cache is built once, outside the timing
    belief = model.initial_belief
    action = model.actions.index("move R->L wrinkle shallow/config-3")
    seen = model.observations.index("seen-L1-R2")
    figures["belief_update_us_median"] = (
        _median_seconds(lambda: update(model, belief, action, seen), repeats, _BATCH) * 1e6
    )
    return figures
