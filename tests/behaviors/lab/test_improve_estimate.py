"""``clothsep improve --estimate``: the rounds' expected wall time, solves included."""

from __future__ import annotations

import json
from collections.abc import Sequence
from pathlib import Path

import pytest

from behaviors.cli import main
from behaviors.lab.estimate import render
from behaviors.lab.improve_estimate import estimate_improve
from tests.behaviors.conftest import write_scenario
from tests.behaviors.lab.test_estimate import FakeProbe


def _walls(path: Path, name: str, seconds: Sequence[float], workers: int = 2) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    lines = [
        json.dumps({"scenario": name, "seed": i, "type": "wall", "wall_s": s, "workers": workers})
        for i, s in enumerate(seconds)
    ]
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")


def test_every_round_is_timed_by_round_0s_walls_and_each_solve_by_its_timeout(
    tmp_path: Path,
) -> None:
    scenario = write_scenario(tmp_path)
    out = tmp_path / "rounds"
    _walls(out / "round-0" / "walls.jsonl", "fake-three", [20.0, 40.0])
    probe = FakeProbe(999.0)
    estimates = estimate_improve(
        scenario, rounds=2, episodes=10, first_seed=101, out=out, workers=2, probes=2,
        solve_timeout_s=120.0, probe=probe,
    )  # fmt: skip
    assert probe.calls == []
    assert [e.scenario for e in estimates] == [
        "round 0", "round 1 solve", "round 1", "round 2 solve", "round 2",
    ]  # fmt: skip
    assert [e.seconds(2) for e in estimates] == [150.0, 120.0, 150.0, 120.0, 150.0]
    assert estimates[2].source == "as round 0's: walls.jsonl"
    text = render(estimates, 2)
    assert "round 1 solve: 1 solve, 120 s each, one process (its time budget): 2 min" in text
    assert text.endswith("total: 12 min of wall time")


def test_without_walls_round_0s_first_seeds_are_probed_once_and_a_kept_policy_is_not_solved(
    tmp_path: Path,
) -> None:
    scenario = write_scenario(tmp_path)
    out = tmp_path / "rounds"
    (out / "round-1").mkdir(parents=True)
    (out / "round-1" / "model.policy").write_text("kept", encoding="utf-8")
    _walls(out / "round-1" / "walls.jsonl", "fake-three-round1", [10.0])
    probe = FakeProbe(30.0)
    estimates = estimate_improve(
        scenario, rounds=1, episodes=4, first_seed=7, out=out, workers=1, probes=2,
        solve_timeout_s=60.0, probe=probe,
    )  # fmt: skip
    assert probe.calls == [(str(scenario), [7, 8], 1)]
    timed = [(e.scenario, e.seconds(1)) for e in estimates]
    assert timed == [("round 0", 120.0), ("round 1", 40.0)]
    assert estimates[1].source == "walls.jsonl"


def test_the_command_estimates_and_runs_nothing(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    scenario = write_scenario(tmp_path)
    out = tmp_path / "rounds"
    _walls(out / "round-0" / "walls.jsonl", "fake-three", [10.0])
    argv = ["improve", str(scenario), "--rounds", "1", "--episodes", "6", "--out", str(out)]
    assert main([*argv, "--workers", "2", "--estimate", "--json"]) == 0
    figures = json.loads(capsys.readouterr().out)
    assert figures["total_wall_s"] == 6 * 10.0 / 2 + 120.0 + 6 * 10.0 / 2
    assert sorted(p.name for p in out.rglob("*")) == ["round-0", "walls.jsonl"]
    assert main([*argv, "--json"]) == 2
    assert "expected --estimate as well" in capsys.readouterr().err
