"""``clothsep report``: Table III, Fig. 4 and one contact sheet per outcome kind of batches."""

from __future__ import annotations

import argparse
import os
from pathlib import Path
from typing import Any

from behaviors.errors import ExecutiveInputError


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
        "Fig. 4 only); several: one table, e.g. one per row; or a sweep's sweep.jsonl "
        "(clothsep sweep): its figure and table",
    )
    p.add_argument("-o", "--out", type=Path, required=True, metavar="REPORT_DIR")
    p.add_argument(
        "--workers", type=int, default=os.cpu_count() or 1, help="replays at a time (sheets)"
    )
    p.add_argument("--no-sheets", action="store_true", help="skip the replays (no contact sheets)")
    p.set_defaults(func=_report)


def _report(args: argparse.Namespace) -> int:
    from behaviors.lab import sweep
    from behaviors.lab.report import write_report

    sweeps = [path for path in args.results if sweep.is_summary(path)]
    if sweeps:
        if len(sweeps) < len(args.results):
            raise ExecutiveInputError(
                "report: RESULTS: expected sweep summaries or experiments, not both"
            )
        for path in sweeps:
            for written_path in _sweep_report(path, args.out):
                print(written_path)
        return 0
    written = write_report(args.results, args.out, args.workers, sheets=not args.no_sheets)
    for path in written:
        print(path)
    return 0


def _sweep_report(path: Path, out: Path) -> list[Path]:
    """The sweep's figure (``<name>.png``) and table (``<name>.md``) in ``out``."""
    from behaviors.lab import sweep
    from perception.files import write_text_atomic

    header, rows = sweep.read_summary(path)
    if not rows:
        raise ExecutiveInputError(f"{path}: rows: expected at least one finished batch, found none")
    figure, table = out / f"{header['sweep']}.png", out / f"{header['sweep']}.md"
    out.mkdir(parents=True, exist_ok=True)
    sweep.write_figure(header, rows, figure)
    write_text_atomic(table, sweep.markdown_table(header, rows))
    return [figure, table]
