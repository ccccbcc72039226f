"""``clothsep experiment --estimate``: a batch's expected wall time before it runs."""

from __future__ import annotations

import json
from collections.abc import Sequence
from pathlib import Path

import pytest

from behaviors.cli import main
from behaviors.lab.estimate import (
    duration,
    estimate_scenario,
    nearest_workers,
    read_walls,
    render,
)
from tests.behaviors.conftest import write_scenario


def _walls(path: Path, rows: Sequence[tuple[str, int, float, int]]) -> Path:
    lines = [
        json.dumps({"scenario": s, "seed": seed, "type": "wall", "wall_s": w, "workers": n})
        for s, seed, w, n in rows
    ]
    path.write_text("\n".join(lines) + '\n{"scenario": "cut', encoding="utf-8")
    return path


def test_walls_are_read_per_scenario_and_worker_count_the_latest_line_of_each_seed(
    tmp_path: Path,
) -> None:
    first = _walls(
        tmp_path / "a.jsonl",
        [("three", 1, 50.0, 2), ("three", 2, 30.0, 2), ("three", 1, 40.0, 2), ("three", 3, 9.0, 1)],
    )
    (tmp_path / "more").mkdir()
    _walls(tmp_path / "more" / "b.jsonl", [])  # only a line cut short: no walls
    _walls(tmp_path / "more" / "c.jsonl", [("five", 1, 200.0, 2)])
    walls = read_walls([first, tmp_path / "more", tmp_path / "missing.jsonl"])
    assert walls["three"] == ({2: [40.0, 30.0], 1: [9.0]}, ["a.jsonl"])
    assert walls["five"] == ({2: [200.0]}, ["c.jsonl"])


def test_the_same_worker_count_is_preferred_else_the_nearest() -> None:
    assert nearest_workers({1: [1.0], 2: [2.0], 8: [8.0]}, 2) == 2
    assert nearest_workers({1: [1.0], 8: [8.0]}, 3) == 1
    assert nearest_workers({1: [1.0], 8: [8.0]}, 6) == 8


def _no_probe(path: str, seeds: Sequence[int], workers: int) -> list[float]:
    raise AssertionError("recorded walls were there: nothing should have been probed")


def test_recorded_walls_give_mean_times_episodes_over_workers() -> None:
    walls = {"three": ({2: [40.0, 30.0, 50.0], 1: [5.0]}, ["a.jsonl"])}
    e = estimate_scenario("three", "s.yaml", list(range(10, 110)), 3, walls, 2, 2, _no_probe)
    assert (e.to_run, e.done, e.samples, e.measured_workers) == (100, 3, 3, 2)
    assert e.mean_s == 40.0 and e.median_s == 40.0
    assert e.seconds(2) == 2000.0
    text = render([e], 2)
    assert "three: 100 episodes to run (3 already in the folder), 40.0 s per episode" in text
    assert "3 episodes at 2 side by side: a.jsonl): 33 min" in text
    assert text.endswith("total: 33 min of wall time")


class FakeProbe:
    """A named fake: records what it was asked to run and returns fixed wall times."""

    def __init__(self, seconds: float) -> None:
        self.seconds = seconds
        self.calls: list[tuple[str, list[int], int]] = []

    def __call__(self, path: str, seeds: Sequence[int], workers: int) -> list[float]:
        self.calls.append((path, list(seeds), workers))
        return [self.seconds] * len(seeds)


def test_a_scenario_without_recorded_walls_is_probed_on_its_first_seeds_to_run() -> None:
    probe = FakeProbe(120.0)
    e = estimate_scenario("five", "five.yaml", [7, 8, 9, 10], 0, {}, 2, 3, probe)
    assert probe.calls == [("five.yaml", [7, 8, 9], 2)]
    assert (e.samples, e.source) == (3, "3 probe episodes just now")
    assert e.seconds(2) == 240.0
    done = estimate_scenario("five", "five.yaml", [], 4, {}, 2, 3, probe)
    assert len(probe.calls) == 1 and done.to_run == 0 and done.seconds(2) == 0.0
    assert "five: nothing to run (4 already in the folder)" in render([done], 2)


def test_durations_read_as_seconds_minutes_or_hours() -> None:
    assert [duration(s) for s in (45, 600, 12_240)] == ["45 s", "10 min", "3.4 h"]


def test_the_command_estimates_from_given_walls_and_runs_nothing(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    scenario = write_scenario(tmp_path)
    walls = _walls(tmp_path / "w.jsonl", [("fake-three", s, 10.0 + s, 2) for s in range(1, 5)])
    out = tmp_path / "out"
    argv = ["experiment", str(scenario), "--episodes", "30", "--workers", "2", "--out", str(out)]
    assert main([*argv, "--estimate", "--walls", str(walls), "--json"]) == 0
    figures = json.loads(capsys.readouterr().out)
    assert figures["workers"] == 2 and figures["total_wall_s"] == 12.5 * 30 / 2
    (row,) = figures["scenarios"]
    assert row["episodes_to_run"] == 30 and row["source"] == "w.jsonl"
    assert not out.exists()


def test_probe_trials_are_spread_across_the_plan() -> None:
    from behaviors.lab.estimate import spread

    assert spread(4, 100) == [0, 33, 66, 99]
    assert spread(1, 10) == [0] and spread(5, 3) == [0, 1, 2] and spread(2, 0) == []


@pytest.mark.physics
def test_a_calibration_estimate_times_a_real_probe_trial_and_writes_no_log(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    log = tmp_path / "calibration.jsonl"
    argv = ["calibrate", "--trials", "1", "--kinds", "remove", "--workers", "1"]
    assert main([*argv, "--log", str(log), "--estimate", "--probes", "1", "--json"]) == 0
    figures = json.loads(capsys.readouterr().out)
    (row,) = figures["scenarios"]
    assert row["samples"] == 1 and row["trials_to_run"] >= 4, row  # a trial per present row
    assert row["wall_s_per_trial_mean"] > 0 and row["source"].startswith("1 probe trial")
    assert figures["total_wall_s"] == pytest.approx(
        row["wall_s_per_trial_mean"] * row["trials_to_run"]
    )
    assert not log.exists()
