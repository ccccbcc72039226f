"""Subcommands contributed by ``behaviors`` (the executive): ``tree``, ``run``, ``replay``."""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
import time
from pathlib import Path
from typing import TYPE_CHECKING, Any

from behaviors.episodes.scenario import DEFAULT_SCENARIO, PLANNERS, load_scenario
from behaviors.errors import ExecutiveInputError
from perception.params import PERCEPTION_MODES

if TYPE_CHECKING:  # the handlers import the tree, the runner and the parts when they run
    from behaviors.episodes.episode import StepRecord
    from behaviors.episodes.session import Builder


def _unicode(args: argparse.Namespace) -> bool:
    from behaviors.episodes.render import terminal_has_unicode

    if args.ascii:
        return False
    return terminal_has_unicode()


def _real_builder() -> Builder:
    """The real parts (imported only here: ``clothsep tree`` needs no simulator)."""
    from behaviors.episodes.wiring import build_real

    return build_real


def _scene_from_scenario(args: argparse.Namespace) -> int:
    """``clothsep scene --scenario FILE``: the pile the episode of that scenario starts from."""
    from behaviors.episodes.session import seed_streams
    from behaviors.episodes.wiring import twin_config
    from twin.cli import run_scene

    scenario = load_scenario(args.scenario)
    seed = scenario.seed if args.seed is None else args.seed
    twin_seed = int(seed_streams(seed).twin.integers(0, 2**62))
    config = dataclasses.replace(twin_config(scenario, twin_seed), gui=args.gui)
    return run_scene(args, config)


def _add_scenario_to_scene(subparsers: argparse._SubParsersAction[Any]) -> None:
    """Let the twin's ``scene`` command take a scenario file (the twin cannot read one)."""
    scene = subparsers.choices.get("scene")
    if scene is None:
        return
    scene.add_argument(
        "--scenario",
        metavar="FILE",
        help="build the pile of this scenario (its garments, occlusion, camera noise and "
        "seed; --seed overrides the seed) exactly as `clothsep run` does; "
        "--garments/--occlusion/--depth-noise are then ignored",
    )
    by_options = scene.get_default("func")

    def dispatch(args: argparse.Namespace) -> int:
        return _scene_from_scenario(args) if args.scenario else int(by_options(args))

    scene.set_defaults(func=dispatch)


def _tree(args: argparse.Namespace) -> int:
    from behaviors.episodes.episode import tree_statuses
    from behaviors.episodes.render import render_tree
    from behaviors.episodes.session import tree_config
    from behaviors.executive.tree import TreeConfig, build_tree

    config = tree_config(load_scenario(args.scenario)) if args.scenario else TreeConfig()
    nodes = tree_statuses(build_tree(config))
    print(render_tree(nodes, show_status=False, unicode=_unicode(args)))
    return 0


def default_log_path(name: str, seed: int) -> Path:
    """``runs/<scenario>-seed<seed>.jsonl`` (the seed in the file name)."""
    return Path("runs") / f"{name}-seed{seed}.jsonl"


def _run(args: argparse.Namespace) -> int:
    from behaviors.episodes.render import render_step, render_summary
    from behaviors.episodes.session import run_scenario

    overrides: dict[str, Any] = {}
    if args.planner:
        overrides["planner"] = args.planner
    if args.perception:
        overrides["perception"] = args.perception
    if args.seed is not None:
        overrides["seed"] = args.seed
    scenario = load_scenario(args.scenario, overrides)
    log_path = Path(args.log) if args.log else default_log_path(scenario.name, scenario.seed)
    records: list[StepRecord] = []
    unicode = _unicode(args)
    verbose = not (args.quiet or args.json)

    build = _real_builder()
    recording = None
    if args.frames:
        from behaviors.episodes.frames import RecordingBuilder

        build = recording = RecordingBuilder(build, Path(args.frames))

    def on_step(record: StepRecord) -> None:
        records.append(record)
        if recording is not None and recording.recorder is not None:
            recording.recorder.on_step(record)
        if verbose:
            print(render_step(record, unicode=unicode), flush=True)
            print(flush=True)

    log_path.parent.mkdir(parents=True, exist_ok=True)
    started: list[float] = []
    with log_path.open("w", encoding="utf-8") as log:
        summary = run_scenario(
            scenario,
            build,
            log=log,
            on_step=on_step,
            on_start=lambda: started.append(time.perf_counter()),
        )
    # printed, never logged (the log stays reproducible); the pile's build not included
    wall_s = time.perf_counter() - started[0] if started else 0.0
    if recording is not None and recording.recorder is not None:
        sheet = recording.recorder.finish()
        if not args.json:
            print(f"frames: {len(recording.recorder.pictures)} steps and {sheet}")
    if args.belief_png:
        from behaviors.episodes.belief_png import write_belief_png

        write_belief_png(records, Path(args.belief_png))
    if args.json:
        out: dict[str, Any] = dataclasses.asdict(summary)
        out["scenario"] = scenario.name
        out["log"] = str(log_path)
        out["wall_s"] = wall_s
        out["real_time_factor"] = summary.sim_time_s / wall_s if wall_s else None
        print(json.dumps(out, indent=2))
    else:
        print(render_summary(summary))
        if wall_s:
            print(
                f"wall time: {wall_s:.1f} s after the pile was built, "
                f"real-time factor {summary.sim_time_s / wall_s:.2f} (simulated s per wall s)"
            )
        print(f"episode log: {log_path}")
    return 0


def _replay(args: argparse.Namespace) -> int:
    from behaviors.episodes.episode_log import read_log, step_from_line, summary_from_line
    from behaviors.episodes.render import render_step, render_summary

    path = Path(args.log)
    if args.show:
        lines = read_log(path)
        unicode = _unicode(args)
        header = lines[0]
        name = header["scenario"].get("name")
        print(f"episode log {path}: scenario {name}, seed {header['seed']}")
        records = []
        for obj in lines[1:]:
            if obj["type"] == "step":
                records.append(step_from_line(obj))
                print(render_step(records[-1], unicode=unicode))
                print()
            elif obj["type"] == "summary":
                print(render_summary(summary_from_line(obj)))
        if args.belief_png:
            from behaviors.episodes.belief_png import write_belief_png

            write_belief_png(records, Path(args.belief_png))
        return 0
    from behaviors.episodes.replay import replay_check

    result = replay_check(path, _real_builder())
    if result.identical:
        print(f"{path}: replayed identically")
        return 0
    print(f"{path}: differs at {result.first_difference}", file=sys.stderr)
    print(f"  recorded: {result.recorded[:300]}", file=sys.stderr)
    print(f"  re-run:   {result.rerun[:300]}", file=sys.stderr)
    return 1


def register(subparsers: argparse._SubParsersAction[Any]) -> None:
    """Add the executive's subcommands to ``clothsep``."""
    tree = subparsers.add_parser("tree", help="print the executive's behaviour tree")
    tree.add_argument("scenario", nargs="?", help="take timeouts/thresholds from this scenario")
    tree.add_argument("--ascii", action="store_true", help="ASCII symbols only")
    tree.set_defaults(func=_tree)

    run = subparsers.add_parser("run", help="run one clothes-separation episode")
    run.add_argument(
        "scenario", nargs="?", default=str(DEFAULT_SCENARIO), help="scenario YAML file"
    )
    run.add_argument("--planner", choices=PLANNERS, help="override the scenario's planner")
    run.add_argument(
        "--perception",
        choices=PERCEPTION_MODES,
        help="override the scenario's perception mode (project: the project's count; "
        "colour-histogram: the paper's)",
    )
    run.add_argument("--seed", type=int, help="override the scenario's seed")
    run.add_argument("--quiet", action="store_true", help="print only the summary")
    run.add_argument("--json", action="store_true", help="print the summary as JSON")
    run.add_argument("--belief-png", metavar="PATH", help="write the belief evolution as PNG")
    run.add_argument(
        "--frames",
        metavar="DIR",
        help="write the annotated camera picture of every planning step and a contact sheet",
    )
    run.add_argument(
        "--log", metavar="PATH", help="episode log (default runs/<scenario>-seed<seed>.jsonl)"
    )
    run.add_argument("--ascii", action="store_true", help="ASCII symbols only")
    run.set_defaults(func=_run)

    replay = subparsers.add_parser("replay", help="re-run an episode log and check it")
    replay.add_argument("log", help="episode log (JSON lines)")
    replay.add_argument("--show", action="store_true", help="play back without physics")
    replay.add_argument(
        "--belief-png", metavar="PATH", help="with --show: write the belief evolution as PNG"
    )
    replay.add_argument("--ascii", action="store_true", help="ASCII symbols only")
    replay.set_defaults(func=_replay)

    _add_scenario_to_scene(subparsers)


__all__ = ["ExecutiveInputError", "default_log_path", "register"]
