"""``clothsep report``: Table III, Fig. 4 and one contact sheet per outcome kind of batches."""

from __future__ import annotations

import argparse
import os
from pathlib import Path
from typing import Any


def register(subparsers: argparse._SubParsersAction[Any]) -> None:
    """Add ``report``."""
    p = subparsers.add_parser(
        "report",
        help="write an experiment's report: Table III (Markdown), Fig. 4, contact sheets",
    )
    p.add_argument(
        "results",
        type=Path,
        nargs="+",
        metavar="RESULTS",
        help="an experiment's --out, or a batch's episodes.jsonl alone (Table III and "
        "Fig. 4 only); several: one table, e.g. one per row",
    )
    p.add_argument("-o", "--out", type=Path, required=True, metavar="REPORT_DIR")
    p.add_argument(
        "--workers", type=int, default=os.cpu_count() or 1, help="replays at a time (sheets)"
    )
    p.add_argument("--no-sheets", action="store_true", help="skip the replays (no contact sheets)")
    p.set_defaults(func=_report)


def _report(args: argparse.Namespace) -> int:
    from behaviors.lab.report import write_report

    written = write_report(args.results, args.out, args.workers, sheets=not args.no_sheets)
    for path in written:
        print(path)
    return 0
