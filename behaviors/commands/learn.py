"""``clothsep learn``: add what episode and calibration logs attest to a statistics file.

The work is in :mod:`behaviors.lab.learner`; it is imported when the command
runs, so the command line starts without numpy, yaml or the planning package.
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any


def register(subparsers: argparse._SubParsersAction[Any]) -> None:
    """Add ``learn``."""
    p = subparsers.add_parser(
        "learn",
        help="add the grasp outcomes and observations of episode/calibration logs to a "
        "statistics file (a Dirichlet posterior)",
    )
    p.add_argument(
        "logs",
        nargs="+",
        type=Path,
        metavar="LOG_OR_DIR",
        help="episode logs, calibration trial logs, or folders holding them (*.jsonl)",
    )
    p.add_argument(
        "--base", type=Path, required=True, help="statistics file (units: counts) to add to"
    )
    p.add_argument("-o", "--out", type=Path, required=True, help="the learned statistics file")
    p.add_argument(
        "--prior-weight",
        type=int,
        metavar="N",
        help="a base table in percent or probabilities counts as N trials per row "
        "(without it such a base is refused)",
    )
    p.set_defaults(func=_learn)


def _learn(args: argparse.Namespace) -> int:
    from behaviors.lab.learner import learn, report

    print(report(learn(args.logs, args.base, args.out, args.prior_weight)))
    return 0
