"""``clothsep run --frames`` and the report's contact sheet, on a real one-garment episode:
the report's replay of the run's log draws the run's own contact sheet, byte for byte."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from behaviors.episodes.episode_log import dumps, read_log, summary_from_line
from behaviors.episodes.scenario import PROJECT_ROOT
from behaviors.lab.experiments import EpisodeJob, episode_row
from behaviors.lab.report import write_report
from tests.behaviors.conftest import write_scenario

pytestmark = pytest.mark.physics


@pytest.mark.slow
def test_the_report_replays_a_run_into_the_runs_own_contact_sheet(tmp_path: Path) -> None:
    scenario = write_scenario(
        tmp_path, name="sheet-1", planner="oracle", step_budget=3,
        garments=[{"size_m": [0.16, 0.14], "colour": [200, 40, 40]}],
        model=str(PROJECT_ROOT / "models" / "twin.yaml"),
        policy=str(PROJECT_ROOT / "models" / "twin.policy"),
    )  # fmt: skip
    results, frames = tmp_path / "batch", tmp_path / "frames"
    results.mkdir()
    log = results / "sheet-1-seed11.jsonl"
    run = [sys.executable, "-m", "behaviors.cli", "run", str(scenario), "--quiet"]
    done = subprocess.run(
        [*run, "--frames", str(frames), "--log", str(log)], cwd=PROJECT_ROOT,
        capture_output=True, text=True, timeout=600, check=False,
    )  # fmt: skip
    assert done.returncode == 0, done.stderr[-2000:]
    lines = read_log(log)
    steps = [line for line in lines if line["type"] == "step"]
    assert sorted(p.name for p in frames.glob("step-*.png")) == [
        f"step-{i:02d}.png" for i in range(len(steps))
    ]
    row = episode_row(EpisodeJob(str(scenario), 11, str(log)), summary_from_line(lines[-1]), lines)
    header = {"type": "header", "jobs": 1}
    (results / "episodes.jsonl").write_text(
        dumps(header) + "\n" + dumps({"type": "episode", **row}) + "\n"
    )
    written = write_report(results, tmp_path / "report", workers=1, sheets=True)
    sheets = [p for p in written if p.name.startswith("sheet-1-") and not p.name.startswith("fig")]
    assert len(sheets) == 1  # one outcome kind, one episode
    assert sheets[0].read_bytes() == (frames / "contact-sheet.png").read_bytes()
    assert json.loads(json.dumps(row))["action_counts"]  # the row names the actions chosen
