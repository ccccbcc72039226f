"""The `clothsep` command line: the composition root's front door.

Each package contributes its subcommands through a ``register(subparsers)``
function in its own ``cli`` module, and its benchmarks through a ``run``
function in its own ``bench`` module (called with the bench options it takes,
:data:`BENCH_OPTIONS`, as keywords; a module's ``render_text(figures)``, when it
has one, prints the figures instead of one line per key); this module only
wires them together and turns bad input into one clear line on stderr and a
non-zero exit.
"""

from __future__ import annotations

import argparse
import importlib
import json
import sys
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from behaviors.errors import ExecutiveInputError
from perception.errors import PerceptionInputError
from planning.errors import PlanningInputError
from twin.errors import TwinInputError

#: Each subcommand → the modules whose ``register(subparsers)`` build it, in order
#: (``scene`` is the twin's, with ``--scenario`` added by the episodes' module). A
#: command line naming one of them imports only those (``clothsep model check``
#: pays for no scenario, batch or scene code); ``clothsep --help`` imports them all.
COMMANDS: dict[str, tuple[str, ...]] = {
    "model": ("planning.cli",),
    "solve": ("planning.solver_cli",),
    "simulate-model": ("planning.solver_cli",),
    "analyze": ("planning.solver_cli",),
    "perceive": ("perception.cli",),
    "synth-frame": ("perception.cli",),
    "scene": ("twin.cli", "behaviors.commands.episodes"),
    "tree": ("behaviors.commands.episodes",),
    "run": ("behaviors.commands.episodes",),
    "replay": ("behaviors.commands.episodes",),
    "calibrate": ("behaviors.commands.calibrate",),
    "experiment": ("behaviors.commands.experiment",),
    "report": ("behaviors.commands.report",),
    "compare": ("behaviors.commands.compare",),
    "learn": ("behaviors.commands.learn",),
    "improve": ("behaviors.commands.improve",),
    "sweep": ("behaviors.commands.sweep",),
}
#: The modules of :data:`COMMANDS`, in the order ``clothsep --help`` registers them.
COMMAND_MODULES = tuple(dict.fromkeys(m for modules in COMMANDS.values() for m in modules))

#: ``clothsep bench PART`` → module whose ``run(repeats) -> dict`` measures it.
BENCH_MODULES = {
    "planning": "planning.bench",
    "solver": "planning.solver_bench",
    "perception": "perception.bench",
    "episode": "behaviors.lab.bench",
    "twin": "twin.bench",
    "separation": "behaviors.lab.separation_bench",
    "counting": "behaviors.lab.counting",
    "fidelity": "behaviors.lab.fidelity",
    "startup": "behaviors.lab.startup_bench",
    "gym": "planning.envs.bench",
    "planners": "behaviors.lab.planner_bench",
    "policy": "planning.policy_bench",
}

#: ``clothsep bench`` options beyond ``--json``, and the parts that take each (the
#: others refuse it); ``--repeats`` defaults to :data:`DEFAULT_REPEATS` where taken.
BENCH_OPTIONS: dict[str, tuple[str, ...]] = {
    "repeats": tuple(
        part for part in BENCH_MODULES if part not in ("counting", "fidelity", "planners")
    ),
    "only": ("separation", "solver", "fidelity", "planners"),
    "budgets": ("solver", "policy"),
    "peer": ("solver",),
    "piles": ("counting",),
    "seed": ("counting", "fidelity", "planners"),
    "workers": ("counting", "fidelity"),
    "trials": ("fidelity",),
    "world": ("counting", "fidelity", "separation"),
    "out": ("fidelity",),
    "grasps": ("fidelity",),
    "png": ("counting",),
    "frames": ("counting",),
    "from_frames": ("counting",),
    "handled": ("counting",),
    "largest": ("counting",),
    "cap": ("counting",),
    "perception": ("counting",),
    "episodes": ("planners",),
    "model": ("planners",),
    "policy": ("planners",),
    "simulations": ("planners",),
    "rollout": ("planners",),
}
DEFAULT_REPEATS = 7

INPUT_ERRORS: tuple[type[Exception], ...] = (
    PlanningInputError,
    PerceptionInputError,
    TwinInputError,
    ExecutiveInputError,
)

EXIT_BAD_INPUT = 2
#: Exit status after Ctrl-C or SIGTERM (128 + SIGINT, as shells report it).
EXIT_INTERRUPTED = 130


def _bench(args: argparse.Namespace) -> int:
    options: dict[str, Any] = {}
    for option, parts in BENCH_OPTIONS.items():
        value = getattr(args, option)
        if value is not None and args.part not in parts:
            flag = "--" + option.replace("_", "-")
            raise ExecutiveInputError(
                f"bench {args.part}: {flag}: only for bench {', '.join(parts)}"
            )
        if args.part in parts:
            options[option] = value
    if "repeats" in options and options["repeats"] is None:
        options["repeats"] = DEFAULT_REPEATS
    for listed in ("only", "budgets"):
        if options.get(listed) is not None:
            options[listed] = options[listed].split(",")
    module = importlib.import_module(BENCH_MODULES[args.part])
    run: Callable[..., dict[str, Any]] = module.run
    figures = run(**{k: v for k, v in options.items() if v is not None})
    if args.json:
        print(json.dumps(figures, indent=2, sort_keys=False))
    elif hasattr(module, "render_text"):
        print(module.render_text(figures))
    else:
        width = max(len(k) for k in figures)
        for key, value in figures.items():
            shown = f"{value:.6g}" if isinstance(value, float) else str(value)
            print(f"{key:<{width}}  {shown}")
    return 0


def build_parser(command: str | None = None) -> argparse.ArgumentParser:
    """Return the parser with every package's subcommands registered.

    With ``command`` one of :data:`COMMANDS` (or ``"bench"``), only the modules
    that build it are imported and registered.
    """
    if command in COMMANDS:
        modules = COMMANDS[command]
    elif command == "bench":
        modules = ()
    else:
        modules = COMMAND_MODULES
    parser = argparse.ArgumentParser(
        prog="clothsep",
        description="Robotized clothes separation: digital twin, perception, POMDP planning.",
    )
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for name in modules:
        importlib.import_module(name).register(sub)
    if command in COMMANDS:
        return parser
    bench = sub.add_parser("bench", help="run a part's benchmarks and print median figures")
    bench.add_argument("part", choices=sorted(BENCH_MODULES))
    bench.add_argument(
        "--repeats", type=int, help=f"runs per figure (median taken; default {DEFAULT_REPEATS})"
    )
    bench.add_argument("--json", action="store_true", help="print the figures as JSON")
    bench.add_argument(
        "--only",
        metavar="KINDS",
        help="separation, fidelity: only these trial kinds; solver: only these parts; "
        "planners: only these of offline, pomcp, pouct (comma-separated)",
    )
    bench.add_argument(
        "--budgets",
        metavar="SECONDS",
        help="solver: budgets of the count-cap-8 solve, or with --peer of both tools; policy: "
        "the TagAvoid solve's (comma-separated seconds; default 10,60; policy: 60)",
    )
    bench.add_argument(
        "--peer",
        metavar="POMDPSOL",
        help="solver: compare with C++ SARSOP's pomdpsol (built by the user) on the same "
        "files and budgets; --only then names models (tiger, hallway, hallway2, tagavoid, "
        "paper, k8, k10) or model files",
    )
    bench.add_argument("--piles", type=int, help="counting: piles to build (default 12)")
    bench.add_argument("--episodes", type=int, help="planners: episodes per planner (default 100)")
    bench.add_argument(
        "--model", type=Path, help="planners: the statistics file (default models/twin.yaml)"
    )
    bench.add_argument(
        "--policy", type=Path, help="planners: the offline policy (default models/twin.policy)"
    )
    bench.add_argument(
        "--simulations",
        type=int,
        help="planners: POMCP's and POUCT's simulations per decision (default 1000)",
    )
    bench.add_argument(
        "--rollout",
        choices=("uniform", "mdp"),  # planning.online.settings.ROLLOUTS
        help="planners: POMCP's and POUCT's rollouts (default mdp)",
    )
    bench.add_argument(
        "--seed",
        type=int,
        help="counting, fidelity: the batch's one seed (default 1); planners: the first "
        "episode's seed (default 0)",
    )
    bench.add_argument(
        "--workers",
        type=int,
        help="counting, fidelity: processes at a time (default: the CPU count)",
    )
    bench.add_argument(
        "--trials", type=int, help="fidelity: trials per row of the tables (default 30)"
    )
    bench.add_argument(
        "--world",
        help="counting, fidelity, separation: the world, laundry or clean (default laundry for "
        "fidelity, clean for counting and separation)",
    )
    bench.add_argument(
        "--out",
        type=Path,
        metavar="FILE",
        help="fidelity: append each trial to FILE (JSON lines) and resume from it",
    )
    bench.add_argument(
        "--grasps",
        metavar="FIELD=VALUE,...",
        help="fidelity: override the world's grasp settings (twin/grasp_physics.py)",
    )
    bench.add_argument(
        "--png", type=Path, metavar="PATH", help="counting: also draw the matrices to this PNG"
    )
    bench.add_argument(
        "--frames",
        type=Path,
        metavar="DIR",
        help="counting: also keep every pile's frame and truths in DIR",
    )
    bench.add_argument(
        "--from-frames",
        type=Path,
        metavar="DIR",
        help="counting: build no pile, count again from the frames --frames kept in DIR",
    )
    bench.add_argument(
        "--handled",
        action="store_const",
        const=True,
        help="counting: the robot first carries every pile to the left area (deep grasps)",
    )
    bench.add_argument(
        "--largest", type=int, help="counting: piles of 1..LARGEST garments (1..10; default 6)"
    )
    bench.add_argument(
        "--cap", type=int, help="counting: bucket the counts 0..CAP, >CAP (default 3, the paper's)"
    )
    bench.add_argument(
        "--perception",
        choices=("project", "colour-histogram", "both"),  # counting.PERCEPTION_CHOICES
        help="counting: count with the project's perception, the paper's colour histogram, "
        "or both side by side on the same frames (default both)",
    )
    bench.set_defaults(func=_bench)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; return the process exit status."""
    words = list(sys.argv[1:] if argv is None else argv)
    parser = build_parser(words[0] if words else None)
    args = parser.parse_args(words)
    try:
        status: int = args.func(args)
    except INPUT_ERRORS as error:
        print(f"clothsep: error: {error}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except BrokenPipeError:
        return 0
    except KeyboardInterrupt:  # Ctrl-C, or SIGTERM during a batch (behaviors/lab/batch.py)
        print("clothsep: interrupted", file=sys.stderr)
        return EXIT_INTERRUPTED
    return status


if __name__ == "__main__":
    sys.exit(main())
