"""``clothsep bench policy``: load and lookup figures for the bundled and a solved policy."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from behaviors.cli import main
from planning import policy_bench

TIGER = Path(__file__).resolve().parents[2] / "models" / "benchmarks" / "Tiger.pomdp"


def test_bundled_policies_and_a_solved_one_are_measured(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    monkeypatch.setattr(policy_bench, "_tag_file", lambda: TIGER)  # Tiger stands in for TagAvoid
    assert main(["bench", "policy", "--repeats", "1", "--budgets", "1", "--json"]) == 0
    figures = json.loads(capsys.readouterr().out)
    assert set(figures) == {"repeats", "k8", "paper", "tagavoid"}
    assert figures["k8"]["states"] == 100 and figures["paper"]["states"] == 25
    solved = figures["tagavoid"]
    assert solved["states"] == 2 and solved["budget_s"] == 1.0
    assert 1 <= solved["vectors"] <= solved["vectors_solved"]
    for row in (figures["k8"], figures["paper"], solved):
        assert row["load_s"] > 0 and row["lookup_us"] > 0


def test_without_tagavoid_it_is_left_out_and_said(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    monkeypatch.setattr(policy_bench, "_tag_file", lambda: None)
    assert main(["bench", "policy", "--repeats", "1"]) == 0
    out = capsys.readouterr().out
    assert "tagavoid   left out: TagAvoid.pomdp in neither models/benchmarks" in out
    assert out.splitlines()[0].split() == [
        "policy",
        "states",
        "vectors",
        "load",
        "s",
        "lookup",
        "µs",
    ]


def test_a_bad_budget_is_one_line_exit_2(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["bench", "policy", "--budgets", "soon"]) == 2
    err = capsys.readouterr().err
    assert "bench policy: --budgets: expected positive seconds, found 'soon'" in err
