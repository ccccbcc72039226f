"""``clothsep bench planners``: the offline policy, POMCP and POUCT on the model, paired on seeds.

Each planner plays ``episodes`` episodes of ``clothsep/ClothesModel-v0`` (the
clothes POMDP without physics, ``step_budget`` actions at most); episode
``i`` of every planner starts from ``reset(seed=seed + i)`` — the same start
state and first observation — and its planner stream is
``SeedSequence([seed, i])``.  Every planner acts through
:class:`behaviors.envs.agent.PlannerAgent`, as the tree would: belief update,
goal check (it stops at P(empty table) ≥ 0.95), action.

Figures per planner: the mean discounted return (the environment's rewards,
the model's discount) with its Student-t 95 % interval; separated (the
environment terminated at the empty table, every remove taking one) with its
Wilson interval; the other endings (a remove took several, the planner
stopped believing the table empty, the budget ran out); mean actions; the
decision time per step — one ``act`` (belief update and choice), wall clock —
as its median.  Per online planner, the paired difference of returns (offline
minus online) with its interval.
"""

from __future__ import annotations

import statistics
import sys
import time
from collections.abc import Callable, Sequence
from functools import partial
from pathlib import Path
from typing import Any

import numpy as np

from behaviors.envs.agent import PlannerAgent
from behaviors.errors import ExecutiveInputError
from behaviors.executive.online import OnlinePlannerPort
from behaviors.executive.planners import PomdpPlanner
from behaviors.executive.ports import PlannerPort
from behaviors.lab.stats import mean_interval, wilson_percent
from planning.clothes import ClothesModel
from planning.envs.model_env import ClothesModelEnv
from planning.envs.tables import DEFAULT_MODEL, DEFAULT_POLICY, DEFAULT_STEP_BUDGET
from planning.model import POMDP
from planning.online.planner import OnlinePlanner
from planning.online.settings import (
    ALGORITHMS,
    DEFAULT_SIMULATIONS,
    ROLLOUTS,
    OnlineAlgorithm,
    SearchSettings,
)
from planning.policy_files import read_policy

PLANNERS = ("offline", "pomcp", "pouct")
DEFAULT_EPISODES = 100
#: Episodes between two progress lines on stderr.
PROGRESS_EVERY = 50

Factory = Callable[[np.random.Generator], PlannerPort]


def _factories(
    clothes: ClothesModel, policy: Path, settings: SearchSettings, names: Sequence[str]
) -> dict[str, Factory]:
    pomdp = clothes.pomdp
    made: dict[str, Factory] = {}
    for name in names:
        if name == "offline":
            offline = PomdpPlanner(pomdp, read_policy(policy, pomdp))
            made[name] = partial(_same, offline)
        elif name in ALGORITHMS:
            made[name] = partial(_online, pomdp, name, settings)
        else:
            expected = ", ".join(PLANNERS)
            raise ExecutiveInputError(f"--only: expected some of {expected}, found {name!r}")
    return made


def _same(planner: PlannerPort, rng: np.random.Generator) -> PlannerPort:
    return planner


def _online(
    pomdp: POMDP, algorithm: OnlineAlgorithm, settings: SearchSettings, rng: np.random.Generator
) -> PlannerPort:
    return OnlinePlannerPort(OnlinePlanner(pomdp, algorithm, settings, rng))


def _episode(
    env: ClothesModelEnv, agent: PlannerAgent, seed: int, budget: int, discount: float
) -> tuple[float, str, int, list[float]]:
    """(discounted return, ending, actions, decision seconds per step) of one episode."""
    obs, _ = env.reset(seed=seed)
    agent.reset()
    total, weight, actions, times = 0.0, 1.0, 0, []
    while True:
        start = time.perf_counter()
        action = agent.act(obs.tolist())
        times.append(time.perf_counter() - start)
        if action is None:
            return total, "stopped", actions, times
        obs, reward, terminated, truncated, info = env.step(action)
        total += weight * reward
        weight *= discount
        actions += 1
        if info["outcome"] == "remove_several":
            return total, "failed", actions, times
        if terminated:
            return total, "separated", actions, times
        if truncated or actions >= budget:
            return total, "truncated", actions, times


def _summary(
    returns: list[float], endings: list[str], actions: list[int], times: list[float]
) -> dict[str, Any]:
    n = len(returns)
    low, high = mean_interval(returns)
    separated = endings.count("separated")
    s_low, s_high = wilson_percent(separated, n)
    return {
        "episodes": n,
        "discounted_return_mean": statistics.fmean(returns),
        "discounted_return_ci95": [low, high],
        "separated": separated,
        "separated_percent": 100.0 * separated / n,
        "separated_ci95_percent": [s_low, s_high],
        "failed": endings.count("failed"),
        "stopped_with_garments_left": endings.count("stopped"),
        "truncated": endings.count("truncated"),
        "actions_mean": statistics.fmean(actions),
        "decision_steps": len(times),
        "decision_time_median_s": statistics.median(times),
        "decision_time_mean_s": statistics.fmean(times),
    }


def run(
    episodes: int | None = None,
    seed: int | None = None,
    only: Sequence[str] | None = None,
    model: Path | None = None,
    policy: Path | None = None,
    simulations: int | None = None,
    rollout: str | None = None,
) -> dict[str, Any]:
    """Play the episodes and give the figures of the module docstring."""
    n = DEFAULT_EPISODES if episodes is None else episodes
    if n < 2:
        raise ExecutiveInputError(f"--episodes: expected at least 2, found {n}")
    base = 0 if seed is None else seed
    names = tuple(only) if only else PLANNERS
    env = ClothesModelEnv(DEFAULT_MODEL if model is None else model, DEFAULT_STEP_BUDGET)
    clothes = env.model
    chosen = [r for r in ROLLOUTS if r == (rollout or SearchSettings().rollout)]
    if not chosen:
        raise ExecutiveInputError(f"--rollout: expected {' or '.join(ROLLOUTS)}, found {rollout!r}")
    settings = SearchSettings(
        simulations=DEFAULT_SIMULATIONS if simulations is None else simulations,
        rollout=chosen[0],
    )
    factories = _factories(clothes, DEFAULT_POLICY if policy is None else policy, settings, names)
    discount = float(clothes.pomdp.discount)
    results: dict[str, dict[str, list[Any]]] = {
        name: {"returns": [], "endings": [], "actions": [], "times": []} for name in names
    }
    started = time.perf_counter()
    for i in range(n):
        for name, make in factories.items():
            rng = np.random.default_rng(np.random.SeedSequence([base, i]))
            agent = PlannerAgent(make(rng), clothes.buckets)
            ret, ending, acts, times = _episode(env, agent, base + i, DEFAULT_STEP_BUDGET, discount)
            row = results[name]
            row["returns"].append(ret)
            row["endings"].append(ending)
            row["actions"].append(acts)
            row["times"].extend(times)
        if (i + 1) % PROGRESS_EVERY == 0 or i + 1 == n:
            elapsed = time.perf_counter() - started
            print(f"bench planners: {i + 1}/{n} episodes, {elapsed:.0f} s", file=sys.stderr)
    planners = {
        name: _summary(r["returns"], r["endings"], r["actions"], r["times"])
        for name, r in results.items()
    }
    paired: dict[str, Any] = {}
    if "offline" in results:
        for name in names:
            if name == "offline":
                continue
            pairs = zip(results["offline"]["returns"], results[name]["returns"], strict=True)
            diffs = [a - b for a, b in pairs]
            low, high = mean_interval(diffs)
            paired[f"offline_minus_{name}"] = {
                "return_difference_mean": statistics.fmean(diffs),
                "return_difference_ci95": [low, high],
                "decision_time_ratio_median": planners[name]["decision_time_median_s"]
                / planners["offline"]["decision_time_median_s"],
            }
    return {
        "model": str(DEFAULT_MODEL.name if model is None else model),
        "policy": str(DEFAULT_POLICY.name if policy is None else policy),
        "episodes": n,
        "seed": base,
        "step_budget": DEFAULT_STEP_BUDGET,
        "search": settings.to_dict(),
        "planners": planners,
        "paired": paired,
    }


def render_text(figures: dict[str, Any]) -> str:
    """A table: one row per planner, then the paired differences."""
    lines = [
        f"{figures['episodes']} episodes per planner on {figures['model']} (seeds "
        f"{figures['seed']}..{figures['seed'] + figures['episodes'] - 1}, paired); online "
        f"search {figures['search']}",
        f"{'planner':<8} {'return (95 %)':<26} {'separated (95 %)':<22} {'actions':>7} "
        f"{'decision (median)':>18}",
    ]
    for name, row in figures["planners"].items():
        low, high = row["discounted_return_ci95"]
        s_low, s_high = row["separated_ci95_percent"]
        lines.append(
            f"{name:<8} {row['discounted_return_mean']:>7.3f} ({low:.3f} to {high:.3f})"
            f"{'':<3} {row['separated']:>4} ({s_low:.0f}-{s_high:.0f} %){'':<6} "
            f"{row['actions_mean']:>7.2f} {_seconds(row['decision_time_median_s']):>18}"
        )
    for name, row in figures["paired"].items():
        low, high = row["return_difference_ci95"]
        lines.append(
            f"{name}: return {row['return_difference_mean']:+.3f} ({low:+.3f} to {high:+.3f}); "
            f"decision time x{row['decision_time_ratio_median']:.0f}"
        )
    return "\n".join(lines)


def _seconds(value: float) -> str:
    return f"{value * 1e6:.1f} us" if value < 1e-3 else f"{value * 1e3:.1f} ms"
