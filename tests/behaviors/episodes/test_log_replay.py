"""Episode logs with the fakes: deterministic per seed, replayed byte for byte, mismatches named."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from behaviors.cli import main
from behaviors.episodes.episode_log import read_log, step_from_line, step_line
from behaviors.episodes.replay import replay_check
from behaviors.episodes.scenario import load_scenario
from behaviors.episodes.session import run_scenario
from behaviors.errors import ExecutiveInputError
from tests.behaviors.conftest import write_scenario
from tests.behaviors.fakes import fake_builder


def _log(scenario_path: Path, log_path: Path) -> str:
    with log_path.open("w", encoding="utf-8") as log:
        run_scenario(load_scenario(scenario_path), fake_builder, log=log)
    return log_path.read_text(encoding="utf-8")


def test_log_has_header_steps_and_summary(scenario_file: Path, tmp_path: Path) -> None:
    text = _log(scenario_file, tmp_path / "ep.jsonl")
    lines = [json.loads(line) for line in text.splitlines()]
    header, start, steps, summary = lines[0], lines[1], lines[2:-1], lines[-1]
    assert header["type"] == "header" and header["seed"] == 11
    assert start["type"] == "start"  # the scene as built: nothing removed yet
    assert start["truth"]["basket"] == 0 and start["truth"]["right"] > 0
    assert header["seed_streams"] == ["twin", "perception", "planner"]
    assert len(header["model_sha256"]) == 64 and header["scenario"]["name"] == "fake-three"
    assert str(tmp_path) not in json.dumps(header["scenario"]["garments"])
    assert [s["step"] for s in steps] == list(range(len(steps)))
    for key in ("action", "grasp_point", "observation", "belief", "reward", "truth", "tree"):
        assert key in steps[0]
    assert len(steps[0]["belief"]) == 25
    assert summary["type"] == "summary" and summary["planning_steps"] == len(steps)
    assert summary["outcome"] in ("goal", "truncated", "failed")


def test_same_seed_same_bytes_other_seed_differs(tmp_path: Path) -> None:
    (tmp_path / "a").mkdir()
    (tmp_path / "b").mkdir()
    first = _log(write_scenario(tmp_path / "a"), tmp_path / "1.jsonl")
    again = _log(write_scenario(tmp_path / "a"), tmp_path / "2.jsonl")
    other = _log(write_scenario(tmp_path / "b", seed=12), tmp_path / "3.jsonl")
    assert first == again
    assert first.splitlines()[1:] != other.splitlines()[1:]


def test_replay_reproduces_and_names_first_differing_step(
    scenario_file: Path, tmp_path: Path
) -> None:
    path = tmp_path / "ep.jsonl"
    text = _log(scenario_file, path)
    assert replay_check(path, fake_builder).identical
    lines = text.splitlines(keepends=True)
    step = json.loads(lines[4])  # header, start, step 0, step 1, step 2
    step["reward"] = 123.0
    lines[4] = json.dumps(step, sort_keys=True, separators=(",", ":")) + "\n"
    path.write_text("".join(lines))
    result = replay_check(path, fake_builder)
    assert not result.identical and result.first_difference == "step 2"
    assert '"reward":123.0' in result.recorded


def test_replay_refuses_changed_model_file(scenario_file: Path, tmp_path: Path) -> None:
    path = tmp_path / "ep.jsonl"
    _log(scenario_file, path)
    (scenario_file.parent / "model.yaml").write_text("another model\n")
    with pytest.raises(ExecutiveInputError, match=r"header\.model_sha256"):
        replay_check(path, fake_builder)


def test_step_lines_round_trip(scenario_file: Path, tmp_path: Path) -> None:
    path = tmp_path / "ep.jsonl"
    _log(scenario_file, path)
    steps = [obj for obj in read_log(path) if obj["type"] == "step"]
    assert steps
    for obj in steps:
        assert step_line(step_from_line(obj)) == obj


def test_replay_show_plays_back_without_physics(
    scenario_file: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = tmp_path / "ep.jsonl"
    _log(scenario_file, path)
    png = tmp_path / "fig6.png"
    assert main(["replay", str(path), "--show", "--ascii", "--belief-png", str(png)]) == 0
    out = capsys.readouterr().out
    assert png.read_bytes()[:4] == b"\x89PNG"
    assert "=== planning step 0" in out and "--> Perceive [o]" in out
    assert "L\\R" in out and "outcome" in out


def test_bad_log_is_one_line_error(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "bad.jsonl"
    path.write_text('{"type": "step"}\n')
    assert main(["replay", str(path), "--show"]) == 2
    assert f"{path}: line 1: expected the header" in capsys.readouterr().err
