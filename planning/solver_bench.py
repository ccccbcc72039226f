"""Benchmarks of the solver (``clothsep bench solver``).

Figures, each a median over ``repeats`` runs (the machine's load shows in
them: they are wall-clock times), by part (``--only`` picks some):

- ``paper``: the gap at b0 on the paper model after 1, 10 and 60 s of one
  60 s solve, and the time to reach precision 1e-3 (NaN if not reached in
  60 s); one policy lookup (``action(belief)``) on its policy, µs;
- ``tiger``: Tiger solved to 1e-3: time and both bounds;
- ``hallway``: the lower bound at b0 on Hallway after 5 s and 60 s
  (``models/benchmarks/Hallway.pomdp``, else ``$CLOTHSEP_POMDP_DIR/Hallway.pomdp``;
  NaN if neither exists);
- ``cap8``: the clothes model with count cap K = 8 (``planning.synthetic``'s
  tables: 100 states, 22 actions, 100 observations): the solver's set-up
  time (search-free bounds, not part of any budget), the gap at b0 after
  each of ``budgets`` seconds of one solve as long as the largest (default
  :data:`CAP8_BUDGETS`), the vectors and trials then, one policy lookup on
  that policy (µs), and the process's peak resident memory (MB).

With ``peer`` (``--peer POMDPSOL``) it runs the comparison with C++ SARSOP
instead (:mod:`planning.peer_bench`): ``only`` then names models, ``budgets``
the limits of both tools.
"""

from __future__ import annotations

import math
import os
import resource
import statistics
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from planning.cassandra import read_pomdp
from planning.clothes import build_clothes_model
from planning.errors import PlanningInputError
from planning.loading import load_model
from planning.model import POMDP
from planning.policy import AlphaVectorPolicy
from planning.solver import SolveResult, SolverSettings, solve
from planning.solver.search import Solver
from planning.solver.search import run as run_solver
from planning.statistics import parse_statistics
from planning.synthetic import synthetic_statistics

_ROOT = Path(__file__).resolve().parent.parent
PAPER_MODEL = _ROOT / "models" / "paper.yaml"

TIGER_FILE = _ROOT / "models" / "benchmarks" / "Tiger.pomdp"

PARTS = ("paper", "tiger", "hallway", "cap8")
#: Count cap of the ``cap8`` part.
CAP8 = 8
#: Default budgets of the ``cap8`` part, seconds (``--budgets 10,60,600`` for the long run).
CAP8_BUDGETS = (10.0, 60.0)

Record = Callable[[str, float], None]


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


def _lookup_us(policy: AlphaVectorPolicy, repeats: int) -> float:
    """Median µs of one ``policy.action(b)`` over 1000 random beliefs, ``repeats`` times."""
    n_states = len(policy.state_names)
    beliefs = np.random.default_rng(0).dirichlet(np.ones(n_states), size=1000)
    lookups = []
    for _ in range(max(repeats, 1)):
        start = time.perf_counter()
        for b in beliefs:
            policy.action(b)
        lookups.append((time.perf_counter() - start) / len(beliefs) * 1e6)
    return float(statistics.median(lookups))


def _paper(record: Record) -> AlphaVectorPolicy:
    paper = load_model(PAPER_MODEL)
    result = solve(paper, SolverSettings(precision=1e-3, timeout=60.0))
    for seconds in (1.0, 10.0, 60.0):
        lower, upper = _at(result, seconds)
        record(f"paper_gap_at_{seconds:g}s", upper - lower)
    record("paper_lower_at_60s", _at(result, 60.0)[0])
    record("paper_upper_at_60s", _at(result, 60.0)[1])
    record("paper_time_to_1e-3_s", _first_time(result, 1e-3))
    record("paper_vectors", float(len(result.alphas)))
    return AlphaVectorPolicy.for_model(paper, result.alphas, result.actions)


def _tiger(record: Record) -> None:
    t = solve(read_pomdp(TIGER_FILE), SolverSettings(precision=1e-3, timeout=60.0))
    record("tiger_solve_s", t.seconds)
    record("tiger_lower", t.lower)
    record("tiger_upper", t.upper)


def _hallway(record: Record) -> None:
    path = _hallway_path()
    if path is None:
        for key in ("hallway_lower_at_5s", "hallway_lower_at_60s", "hallway_upper_at_60s"):
            record(key, math.nan)
        return
    h = solve(read_pomdp(path), SolverSettings(precision=1e-3, timeout=60.0))
    record("hallway_lower_at_5s", _at(h, 5.0)[0])
    record("hallway_lower_at_60s", _at(h, 60.0)[0])
    record("hallway_upper_at_60s", _at(h, 60.0)[1])


def cap8_model() -> POMDP:
    """The ``cap8`` part's model: ``planning.synthetic`` with count cap :data:`CAP8`."""
    source = f"<planning.synthetic count_cap {CAP8}>"
    return build_clothes_model(parse_statistics(synthetic_statistics(CAP8), source)).pomdp


def _cap8(record: Record, budgets: Sequence[float]) -> AlphaVectorPolicy:
    model = cap8_model()
    start = time.perf_counter()
    solver = Solver(model, time.perf_counter)
    record("cap8_setup_s", time.perf_counter() - start)
    result = run_solver(solver, SolverSettings(precision=1e-3, timeout=max(budgets)))
    for seconds in budgets:
        lower, upper = _at(result, seconds)
        record(f"cap8_gap_at_{seconds:g}s", upper - lower)
    record(f"cap8_lower_at_{max(budgets):g}s", result.lower)
    record(f"cap8_upper_at_{max(budgets):g}s", result.upper)
    record("cap8_vectors", float(len(result.alphas)))
    record("cap8_trials", float(result.trials))
    return AlphaVectorPolicy.for_model(model, result.alphas, result.actions)


def _budgets(values: Sequence[str] | None) -> tuple[float, ...]:
    if not values:
        return CAP8_BUDGETS
    budgets = []
    for value in values:
        try:
            seconds = float(value)
        except ValueError:
            seconds = math.nan
        if not 0 < seconds < math.inf:
            raise PlanningInputError(
                f"bench solver: --budgets: expected positive seconds, found {value!r}"
            )
        budgets.append(seconds)
    return tuple(sorted(set(budgets)))


def run(
    repeats: int,
    only: Sequence[str] | None = None,
    budgets: Sequence[str] | None = None,
    peer: str | None = None,
) -> dict[str, Any]:
    """Measure the figures of the module docstring; medians over ``repeats`` runs.

    Args:
        repeats: runs per figure.
        only: the parts to run (default: all of :data:`PARTS`); with ``peer``, the models.
        budgets: the ``cap8`` part's budgets, seconds, as text (default :data:`CAP8_BUDGETS`);
            with ``peer``, both tools' budgets.
        peer: C++ SARSOP's ``pomdpsol``: compare with it (:mod:`planning.peer_bench`).

    Raises:
        PlanningInputError: an unknown part or a budget that is not positive seconds;
            ``peer`` not an executable.
    """
    if peer is not None:
        from planning import peer_bench

        return peer_bench.run(peer, repeats, only, _budgets(budgets))
    parts = tuple(only) if only else PARTS
    unknown = [p for p in parts if p not in PARTS]
    if unknown:
        raise PlanningInputError(
            f"bench solver: --only: expected some of {', '.join(PARTS)}, found {unknown}"
        )
    cap8_budgets = _budgets(budgets)
    rows: dict[str, list[float]] = {}

    def record(key: str, value: float) -> None:
        rows.setdefault(key, []).append(value)

    paper_policy = cap8_policy = None
    for _ in range(repeats):
        if "paper" in parts:
            paper_policy = _paper(record)
        if "tiger" in parts:
            _tiger(record)
        if "hallway" in parts:
            _hallway(record)
        if "cap8" in parts:
            cap8_policy = _cap8(record, cap8_budgets)
    figures: dict[str, Any] = {"repeats": repeats}
    for key, values in rows.items():
        figures[key] = _median(values)
    if paper_policy is not None:
        figures["policy_lookup_us_median"] = _lookup_us(paper_policy, repeats)
    if cap8_policy is not None:
        figures["cap8_policy_lookup_us_median"] = _lookup_us(cap8_policy, repeats)
        peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024  # KiB on Linux
        figures["peak_rss_mb"] = float(peak)
    return figures


def render_text(figures: dict[str, Any]) -> str:
    """The figures as text: the comparison's table with ``--peer``, else one per line."""
    if "peer" in figures:
        from planning import peer_bench

        return peer_bench.render_text(figures)
    width = max(len(k) for k in figures)
    lines = []
    for key, value in figures.items():
        shown = f"{value:.6g}" if isinstance(value, float) else str(value)
        lines.append(f"{key:<{width}}  {shown}")
    return "\n".join(lines)
