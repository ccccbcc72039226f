"""Reading ``pomdpsol``'s bounds from its output (captured from real runs)."""

from __future__ import annotations

from pathlib import Path

import pytest

from planning.errors import PlanningInputError
from planning.pomdpsol_output import PomdpsolRow, parse_pomdpsol_output

DATA = Path(__file__).parent / "data"


def test_tiger_run_to_precision() -> None:
    report = parse_pomdpsol_output((DATA / "pomdpsol-tiger.txt").read_text())
    assert report.finished and report.reason == "target precision reached"
    assert report.load_seconds == 0.0 and report.init_seconds == 0.0
    assert len(report.rows) == 21  # 20 progress rows and the final one
    assert report.rows[0] == PomdpsolRow(0.0, 0, 0, -20.0, 92.8206, 112.821, 3, 1)
    assert report.final == PomdpsolRow(0.0, 33, 936, 19.3711, 19.3721, 0.000976551, 5, 21)
    assert report.final.gap == 0.000976551


def test_hallway_run_cut_by_its_timeout() -> None:
    report = parse_pomdpsol_output((DATA / "pomdpsol-hallway-timeout.txt").read_text())
    assert report.reason == "Preset timeout reached"
    assert report.init_seconds == 0.05
    final = report.final
    assert (final.seconds, final.trials, final.backups) == (2.12, 48, 1411)
    assert (final.lower, final.upper, final.gap, final.alphas) == (0.938482, 1.22207, 0.283583, 384)
    # the last progress row holds the same bounds, with the vectors before the final prune
    assert report.rows[-2].alphas == 390 and report.rows[-2].gap == final.gap


def test_output_with_no_table_is_refused_naming_the_source() -> None:
    with pytest.raises(PlanningInputError, match=r"pomdpsol on Tiger.pomdp: no progress-table row"):
        parse_pomdpsol_output(
            "Loading the model ...\nSegmentation fault\n", "pomdpsol on Tiger.pomdp"
        )
