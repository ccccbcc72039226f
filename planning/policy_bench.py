"""How fast a solved policy is used (``clothsep bench policy``).

Figures, by policy:

- ``k8``: ``models/twin-k8-learned.policy`` (the K = 8 model's bundled policy);
- ``paper``: ``models/paper.policy``;
- ``tagavoid``: TagAvoid (``models/benchmarks/``, else ``$CLOTHSEP_POMDP_DIR``;
  left out if neither has it) solved as ``clothsep solve --timeout T`` does
  (search, compaction, writing; ``T`` the first of ``budgets``, default
  :data:`TAG_BUDGET`), written to a temporary file.

For each: ``load_s``, the median seconds of ``read_policy(path, model)`` (the
file read and parsed, the model's digest checked) over ``repeats`` loads;
``lookup_us``, the median µs of one ``policy.action(b)`` over
:data:`BELIEFS` random beliefs (uniform on the simplex), the median of
``repeats`` passes; and its vectors and states.  Both are **CPU time** of
this process (``time.process_time``), so that a busy machine, which hands
this process a small share of a core, does not inflate them; ``load_wall_s``
and ``lookup_wall_us`` are the same medians in wall time.  The TagAvoid
solve's budget is CPU seconds too (the solver's clock).
"""

from __future__ import annotations

import math
import os
import statistics
import tempfile
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from planning.cassandra import read_pomdp
from planning.errors import PlanningInputError
from planning.loading import load_model
from planning.model import POMDP
from planning.policy import AlphaVectorPolicy, save_policy
from planning.policy_files import read_policy
from planning.solved_policy import solve_to_policy
from planning.solver import SolverSettings

_ROOT = Path(__file__).resolve().parent.parent
#: Budget of the TagAvoid solve, seconds.
TAG_BUDGET = 60.0
#: Random beliefs per lookup pass.
BELIEFS = 1000
#: Episodes of the TagAvoid solve's compaction (``clothsep solve``'s default).
COMPACT_EPISODES = 2000


def lookup_us(policy: AlphaVectorPolicy, repeats: int, seed: int = 0) -> tuple[float, float]:
    """Median µs of one ``policy.action(b)`` over :data:`BELIEFS` random beliefs: (CPU, wall).

    Args:
        policy: the policy.
        repeats: passes over the beliefs (the median pass is returned).
        seed: seeds the beliefs.
    """
    n_states = len(policy.state_names)
    beliefs = np.random.default_rng(seed).dirichlet(np.ones(n_states), size=BELIEFS)
    cpu, wall = [], []
    for _ in range(max(repeats, 1)):
        start, wall_start = time.process_time(), time.perf_counter()
        for b in beliefs:
            policy.action(b)
        cpu.append((time.process_time() - start) / len(beliefs) * 1e6)
        wall.append((time.perf_counter() - wall_start) / len(beliefs) * 1e6)
    return float(statistics.median(cpu)), float(statistics.median(wall))


def load_s(path: Path, model: POMDP, repeats: int) -> tuple[float, float]:
    """Median seconds of ``read_policy(path, model)`` over ``repeats`` loads: (CPU, wall)."""
    cpu, wall = [], []
    for _ in range(max(repeats, 1)):
        start, wall_start = time.process_time(), time.perf_counter()
        read_policy(path, model)
        cpu.append(time.process_time() - start)
        wall.append(time.perf_counter() - wall_start)
    return float(statistics.median(cpu)), float(statistics.median(wall))


def _figures(path: Path, model: POMDP, repeats: int) -> dict[str, Any]:
    policy = read_policy(path, model)
    load, load_wall = load_s(path, model, repeats)
    lookup, lookup_wall = lookup_us(policy, repeats)
    return {
        "states": len(policy.state_names),
        "vectors": len(policy.alphas),
        "load_s": load,
        "lookup_us": lookup,
        "load_wall_s": load_wall,
        "lookup_wall_us": lookup_wall,
    }


def _tag_file() -> Path | None:
    folders = [_ROOT / "models" / "benchmarks"]
    if os.environ.get("CLOTHSEP_POMDP_DIR"):
        folders.append(Path(os.environ["CLOTHSEP_POMDP_DIR"]))
    return next((f / "TagAvoid.pomdp" for f in folders if (f / "TagAvoid.pomdp").is_file()), None)


def run(repeats: int, budgets: Sequence[str] | None = None) -> dict[str, Any]:
    """Measure the figures of the module docstring.

    Args:
        repeats: loads and lookup passes per policy (medians taken).
        budgets: the TagAvoid solve's budget, seconds, as text (the first is used).

    Raises:
        PlanningInputError: a budget that is not positive seconds.
    """
    budget = TAG_BUDGET
    if budgets:
        try:
            budget = float(budgets[0])
        except ValueError:
            budget = math.nan
        if not 0 < budget < math.inf:
            raise PlanningInputError(
                f"bench policy: --budgets: expected positive seconds, found {budgets[0]!r}"
            )
    figures: dict[str, Any] = {"repeats": repeats}
    for name, stem in (("k8", "twin-k8-learned"), ("paper", "paper")):
        model = load_model(_ROOT / "models" / f"{stem}.yaml")
        figures[name] = _figures(_ROOT / "models" / f"{stem}.policy", model, repeats)
    tag = _tag_file()
    if tag is None:
        figures["tagavoid"] = "TagAvoid.pomdp in neither models/benchmarks nor $CLOTHSEP_POMDP_DIR"
        return figures
    model = read_pomdp(tag)
    with tempfile.TemporaryDirectory(prefix="clothsep-policy-") as tmp:
        path = Path(tmp) / "tagavoid.policy"
        solved = solve_to_policy(
            model,
            SolverSettings(timeout=budget),
            COMPACT_EPISODES,
            f"bench policy: TagAvoid.pomdp, --timeout {budget:g}",
            lambda policy: save_policy(policy, path),
            clock=time.process_time,
        )
        figures["tagavoid"] = {
            "budget_s": budget,
            "vectors_solved": len(solved.result.alphas),
            **_figures(path, model, repeats),
        }
    return figures


def render_text(figures: dict[str, Any]) -> str:
    """The figures of :func:`run`, one line per policy."""
    lines = [f"{'policy':<10} {'states':>6} {'vectors':>8} {'load s':>8} {'lookup µs':>10}"]
    for name, row in figures.items():
        if name == "repeats":
            continue
        if isinstance(row, str):
            lines.append(f"{name:<10} left out: {row}")
            continue
        lines.append(
            f"{name:<10} {row['states']:>6} {row['vectors']:>8} {row['load_s']:>8.3f} "
            f"{row['lookup_us']:>10.1f}"
        )
    lines.append(f"medians of {figures['repeats']} loads and lookup passes, CPU time")
    return "\n".join(lines)
