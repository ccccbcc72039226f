"""``clothsep bench solver --peer``: a bad peer, and a whole run against a fake ``pomdpsol``."""

from __future__ import annotations

import json
import stat
import sys
from pathlib import Path

import pytest

from behaviors.cli import main

DATA = Path(__file__).parent / "data"


@pytest.fixture
def fake_peer(tmp_path: Path) -> Path:
    """An executable that runs ``data/fake_pomdpsol.py`` (prints a real Tiger run's output)."""
    path = tmp_path / "fake-pomdpsol"
    path.write_text(f'#!/bin/sh\nexec "{sys.executable}" "{DATA / "fake_pomdpsol.py"}" "$@"\n')
    path.chmod(path.stat().st_mode | stat.S_IXUSR)
    return path


def _not_executable(tmp_path: Path) -> str:
    path = tmp_path / "pomdpsol"
    path.write_text("not a program\n")
    return str(path)


@pytest.mark.parametrize(
    "peer",
    [
        lambda tmp: str(tmp / "missing" / "pomdpsol"),
        _not_executable,
        lambda tmp: str(tmp),
        lambda tmp: "no-such-program-on-path",
    ],
    ids=["missing", "not-executable", "a-directory", "not-on-path"],
)
def test_a_peer_that_is_not_an_executable_is_one_line_exit_2(
    peer, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    given = peer(tmp_path)
    assert main(["bench", "solver", "--peer", given, "--only", "tiger", "--repeats", "1"]) == 2
    captured = capsys.readouterr()
    assert captured.err == (
        f"clothsep: error: bench solver: --peer: {given}: not an executable file "
        "(expected C++ SARSOP's pomdpsol, built from its sources: docs/planning.md)\n"
    )
    assert captured.out == ""


def test_peer_belongs_to_the_solver_bench(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["bench", "planning", "--peer", "pomdpsol"]) == 2
    assert "bench planning: --peer: only for bench solver" in capsys.readouterr().err


def test_an_unknown_model_is_refused(fake_peer: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["bench", "solver", "--peer", str(fake_peer), "--only", "bogus"]) == 2
    assert "--only: bogus: expected one of tiger, hallway, hallway2, tagavoid, paper, k8, k10" in (
        capsys.readouterr().err
    )


def test_tiger_against_a_fake_peer_end_to_end(
    fake_peer: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    argv = ["bench", "solver", "--peer", str(fake_peer), "--only", "tiger", "--budgets", "1"]
    assert main([*argv, "--repeats", "1", "--json"]) == 0
    figures = json.loads(capsys.readouterr().out)
    assert figures["peer"] == "fake-pomdpsol" and figures["budgets_s"] == [1.0]
    assert figures["skipped"] == []
    (row,) = figures["rows"]
    assert (row["model"], row["states"], row["budget_s"]) == ("Tiger.pomdp", 2, 1.0)
    peer, ours = row["pomdpsol"], row["ours"]
    assert (peer["lower"], peer["upper"], peer["gap"]) == (19.3711, 19.3721, 0.000976551)
    assert ours["lower"] <= 19.3719 and ours["upper"] >= 19.3714  # Tiger's value is ≈ 19.37
    assert ours["gap"] == pytest.approx(ours["upper"] - ours["lower"])
    assert row["gap_ratio"] == pytest.approx(ours["gap"] / peer["gap"])
    assert row["ours_ahead"] == (ours["gap"] <= peer["gap"])
    assert ours["peak_mb"] > 0 and peer["peak_mb"] > 0
    assert len(ours["runs"]) == len(peer["runs"]) == 1


def test_the_text_table_names_the_model_and_both_tools(
    fake_peer: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    argv = ["bench", "solver", "--peer", str(fake_peer), "--only", "tiger", "--budgets", "1"]
    assert main([*argv, "--repeats", "1"]) == 0
    out = capsys.readouterr().out
    assert "SARSOP lower" in out and "ratio" in out
    (line,) = [line for line in out.splitlines() if line.startswith("Tiger.pomdp")]
    assert "19.3711" in line and "19.3721" in line
