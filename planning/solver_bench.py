"""Benchmarks of the solver (``clothsep bench solver``).

Figures, each a median over ``repeats`` runs (the machine's load shows in
them: they are wall-clock times):

- the gap at b0 on the paper model after 1, 10 and 60 s of one 60 s solve,
  and the time to reach precision 1e-3 (NaN if not reached in 60 s);
- Tiger solved to 1e-3: time and both bounds;
- the lower bound at b0 on Hallway after 5 s and 60 s
  (``models/benchmarks/Hallway.pomdp``, else ``$CLOTHSEP_POMDP_DIR/Hallway.pomdp``;
  NaN if neither exists);
- one policy lookup (``action(belief)``) on the paper model's policy, µs.
"""

from __future__ import annotations

import math
import os
import statistics
import time
from pathlib import Path
from typing import Any

import numpy as np

from planning.cassandra import read_pomdp
from planning.loading import load_model
from planning.policy import AlphaVectorPolicy
from planning.solver import SolveResult, SolverSettings, solve

_ROOT = Path(__file__).resolve().parent.parent
PAPER_MODEL = _ROOT / "models" / "paper.yaml"

TIGER_FILE = _ROOT / "models" / "benchmarks" / "Tiger.pomdp"


def _at(result: SolveResult, seconds: float) -> tuple[float, float]:
    """``(lower, upper)`` at b0 as they stood at ``seconds`` into the solve."""
    lower, upper = result.trace[0][1], result.trace[0][2]
    for t, lo, up in result.trace:
        if t > seconds:
            break
        lower, upper = lo, up
    return lower, upper


def _first_time(result: SolveResult, precision: float) -> float:
    for t, lo, up in result.trace:
        if up - lo <= precision:
            return t
    return math.nan


def _hallway_path() -> Path | None:
    for path in (
        _ROOT / "models" / "benchmarks" / "Hallway.pomdp",
        Path(os.environ.get("CLOTHSEP_POMDP_DIR", "/nonexistent")) / "Hallway.pomdp",
    ):
        if path.is_file():
            return path
    return None


def _median(values: list[float]) -> float:
    finite = [v for v in values if not math.isnan(v)]
    return float(statistics.median(finite)) if len(finite) * 2 > len(values) else math.nan


def run(repeats: int) -> dict[str, Any]:
    """Measure the figures of the module docstring; medians over ``repeats`` runs."""
    paper = load_model(PAPER_MODEL)
    tiger = read_pomdp(TIGER_FILE)
    hallway_path = _hallway_path()
    hallway = read_pomdp(hallway_path) if hallway_path else None
    rows: dict[str, list[float]] = {}

    def record(key: str, value: float) -> None:
        rows.setdefault(key, []).append(value)

    policy: AlphaVectorPolicy | None = None
    for _ in range(repeats):
        result = solve(paper, SolverSettings(precision=1e-3, timeout=60.0))
        for seconds in (1.0, 10.0, 60.0):
            lower, upper = _at(result, seconds)
            record(f"paper_gap_at_{seconds:g}s", upper - lower)
        record("paper_lower_at_60s", _at(result, 60.0)[0])
        record("paper_upper_at_60s", _at(result, 60.0)[1])
        record("paper_time_to_1e-3_s", _first_time(result, 1e-3))
        policy = AlphaVectorPolicy.for_model(paper, result.alphas, result.actions)
        record("paper_vectors", float(len(result.alphas)))

        t = solve(tiger, SolverSettings(precision=1e-3, timeout=60.0))
        record("tiger_solve_s", t.seconds)
        record("tiger_lower", t.lower)
        record("tiger_upper", t.upper)

        if hallway is not None:
            h = solve(hallway, SolverSettings(precision=1e-3, timeout=60.0))
            record("hallway_lower_at_5s", _at(h, 5.0)[0])
            record("hallway_lower_at_60s", _at(h, 60.0)[0])
            record("hallway_upper_at_60s", _at(h, 60.0)[1])
        else:
            for key in ("hallway_lower_at_5s", "hallway_lower_at_60s", "hallway_upper_at_60s"):
                record(key, math.nan)

    assert policy is not None
    rng = np.random.default_rng(0)
    beliefs = rng.dirichlet(np.ones(paper.n_states), size=1000)
    lookups = []
    for _ in range(max(repeats, 1)):
        start = time.perf_counter()
        for b in beliefs:
            policy.action(b)
        lookups.append((time.perf_counter() - start) / len(beliefs) * 1e6)
    figures: dict[str, Any] = {"repeats": repeats}
    for key, values in rows.items():
        figures[key] = _median(values)
    figures["policy_lookup_us_median"] = float(statistics.median(lookups))
    return figures
