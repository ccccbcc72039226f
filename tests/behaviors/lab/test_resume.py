"""Resumable batches: complete logs are kept, torn ones run again, foreign ones are refused;
a real batch killed mid-run and resumed gives the uninterrupted batch's files byte for byte."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml

from behaviors.episodes.episode import Summary
from behaviors.episodes.episode_log import dumps, summary_line
from behaviors.episodes.scenario import PROJECT_ROOT, load_scenario
from behaviors.episodes.session import header
from behaviors.lab.experiments import EpisodeJob
from behaviors.lab.resume import ForeignLogError, finished_row
from tests.behaviors.conftest import write_scenario

SUMMARY = Summary("goal", "P(empty table)=1.0000 >= 0.95", 3, 2, 2, 2, 2, True, 1.0, 4, 900, 3.75)


def _log(path: Path, *lines: dict[str, object]) -> None:
    path.write_text("".join(dumps(line) + "\n" for line in lines), encoding="utf-8")


MODELS = {
    "model": str(PROJECT_ROOT / "models" / "twin.yaml"),
    "policy": str(PROJECT_ROOT / "models" / "twin.policy"),
}


def test_a_complete_log_gives_its_row_and_a_torn_one_runs_again(tmp_path: Path) -> None:
    scenario = write_scenario(tmp_path, **MODELS)
    job = EpisodeJob(str(scenario), 5, str(tmp_path / "fake-three-seed5.jsonl"))
    assert finished_row(job) is None  # no log yet
    head = header(load_scenario(scenario, {"seed": 5}))
    _log(Path(job.log), head, {"type": "step", "step": 0})
    assert finished_row(job) is None  # no summary: the batch was killed during the episode
    Path(job.log).write_text(Path(job.log).read_text() + '{"type": "summ')
    assert finished_row(job) is None  # torn last line
    steps = [{"type": "step", "step": i, "action_name": a} for i, a in enumerate(("b", "a", "b"))]
    _log(Path(job.log), head, *steps, {"type": "step", "step": 3}, summary_line(SUMMARY))
    row = finished_row(job)
    assert row is not None
    assert (row["scenario"], row["planner"], row["seed"], row["log"]) == (
        "fake-three",
        "pomdp",
        5,
        "fake-three-seed5.jsonl",  # by name only: the log lies beside episodes.jsonl
    )
    assert (row["outcome"], row["actions"], row["separated"]) == ("goal", 3, True)
    assert row["model_actions"] == 22 and row["discounted_return"] == 0.0  # no step rewards
    assert row["pile"] == load_scenario(scenario, {"seed": 5}).pile_recipe()
    assert list(row["action_counts"].items()) == [("a", 1), ("b", 2)]  # the last: no action


def test_a_complete_log_of_another_experiment_is_refused(tmp_path: Path) -> None:
    scenario = write_scenario(tmp_path)
    job = EpisodeJob(str(scenario), 5, str(tmp_path / "fake-three-seed5.jsonl"))
    (tmp_path / "other").mkdir()
    other_file = write_scenario(tmp_path / "other", step_budget=9)
    other = header(load_scenario(other_file, {"seed": 5}))
    _log(Path(job.log), other, summary_line(SUMMARY))
    with pytest.raises(ForeignLogError, match=r"fake-three-seed5.jsonl: header: .*different"):
        finished_row(job)


def _one_garment_scenario(directory: Path) -> Path:
    """A small real scenario: one garment, the oracle planner, three actions at most."""
    data = {
        "name": "resume-1",
        "description": "one garment for the resume test (oracle: cheap and deterministic)",
        "seed": 1,
        "garments": [{"size_m": [0.16, 0.14], "colour": [200, 40, 40]}],
        "occlusion": "partial",
        "model": str(PROJECT_ROOT / "models" / "twin.yaml"),
        "policy": str(PROJECT_ROOT / "models" / "twin.policy"),
        "planner": "oracle",
        "step_budget": 3,
        "goal_threshold": 0.95,
        "camera_noise": {"depth_std_m": 0.002},
        "motion_timeout_s": 20.0,
    }
    path = directory / "resume-1.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


def _experiment(cwd: Path, scenario: Path, *extra: str) -> list[str]:
    return [
        sys.executable, "-m", "behaviors.cli", "experiment", str(scenario),
        "--episodes", "3", "--first-seed", "21", "--workers", "2", "--out", "out", *extra,
    ]  # fmt: skip


def _table(stdout: str) -> list[str]:
    lines = stdout.splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith("scenario "))
    return lines[start : start + 2]  # the head and the one scenario's row


def _episode_rows(path: Path) -> list[dict[str, object]]:
    if not path.is_file():
        return []
    lines = [json.loads(line) for line in path.read_text().splitlines()]  # all whole lines
    return [line for line in lines if line["type"] == "episode"]


@pytest.mark.slow
@pytest.mark.physics
def test_a_killed_batch_resumes_to_the_uninterrupted_batch_byte_for_byte(tmp_path: Path) -> None:
    scenario = _one_garment_scenario(tmp_path)
    whole, cut = tmp_path / "whole", tmp_path / "cut"
    whole.mkdir()
    cut.mkdir()
    env = {**os.environ, "PYTHONPATH": str(PROJECT_ROOT)}
    reference = subprocess.run(
        _experiment(whole, scenario, "--quiet"), cwd=whole, env=env,
        capture_output=True, text=True, timeout=900, check=False,
    )  # fmt: skip
    assert reference.returncode == 0, reference.stderr[-2000:]
    assert "[1/3]" not in reference.stderr and "seed 21:" not in reference.stdout  # --quiet

    batch = subprocess.Popen(
        _experiment(cut, scenario, "--quiet"), cwd=cut, env=env, start_new_session=True,
        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
    )  # fmt: skip
    deadline = time.monotonic() + 900
    while not _episode_rows(cut / "out" / "episodes.jsonl") and batch.poll() is None:
        assert time.monotonic() < deadline, "the batch wrote no episode within 15 minutes"
        time.sleep(0.2)
    os.killpg(batch.pid, signal.SIGKILL)  # the batch and its workers, mid-run
    batch.wait()
    kept = _episode_rows(cut / "out" / "episodes.jsonl")
    assert 1 <= len(kept) < 3, "the kill came after the batch had finished"

    resumed = subprocess.run(
        _experiment(cut, scenario, "--resume"), cwd=cut, env=env,
        capture_output=True, text=True, timeout=900, check=False,
    )  # fmt: skip
    assert resumed.returncode == 0, resumed.stderr[-2000:]
    assert "resumed:" in resumed.stderr and "[3/3]" in resumed.stderr
    assert _table(resumed.stdout) == _table(reference.stdout)
    for name in ["episodes.jsonl"] + [f"resume-1-seed{s}.jsonl" for s in (21, 22, 23)]:
        assert (cut / "out" / name).read_bytes() == (whole / "out" / name).read_bytes(), name

    # all three resumed: --json prints the table alone, as JSON, and no progress at all
    again = subprocess.run(
        _experiment(cut, scenario, "--resume", "--json"), cwd=cut, env=env,
        capture_output=True, text=True, timeout=900, check=False,
    )  # fmt: skip
    assert again.returncode == 0, again.stderr[-2000:]
    assert "resumed:" not in again.stderr and "[3/3]" not in again.stderr
    (row,) = json.loads(again.stdout)
    assert row["scenario"] == "resume-1 (diagnostic)" and row["episodes"] == 3
    assert row["paper"] is None
    assert row["wall_episodes"] == 3 and row["wall_s_median"] > 0  # walls.jsonl: both runs
    assert f"{row['goal_percent']:.0f}" == _table(reference.stdout)[1].split()[3]


@pytest.mark.slow
@pytest.mark.physics
def test_a_batch_on_a_ray_cluster_resumes_like_one_on_the_pool(
    tmp_path: Path, ray_cluster: str
) -> None:
    scenario = _one_garment_scenario(tmp_path)
    env = {**os.environ, "PYTHONPATH": str(PROJECT_ROOT)}
    first = subprocess.run(
        [*_experiment(tmp_path, scenario, "--quiet"), "--cluster", ray_cluster], cwd=tmp_path,
        env=env, capture_output=True, text=True, timeout=900, check=False,
    )  # fmt: skip
    assert first.returncode == 0, first.stderr[-2000:]
    logs = {p.name: p.read_bytes() for p in (tmp_path / "out").glob("resume-1-seed*.jsonl")}
    assert len(logs) == 3  # the workers wrote their logs into --out
    again = subprocess.run(
        [*_experiment(tmp_path, scenario, "--resume"), "--cluster", ray_cluster], cwd=tmp_path,
        env=env, capture_output=True, text=True, timeout=900, check=False,
    )  # fmt: skip
    assert again.returncode == 0, again.stderr[-2000:]
    assert "resumed: 3 episodes were already done" in again.stderr  # nothing ran again
    assert _table(again.stdout) == _table(first.stdout)
    assert {p.name: p.read_bytes() for p in (tmp_path / "out").glob("resume-1-seed*.jsonl")} == logs
