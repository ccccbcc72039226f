"""``clothsep calibrate``: measure the grasp and observation tables in the twin.

Writes a statistics file (``models/twin.yaml`` by default) that ``clothsep
model check`` and ``clothsep solve`` read like ``models/paper.yaml``, and a
trial log (JSON lines, one per trial in trial order, flushed as it goes).
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from behaviors.episodes.scenario import PROJECT_ROOT, SCENARIO_DIR
from behaviors.errors import ExecutiveInputError
from behaviors.lab.batch import add_batch_options
from behaviors.lab.grasp_overrides import parse_grasp_overrides

if TYPE_CHECKING:  # the handler imports the twin-facing parts when it runs
    from behaviors.lab.calibration import TrialResult
    from behaviors.lab.calibration_tables import CountTables


LOG_FORMAT = "clothsep-calibration/1"

MODELLING_CHOICES = """\
Grasp and observation tables measured in the twin by `clothsep calibrate`
(behaviors/lab/calibration.py): per trial a pile, one frame through the real
perception, one action of the trial's kind (grasp, lift, leave on the other
area or in the basket, settle); garments taken = garments that left the
grasped area (ground truth).  Half the trials
grasp a fresh pile on the right area, half a pile the robot has made (carried
to the left area by deep grasps first; its row is the garments the left area
then holds).  A failed or refused grasp takes 0.  Modelling choices:
- a grasp kind's table is used for both directions (the scene is
  mirror-symmetric about the border between the areas);
- the observation table is shared by both areas: every trial adds one sample
  per area (garments there, ground truth, against garments seen there);
- >{cap} rows alternate {over} and {over_two} garments; piles of 2 or more alternate partial
  and total occlusion.{observed}
Counts (units: counts) are smoothed by the planning package (alpha below)."""


def register(subparsers: argparse._SubParsersAction[Any]) -> None:
    """Add ``calibrate``."""
    p = subparsers.add_parser(
        "calibrate",
        help="measure the grasp and observation tables in the twin (writes a statistics file)",
    )
    p.add_argument("--trials", type=int, default=10, help="trials per (grasp kind, present) cell")
    add_batch_options(p)
    p.add_argument("--seed", type=int, default=1, help="the calibration's one seed")
    p.add_argument(
        "--base",
        type=Path,
        default=PROJECT_ROOT / "models" / "paper.yaml",
        help="statistics file whose actions and settings the result keeps",
    )
    p.add_argument(
        "--garments",
        type=Path,
        default=SCENARIO_DIR / "paper-5-partial.yaml",
        help="scenario whose garments (and camera noise) the piles are drawn from "
        "(not used with --world)",
    )
    p.add_argument(
        "--world",
        choices=("laundry", "clean"),
        help="draw every pile in this named world (its garments, grasps and camera, "
        "twin/world.py), as its episodes do; count each frame with both perception modes",
    )
    p.add_argument(
        "--grasps",
        metavar="FIELD=VALUE,...",
        help="with --world: override the world's grasp settings (twin/grasp_physics.py), "
        "as a scenario's grasps: mapping does, e.g. remove_below_m=0.02",
    )
    p.add_argument(
        "--frames",
        type=Path,
        metavar="DIR",
        help="keep every trial's frame in DIR (trial-NNNN.npz), to count again later",
    )
    p.add_argument(
        "--recount",
        action="store_true",
        help="run no trial: count the frames a finished calibration kept (--frames, --log) "
        "again with today's perception, and write the statistics files from those counts "
        "(a trial whose frame was not kept gives its grasp outcome and no observation)",
    )
    p.add_argument(
        "--recounted-log",
        type=Path,
        metavar="FILE",
        help="with --recount: write the recounted trials to FILE, a trial log --add reads",
    )
    p.add_argument(
        "--histogram-out",
        type=Path,
        metavar="FILE",
        help="with --world: also write the statistics file whose observation table is the "
        "paper's colour-histogram count of the same frames",
    )
    p.add_argument(
        "--kinds",
        nargs="+",
        metavar="KIND",
        help="only these grasp kinds (the statistics file is written when --add's logs "
        "hold the others)",
    )
    p.add_argument(
        "--rows",
        nargs="+",
        metavar="ROW",
        help="only these present rows (1..K, or >K written gtK), e.g. the ones --add's logs lack",
    )
    p.add_argument(
        "--out", type=Path, default=PROJECT_ROOT / "models" / "twin.yaml", help="statistics file"
    )
    p.add_argument(
        "--observe-occlusion",
        choices=("partial", "total"),
        help="count only the trials of piles built in this occlusion mode (and those of "
        "fewer than two garments) in the observation table: a model for piles of that "
        "kind; the grasp tables count every trial",
    )
    p.add_argument(
        "--grasp-piles",
        choices=("fresh", "handled"),
        help="count only the trials on this kind of pile (fresh, or made by the robot's "
        "moves) in the grasp tables: a model for the piles an episode grasps after its "
        "first move; the observation table counts every pile",
    )
    p.add_argument("--log", type=Path, help="trial log (default runs/calibration-seed<seed>.jsonl)")
    p.add_argument(
        "--add",
        type=Path,
        nargs="+",
        default=[],
        metavar="LOG",
        help="trial logs of earlier calibrations whose trials count too (same base actions)",
    )
    p.add_argument(
        "--resume",
        action="store_true",
        help="keep the trials already in --log (same seed and settings) and run the rest",
    )
    p.add_argument(
        "--estimate",
        action="store_true",
        help="print the calibration's expected wall time on --workers from a few probe "
        "trials across its plan, and run nothing else",
    )
    p.add_argument(
        "--probes",
        type=int,
        metavar="N",
        help="with --estimate: probe trials (default: 2 per worker)",
    )
    p.add_argument("--json", action="store_true", help="with --estimate: print it as JSON")
    p.add_argument("--quiet", action="store_true", help="no line per trial, no progress")
    p.set_defaults(func=_calibrate)


def _resumable(path: Path, header: dict[str, Any]) -> list[TrialResult]:
    """The trials already in ``path`` (in trial order) if it was written with ``header``.

    Raises:
        ExecutiveInputError: the log belongs to another calibration.
    """
    import json

    first = path.read_text(encoding="utf-8").split("\n", 1)[0]
    try:
        found = json.loads(first)
    except json.JSONDecodeError:
        found = None
    if found != header:
        raise ExecutiveInputError(
            f"{path}: header: expected this calibration's (seed, trials, kinds, garments, "
            "base, version); found another's (use another --log, or drop --resume)"
        )
    try:
        trials = read_trial_log(path)
    except ExecutiveInputError:  # a torn last line: keep the whole lines before it
        text = path.read_text(encoding="utf-8")
        path.write_text(text[: text.rstrip("\n").rfind("\n") + 1], encoding="utf-8")
        trials = read_trial_log(path)
    if any(t.index != i for i, t in enumerate(trials)):
        raise ExecutiveInputError(f"{path}: trials: expected them in trial order")
    return trials


def read_trial_log(path: Path) -> list[TrialResult]:
    """The trials of a calibration trial log (``--log`` of an earlier run).

    Raises:
        ExecutiveInputError: the file is missing or is not a calibration trial log.
    """
    import json

    from behaviors.lab.calibration import TrialResult

    try:
        lines = path.read_text(encoding="utf-8").splitlines()
    except OSError as error:
        raise ExecutiveInputError(f"{path}: expected a calibration trial log: {error}") from error
    fields = set(TrialResult.__dataclass_fields__)
    results = []
    for number, line in enumerate(lines, start=1):
        try:
            obj = json.loads(line)
        except json.JSONDecodeError as error:
            raise ExecutiveInputError(f"{path}: line {number}: expected JSON: {error}") from error
        if number == 1 and obj.get("format") != LOG_FORMAT:
            raise ExecutiveInputError(f"{path}: format: expected {LOG_FORMAT!r}")
        if obj.get("type") == "trial":
            results.append(TrialResult(**{k: v for k, v in obj.items() if k in fields}))
    return results


def parse_rows(values: Sequence[str], cap: int) -> list[int]:
    """``--rows`` as present buckets ``1 .. cap + 1`` (``">K"`` or ``"gtK"`` is ``cap + 1``).

    Raises:
        ExecutiveInputError: a value that names no row of a model with count cap ``cap``.
    """
    rows: list[int] = []
    for value in values:
        if value in (f">{cap}", f"gt{cap}"):
            rows.append(cap + 1)
        elif value.isdigit() and 1 <= int(value) <= cap:
            rows.append(int(value))
        else:
            raise ExecutiveInputError(
                f"calibrate: --rows: expected present rows 1..{cap} or gt{cap} of the base's "
                f"count cap {cap}, found {value!r}"
            )
    return sorted(set(rows))


def _missing_rows(tables: CountTables, cap: int) -> list[str]:
    """``kind: row`` for every grasp row no trial measured (rows 1..K, >K)."""
    from planning.buckets import CountBuckets

    labels = CountBuckets(cap).labels
    return [
        f"{kind} {labels[row]}"
        for kind, table in tables.grasp.items()
        for row in range(1, cap + 2)
        if int(table[row].sum()) == 0
    ]


def _ends_with_summary(path: Path) -> bool:
    import json

    last = path.read_text(encoding="utf-8").rstrip("\n").rsplit("\n", 1)[-1]
    return bool(json.loads(last).get("type") == "summary")


def _trial_line(result: TrialResult) -> str:
    taken = "discarded" if result.taken is None else f"took {result.taken}"
    seen = f"seen L={result.seen_left} R={result.seen_right}"
    note = f" ({result.note})" if result.note else ""
    pile = "handled" if result.handled else "fresh"
    head = (
        f"trial {result.index:4d} {result.kind:<24} {pile:<7} {result.area:<5} "
        f"present {result.present}"
    )
    return f"{head}: {seen}, {taken}{note}"


def _run_trials(
    args: argparse.Namespace,
    header: dict[str, Any],
    specs: list[Any],
    log_path: Path,
    kinds: Sequence[Any],
    model: Any,
) -> list[TrialResult]:
    """Run the trials not yet in the log (all, without ``--resume``), writing each to it in
    trial order; every trial's result, in trial order."""
    from behaviors.episodes.episode_log import EpisodeLogWriter
    from behaviors.lab.batch import run_batch
    from behaviors.lab.calibration import run_trial
    from behaviors.lab.calibration_tables import count
    from behaviors.lab.progress import Progress

    kept = _resumable(log_path, header) if args.resume and log_path.is_file() else []
    results: dict[int, TrialResult] = dict(enumerate(kept))
    next_to_write = len(kept)  # a resumed log holds these already: append the rest
    progress = Progress(len(specs), quiet=args.quiet, counted="", unit="trials")
    progress.resumed(True for _ in kept)
    summary_written = bool(kept) and _ends_with_summary(log_path)
    with log_path.open("a" if kept else "w", encoding="utf-8") as stream:
        log = EpisodeLogWriter(stream)
        if not kept:
            log.write(header)

        def write_ready() -> None:
            nonlocal next_to_write
            while next_to_write in results:  # the log keeps trial order, whatever finishes first
                log.write({"type": "trial", **results[next_to_write].to_dict()})
                next_to_write += 1

        def on_result(position: int, result: TrialResult) -> None:
            results[len(kept) + position] = result
            if not args.quiet:
                print(_trial_line(result), flush=True)
            progress.finished()
            write_ready()

        write_ready()
        run_batch(
            run_trial,
            specs[len(kept) :],
            workers=args.workers,
            on_result=on_result,
            cluster=args.cluster,
        )
        ordered = [results[i] for i in range(len(specs))]
        own = count(ordered, [k.name for k in kinds], model.buckets)
        if not summary_written:
            log.write({"type": "summary", "used": own.used, "discarded": own.discarded})
    return ordered


def _estimate(
    args: argparse.Namespace, header: dict[str, Any], specs: list[Any], log_path: Path
) -> int:
    from behaviors.lab.estimate import estimate_trials, printed

    kept = _resumable(log_path, header) if args.resume and log_path.is_file() else []
    probes = args.probes if args.probes is not None else 2 * args.workers
    estimate = estimate_trials(specs[len(kept) :], len(kept), args.workers, probes)
    print(printed([estimate], args.workers, args.json))
    return 0


def _write_trial_log(path: Path, header: dict[str, Any], trials: Sequence[TrialResult]) -> None:
    """``trials`` as a trial log (header, trials, summary), written atomically."""
    import io

    from behaviors.episodes.episode_log import EpisodeLogWriter
    from perception.files import write_text_atomic

    text = io.StringIO()
    log = EpisodeLogWriter(text)
    log.write(header)
    for trial in trials:
        log.write({"type": "trial", **trial.to_dict()})
    used = sum(1 for t in trials if t.taken is not None)
    log.write({"type": "summary", "used": used, "discarded": len(trials) - used})
    write_text_atomic(path, text.getvalue())


def _recounted(
    log_path: Path, header: dict[str, Any], frames: Path, planned: int
) -> list[TrialResult]:
    """The finished calibration's trials (``log_path``, written with ``header``), each
    frame kept in ``frames`` counted again by every perception mode.

    Raises:
        ExecutiveInputError: the log is another calibration's or unfinished, ``frames``
            holds none of its frames (a wrong folder), or a frame file is no frame.
    """
    from behaviors.lab.calibration import frame_file, recount
    from perception.errors import PerceptionInputError

    if not log_path.is_file():
        raise ExecutiveInputError(f"{log_path}: expected the calibration's trial log")
    trials = _resumable(log_path, header)
    if len(trials) != planned:
        raise ExecutiveInputError(
            f"{log_path}: trials: expected all {planned} of the calibration, found {len(trials)}"
        )
    if not any(frame_file(frames, t.index).is_file() for t in trials if t.taken is not None):
        raise ExecutiveInputError(
            f"{frames}: expected the frames the calibration kept (trial-NNNN.npz), "
            f"found none of its {len(trials)} trials'"
        )
    try:
        return [recount(t, frames) for t in trials]
    except PerceptionInputError as bad:
        raise ExecutiveInputError(f"{bad} (--frames: the folder the calibration kept)") from None


def _calibrate(args: argparse.Namespace) -> int:
    import yaml

    from behaviors.episodes.episode_log import file_sha256, package_version
    from behaviors.episodes.scenario import load_scenario
    from behaviors.lab.calibration import grasp_kinds, plan_trials
    from behaviors.lab.calibration_tables import count, statistics_document, write_statistics
    from planning.clothes import load_clothes_model

    if args.trials < 1:
        raise ExecutiveInputError(f"calibrate: --trials: expected >= 1, found {args.trials}")
    if args.workers < 1:
        raise ExecutiveInputError(f"calibrate: --workers: expected >= 1, found {args.workers}")
    model = load_clothes_model(args.base)
    kinds = every_kind = grasp_kinds(model.actions)
    if args.kinds:
        known = {k.name for k in kinds}
        unknown = [k for k in args.kinds if k not in known]
        if unknown:
            raise ExecutiveInputError(
                f"calibrate: --kinds: expected some of {sorted(known)}, found {unknown}"
            )
        kinds = tuple(k for k in kinds if k.name in args.kinds)
    if args.histogram_out and not args.world:
        raise ExecutiveInputError("calibrate: --histogram-out: expected --world as well")
    if args.grasps and not args.world:
        raise ExecutiveInputError("calibrate: --grasps: expected --world as well")
    grasps = parse_grasp_overrides(args.grasps, "calibrate: --grasps")
    if args.recount and not (args.frames and args.log and args.world):
        raise ExecutiveInputError(
            "calibrate: --recount: expected --world, --frames and --log of the calibration"
        )
    if (args.probes is not None or args.json) and not args.estimate:
        raise ExecutiveInputError("calibrate: --probes, --json: expected --estimate as well")
    if args.estimate and (args.cluster or args.recount):
        raise ExecutiveInputError(
            "calibrate: --estimate: expected trials on the local pool (not --cluster, "
            "not --recount)"
        )
    if args.probes is not None and args.probes < 1:
        raise ExecutiveInputError(f"calibrate: --probes: expected >= 1, found {args.probes}")
    if args.recounted_log and not args.recount:
        raise ExecutiveInputError("calibrate: --recounted-log: expected --recount as well")
    scenario = load_scenario(args.garments)
    pool = () if args.world else scenario.garments
    cap = model.buckets.cap
    if not args.world and len(pool) < cap + 1:
        raise ExecutiveInputError(
            f"{args.garments}: garments: expected at least {cap + 1} for the >{cap} rows, "
            f"found {len(pool)}"
        )
    rows = parse_rows(args.rows, cap) if args.rows else None
    specs = plan_trials(
        kinds,
        args.trials,
        pool,
        args.seed,
        scenario.camera_noise.depth_std_m,
        buckets=model.buckets,
        rows=rows,
        world=args.world or "",
        grasps=grasps,
    )
    if args.frames:
        specs = [dataclasses.replace(s, frames=str(args.frames)) for s in specs]
    log_path = args.log or Path("runs") / f"calibration-seed{args.seed}.jsonl"
    log_path.parent.mkdir(parents=True, exist_ok=True)
    header = {
        "type": "header",
        "format": LOG_FORMAT,
        "package_version": package_version(),
        "seed": args.seed,
        "trials_per_cell": args.trials,
        "kinds": [k.name for k in kinds],
        "garments": [[g.width_m, g.length_m, list(g.colour)] for g in pool],
        "base_sha256": file_sha256(args.base),
    }
    if args.world:
        header["world"] = args.world
    if grasps:
        header["grasps"] = dict(sorted(grasps.items()))
    if rows is not None:
        header["rows"] = rows
    if args.estimate:
        return _estimate(args, header, specs, log_path)
    if args.recount:
        ordered = _recounted(log_path, header, args.frames, len(specs))
        unseen = sum(1 for t in ordered if t.taken is not None and t.seen_left < 0)
        if unseen:
            print(
                f"{unseen} trials of {log_path} had no kept frame: their grasp outcomes "
                "count, their observations do not"
            )
        if args.recounted_log:
            _write_trial_log(args.recounted_log, header, ordered)
    else:
        ordered = _run_trials(args, header, specs, log_path, kinds, model)
    earlier = [r for path in args.add for r in read_trial_log(path)]
    names = [k.name for k in every_kind]
    foreign = sorted({r.kind for r in earlier} - set(names))
    if foreign:
        raise ExecutiveInputError(
            f"calibrate: --add: expected trials of {Path(args.base).name}'s grasp kinds, "
            f"found {', '.join(foreign)}"
        )
    lacking = sorted(set(names) - {k.name for k in kinds} - {r.kind for r in earlier})
    if lacking:
        print(
            f"measured {len(kinds)} of {len(names)} grasp kinds: no statistics file written "
            f"(it needs every kind; --add the logs of {', '.join(lacking)}); trials in {log_path}"
        )
        return 0
    tables = count([*earlier, *ordered], names, model.buckets)
    missing = _missing_rows(tables, cap) if rows is not None else []
    if missing:
        more = f" and {len(missing) - 4} more" if len(missing) > 4 else ""
        shown = ", ".join(missing[:4]) + more
        print(
            f"no trial of {shown}: no statistics file written (every row needs trials; "
            f"--add the logs that hold them); trials in {log_path}"
        )
        return 0
    base = yaml.safe_load(Path(args.base).read_text(encoding="utf-8"))
    added = "".join(
        f"; plus the {sum(1 for _ in read_trial_log(p))} trials of {p.name} "
        f"(sha256 {(file_sha256(p) or '')[:16]})"
        for p in args.add
    )
    where = f"world {args.world}" if args.world else f"garments from {args.garments.name}"
    if grasps:
        where += " with grasps " + ", ".join(f"{k}={v}" for k, v in sorted(grasps.items()))
    outputs = [(args.out, "", "the project's perception" if args.world else "")]
    if args.histogram_out:
        outputs.append((args.histogram_out, "colour-histogram", "the colour-histogram count"))
    occlusion, piles = args.observe_occlusion or "", args.grasp_piles or ""
    for out, mode, counted in outputs:
        try:
            tables = count([*earlier, *ordered], names, model.buckets, mode, occlusion, piles)
        except KeyError as missing:
            raise ExecutiveInputError(
                f"calibrate: --add: expected trials counted by {missing} (a --world "
                "calibration's log); found trials without it"
            ) from None
        seen_by = f", frames counted by {counted}" if counted else ""
        if occlusion:
            seen_by += f", the observation table from {occlusion}-occlusion piles only"
        if piles:
            seen_by += f", the grasp tables from {piles} piles only"
        if args.recount:
            observed = sum(
                1 for t in [*earlier, *ordered] if t.taken is not None and t.seen_left >= 0
            )
            seen_by += (
                f" (recounted: the observation table from the {observed} trials whose frame "
                "was kept)"
            )
        provenance = (
            f"Measured in the twin (clothsep {package_version()}): {tables.used} trials used, "
            f"{tables.discarded} discarded, {args.trials} per cell, seed {args.seed}{added}, "
            f"{where}{seen_by}; actions and settings from {Path(args.base).name}."
        )
        name = f"twin-{args.world}-seed{args.seed}" if args.world else f"twin-seed{args.seed}"
        name += "".join(f"-{only}" for only in (occlusion, piles) if only)
        doc = statistics_document(
            tables,
            model.actions,
            base,
            name=name + ("-histogram" if mode else ""),
            provenance=provenance,
        )
        matched = (
            f"\n- the observation table counts only the {occlusion}-occlusion piles and\n"
            "  those of fewer than two garments."
            if occlusion
            else ""
        )
        if piles:
            matched += f"\n- the grasp tables count only the trials on {piles} piles."
        choices = MODELLING_CHOICES.format(
            cap=cap, over=cap + 1, over_two=cap + 2, observed=matched
        )
        write_statistics(out, doc, choices)
        load_clothes_model(out)  # the planning package's own checks
        print(
            f"{tables.used} trials used, {tables.discarded} discarded; wrote {out} "
            f"(trials in {log_path})",
            file=sys.stdout,
        )
    return 0
