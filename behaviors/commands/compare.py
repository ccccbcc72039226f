"""``clothsep compare A B``: two batches on the same seeds, pile by pile."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from behaviors.errors import ExecutiveInputError


def register(subparsers: argparse._SubParsersAction[Any]) -> None:
    """Add ``compare``."""
    p = subparsers.add_parser(
        "compare",
        help="compare two batches on the seeds both ran: who separated which pile, exact sign test",
    )
    for name in ("a", "b"):
        p.add_argument(
            name,
            type=Path,
            metavar=name.upper(),
            help="an experiment's --out, or its episodes.jsonl alone (one scenario)",
        )
    p.add_argument("--json", action="store_true", help="print the comparison as JSON")
    p.set_defaults(func=_compare)


def _compare(args: argparse.Namespace) -> int:
    from behaviors.lab.paired import compare, render_text, to_json
    from behaviors.lab.summaries import read_rows

    sources = tuple(str(p if p.is_file() else p / "episodes.jsonl") for p in (args.a, args.b))
    try:
        comparison = compare(read_rows(args.a), read_rows(args.b), (sources[0], sources[1]))
    except ValueError as error:
        raise ExecutiveInputError(str(error)) from None
    print(to_json(comparison) if args.json else render_text(comparison), end="")
    return 0
