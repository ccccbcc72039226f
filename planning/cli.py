"""Subcommands contributed by ``planning``: ``clothsep model check|export|synthetic|widen``."""

from __future__ import annotations

import argparse
import json
from typing import Any


def _check(args: argparse.Namespace) -> int:
    from planning.loading import load_clothes_or_none, load_model
    from planning.model_summary import FEW, more_hidden, render_text, summary

    clothes = load_clothes_or_none(args.file)
    model = clothes.pomdp if clothes is not None else load_model(args.file)
    info = summary(model, args.file)
    info["kind"] = "statistics" if clothes is not None else "pomdp"
    if clothes is not None:
        info["action_names"] = list(model.actions)
        info["count_cap"] = clothes.buckets.cap
        info["more_than_cap"] = {str(m): p for m, p in clothes.more_than_cap}
    if args.json:
        print(json.dumps(info, indent=2))
        return 0
    print(f"{args.file}: valid {info['kind']} model")
    print(f"  states        {info['states']}")
    print(f"  actions       {info['actions']}")
    print(f"  observations  {info['observations']}")
    print(f"  discount      {info['discount']:g}")
    if clothes is not None:
        labels = clothes.buckets.labels
        print(f"  count cap     {clothes.buckets.cap} (buckets {', '.join(labels)})")
    terminal = info["terminal_states"]
    shown = terminal if args.all else terminal[:FEW]
    more = f", … {len(terminal) - len(shown)} more" if len(shown) < len(terminal) else ""
    print(f"  terminal      {', '.join(shown) or 'none'}{more}")
    print(f"  digest        {info['digest'][:16]}")
    for line in render_text(model, every=args.all):
        print(line)
    if not args.all and (more_hidden(model) or more):
        print(f"  (the first {FEW} of each; --all prints every entry)")
    return 0


def _export(args: argparse.Namespace) -> int:
    from planning.cassandra import write_pomdp
    from planning.loading import load_model

    model = load_model(args.file)
    write_pomdp(model, args.output)
    print(f"{args.file}: wrote {args.output} ({model.n_states} states, {model.n_actions} actions)")
    return 0


def _synthetic(args: argparse.Namespace) -> int:
    import yaml

    from planning.errors import PlanningInputError
    from planning.files import write_text_atomic
    from planning.statistics import MAX_COUNT_CAP
    from planning.synthetic import synthetic_statistics

    if not 1 <= args.count_cap <= MAX_COUNT_CAP:
        raise PlanningInputError(
            f"model synthetic: --count-cap: expected 1 to {MAX_COUNT_CAP}, got {args.count_cap}"
        )
    data = synthetic_statistics(args.count_cap)
    header = (
        "# Rule-made tables (planning/synthetic.py), not measurements: a base whose\n"
        "# count cap, actions and settings `clothsep calibrate --base` keeps.\n"
    )
    write_text_atomic(args.output, header + yaml.safe_dump(data, sort_keys=False))
    size = args.count_cap + 2
    print(
        f"wrote {args.output}: count cap {args.count_cap}, "
        f"{size * size} states, {len(data['grasp'])} grasp tables"
    )
    return 0


def _widen(args: argparse.Namespace) -> int:
    import yaml

    from planning.files import write_text_atomic
    from planning.statistics import parse_statistics
    from planning.widen import widen_statistics

    data = widen_statistics(args.file, args.count_cap)
    parse_statistics(data, args.output)  # the widened file must build, before it is written
    header = (
        "# Widened by `clothsep model widen` (planning/widen.py): rows past the source's\n"
        "# count cap repeat its top row, an assumption, not a measurement: a prior\n"
        "# for `clothsep learn --prior-weight N`.\n"
    )
    write_text_atomic(args.output, header + yaml.safe_dump(data, sort_keys=False))
    size = args.count_cap + 2
    print(f"wrote {args.output}: count cap {args.count_cap}, {size * size} states")
    return 0


def register(subparsers: argparse._SubParsersAction[Any]) -> None:
    """Add ``model check|export|synthetic|widen`` to ``clothsep``."""
    model = subparsers.add_parser(
        "model", help="check or export a model (statistics file or .pomdp)"
    )
    sub = model.add_subparsers(dest="model_command", required=True, metavar="ACTION")
    check = sub.add_parser("check", help="validate a model file and print a summary")
    check.add_argument("file", help="a statistics file (.yaml/.json) or a .pomdp file")
    check.add_argument(
        "--json",
        action="store_true",
        help="print the summary as JSON (sizes, the whole start belief, no table entries)",
    )
    check.add_argument(
        "--all",
        action="store_true",
        help="print every non-zero entry of the start belief and of each table, one per line "
        "(default: the first few of each)",
    )
    check.set_defaults(func=_check)
    export = sub.add_parser("export", help="write a model in Cassandra's .pomdp format")
    export.add_argument("file", help="a statistics file (.yaml/.json) or a .pomdp file")
    export.add_argument("-o", "--output", required=True, help="the .pomdp file to write")
    export.set_defaults(func=_export)
    synthetic = sub.add_parser(
        "synthetic",
        help="write a rule-made statistics file of any count cap (a calibration base)",
    )
    synthetic.add_argument(
        "--count-cap", type=int, required=True, help="K: counts 0..K and >K per area"
    )
    synthetic.add_argument("-o", "--output", required=True, help="the statistics file to write")
    synthetic.set_defaults(func=_synthetic)
    widen = sub.add_parser(
        "widen",
        help="write a statistics file at a larger count cap (its top row repeated past it)",
    )
    widen.add_argument("file", help="the statistics file to widen")
    widen.add_argument(
        "--count-cap", type=int, required=True, help="K: counts 0..K and >K per area"
    )
    widen.add_argument("-o", "--output", required=True, help="the statistics file to write")
    widen.set_defaults(func=_widen)
