"""``clothsep solve``, ``clothsep simulate-model`` and ``clothsep analyze``."""

from __future__ import annotations

import argparse
import json
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Any

from planning.errors import PlanningInputError

if TYPE_CHECKING:  # the handlers import the solver and the models when they run
    from planning.model import POMDP
    from planning.policy import AlphaVectorPolicy

#: The model ``analyze`` uses when none is given.
DEFAULT_MODEL = "models/paper.yaml"


def register(subparsers: argparse._SubParsersAction[Any]) -> None:
    """Add ``solve``, ``simulate-model`` and ``analyze`` to ``clothsep``."""
    p = subparsers.add_parser(
        "solve",
        help="solve a model (statistics file or .pomdp) into an alpha-vector policy",
        description="Point-based solving with lower and upper bounds; stops at the precision "
        "or the timeout, printing both bounds at b0 as it goes (stderr).  The timeout "
        "holds search (85 %%), compaction (10 %% and what the search left) and writing; "
        "the set-up (parsing, bounds without search) is reported apart.",
    )
    p.add_argument("model", help="statistics file (.yaml/.json) or Cassandra .pomdp")
    p.add_argument("--precision", type=float, default=1e-3, help="target gap at b0 (default 1e-3)")
    p.add_argument(
        "--timeout",
        type=float,
        default=60.0,
        help="seconds for search, compaction and writing together, after the model's "
        "set-up (default 60)",
    )
    p.add_argument("-o", "--output", required=True, help="policy file to write")
    p.add_argument(
        "--format",
        choices=("clothsep", "sarsop"),
        default="clothsep",
        help="clothsep-policy/1 JSON (default, carries the model digest) or SARSOP .policy XML",
    )
    p.add_argument(
        "--compact-episodes",
        type=int,
        default=2000,
        help="keep only the vectors the policy uses in simulated episodes, stopping once "
        "this many in a row add none, or at the budget's compaction deadline "
        "(faster lookups; 0 keeps every vector; default 2000)",
    )
    p.add_argument("--json", action="store_true", help="print the result as JSON")
    p.add_argument("--quiet", action="store_true", help="no progress lines")
    p.set_defaults(func=_solve)

    p = subparsers.add_parser(
        "simulate-model",
        help="run a policy on the model itself (no physics): the paper's Table III columns",
    )
    p.add_argument("model", help="statistics file (exact garment counts) or .pomdp")
    p.add_argument(
        "policy",
        help="policy file (clothsep JSON or SARSOP XML), or 'mdp' "
        "for the MDP baseline that trusts what it sees",
    )
    p.add_argument("--episodes", type=int, default=1000)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument(
        "--garments",
        type=int,
        default=3,
        help="garments on the right at the start (statistics files only; default 3)",
    )
    p.add_argument("--max-steps", type=int, default=100, help="actions per episode at most")
    p.add_argument("--json", action="store_true", help="print the figures as JSON")
    p.set_defaults(func=_single_threaded(_simulate))

    p = subparsers.add_parser(
        "analyze",
        help="action-value dominance of a policy (paper Fig. 5) and a PNG of action values",
    )
    p.add_argument("policy", help="policy file")
    p.add_argument("--model", default=DEFAULT_MODEL, help=f"model (default {DEFAULT_MODEL})")
    p.add_argument("-o", "--output", required=True, help="PNG to write")
    p.add_argument("--seed", type=int, default=0, help="seeds the sampling of reachable beliefs")
    p.add_argument("--json", action="store_true", help="print the report as JSON")
    p.set_defaults(func=_single_threaded(_analyze))


def _single_threaded(
    command: Callable[[argparse.Namespace], int],
) -> Callable[[argparse.Namespace], int]:
    """``command`` run with numpy's BLAS on one thread (small products: much faster)."""

    def run(args: argparse.Namespace) -> int:
        from planning.solver.threads import single_threaded_blas

        with single_threaded_blas():
            return command(args)

    return run


def _positive(value: float, name: str) -> None:
    if not value > 0:
        raise PlanningInputError(f"{name}: expected a positive number, found {value}")


def _solve(args: argparse.Namespace) -> int:
    import time

    from planning.loading import load_model
    from planning.policy import save_policy
    from planning.sarsop_policy import write_sarsop_policy
    from planning.solved_policy import solve_to_policy
    from planning.solver import SolverSettings

    _positive(args.precision, "--precision")
    _positive(args.timeout, "--timeout")
    if args.compact_episodes < 0:
        raise PlanningInputError(
            f"--compact-episodes: expected 0 or more, found {args.compact_episodes}"
        )
    began = time.perf_counter()
    model = load_model(args.model)
    parsed = time.perf_counter() - began
    settings = SolverSettings(
        precision=args.precision,
        timeout=args.timeout,
        progress_every=0.0 if args.quiet else 5.0,
    )

    def write(policy: AlphaVectorPolicy) -> None:
        if args.format == "sarsop":
            write_sarsop_policy(policy, args.output, model_name=Path(args.model).name)
        else:
            save_policy(policy, args.output)

    solved = solve_to_policy(
        model,
        settings,
        args.compact_episodes,
        f"clothsep solve {Path(args.model).name} --precision {args.precision:g} "
        f"--timeout {args.timeout:g} --compact-episodes {args.compact_episodes}",
        write,
        setup_seconds=parsed,
    )
    result, policy, phases, compaction = (
        solved.result,
        solved.policy,
        solved.phases,
        solved.compaction,
    )
    figures = {
        "model": args.model,
        "policy": args.output,
        "lower": result.lower,
        "upper": result.upper,
        "gap": result.upper - result.lower,
        "seconds": result.seconds,
        "vectors": len(policy.alphas),
        "vectors_solved": len(result.alphas),
        "converged": result.converged,
        "trials": result.trials,
        "backups": result.backups,
        "budget": solved.budget.seconds,
        "phases": phases.as_dict(),
        "budgeted_seconds": phases.budgeted,
        "compaction": None
        if compaction is None
        else {
            "complete": compaction.complete,
            "episodes": compaction.episodes,
            "beliefs": compaction.steps,
        },
    }
    if args.json:
        print(json.dumps(figures, indent=2))
    else:
        cut = compaction is not None and not compaction.complete
        print(
            f"{args.model}: lower {result.lower:.6f}  upper {result.upper:.6f}  "
            f"gap {result.upper - result.lower:.6f} "
            f"({'precision reached' if result.converged else 'timeout'}); "
            f"{len(policy.alphas)} of {len(result.alphas)} vectors"
            f"{' (compaction cut at its deadline)' if cut else ''} -> {args.output}\n"
            f"seconds: set-up {phases.setup:.2f} (not budgeted), search {phases.search:.2f}, "
            f"compaction {phases.compaction:.2f}, writing {phases.writing:.2f}; "
            f"{phases.budgeted:.2f} of the {solved.budget.seconds:g} s budget"
        )
    return 0


def _load_any_policy(path: str, model: POMDP) -> AlphaVectorPolicy:
    """A clothsep JSON policy (digest checked) or a SARSOP XML policy (shape checked)."""
    from planning.policy_files import read_policy

    return read_policy(path, model)


def _simulate(args: argparse.Namespace) -> int:
    from planning.loading import load_clothes_or_none, load_model
    from planning.simulate import Agent, BeliefAgent, simulate, simulate_clothes
    from planning.solver.baselines import mdp_baseline

    if args.episodes < 1:
        raise PlanningInputError(f"--episodes: expected at least 1, found {args.episodes}")
    if args.garments < 1:
        raise PlanningInputError(f"--garments: expected at least 1, found {args.garments}")
    clothes = load_clothes_or_none(args.model)
    model = clothes.pomdp if clothes is not None else load_model(args.model)
    agent: Agent
    if args.policy == "mdp":
        agent = mdp_baseline(model)
    else:
        agent = BeliefAgent(model, _load_any_policy(args.policy, model))
    figures: dict[str, Any] = {"model": args.model, "policy": args.policy, "seed": args.seed}
    if clothes is not None:
        episodes = simulate_clothes(
            clothes, agent, args.garments, args.episodes, args.seed, args.max_steps
        )
        figures.update(episodes.table_iii())
    else:
        result = simulate(model, agent, args.episodes, args.seed, args.max_steps)
        figures.update(
            episodes=args.episodes,
            average_actions=float(result.steps.mean()),
            discounted_return_mean=result.mean,
            discounted_return_ci95=result.ci95,
        )
    if args.json:
        print(json.dumps(figures, indent=2))
        return 0
    width = max(len(k) for k in figures)
    for key, value in figures.items():
        shown = f"{value:.4g}" if isinstance(value, float) else str(value)
        print(f"{key:<{width}}  {shown}")
    return 0


def _analyze(args: argparse.Namespace) -> int:
    from planning.dominance import analyze_and_plot
    from planning.loading import load_model

    model = load_model(args.model)
    policy = _load_any_policy(args.policy, model)
    beliefs, reports = analyze_and_plot(model, policy, args.output, args.seed)
    if args.json:
        rows = [
            {
                "action": r.action,
                "name": r.name,
                "ever_optimal": r.ever_optimal,
                "optimal_share": r.optimal_share,
                "dominated_by": r.dominated_by,
                "closest_dominator": r.dominator,
                "dominator_share": r.dominator_share,
                "margin": r.margin,
            }
            for r in reports
        ]
        print(json.dumps({"beliefs": len(beliefs), "plot": args.output, "actions": rows}, indent=2))
        return 0
    print(
        f"{len(beliefs)} beliefs reachable from b0 "
        f"(the policy with 30 % random actions, seed {args.seed})"
    )
    width = max(len(r.name) for r in reports)
    print(f"{'#':>3}  {'action':<{width}}  best at  dominated everywhere by / closest dominator")
    for r in reports:
        if r.dominated_by is not None:
            verdict = f"dominated by {r.dominated_by} ({model.actions[r.dominated_by]})"
        else:
            verdict = (
                f"not dominated; closest {r.dominator} ({model.actions[r.dominator]}) "
                f"at least as good at {100 * r.dominator_share:.0f} %"
            )
        print(f"{r.action:>3}  {r.name:<{width}}  {100 * r.optimal_share:6.1f} %  {verdict}")
    never = [r.action for r in reports if not r.ever_optimal]
    print(f"never optimal: {never if never else 'none'}; plot: {args.output}")
    return 0
