"""``walls.jsonl``: wall times kept beside ``episodes.jsonl``, the latest run of each episode;
a resumed batch keeps the complete logs whose wall time it holds."""

from __future__ import annotations

import json
from pathlib import Path

from behaviors.lab.episode_batch import WALLS_FILE, timed_rows, wall_times


def test_wall_times_take_the_latest_line_per_episode_and_skip_a_torn_one(tmp_path: Path) -> None:
    lines = [
        {"type": "wall", "scenario": "a", "seed": 1, "wall_s": 10.0, "workers": 2},
        {"type": "wall", "scenario": "a", "seed": 2, "wall_s": 20.0, "workers": 2},
        {"type": "wall", "scenario": "a", "seed": 1, "wall_s": 12.0, "workers": 1},  # re-run
        {"type": "wall", "scenario": "b", "seed": 1, "wall_s": 30.0, "workers": 1},
        {"type": "wall", "scenario": "a", "seed": 9, "wall_s": 99.0, "workers": 1},  # not asked
    ]
    text = "".join(json.dumps(line) + "\n" for line in lines) + '{"type": "wall", "scen'
    (tmp_path / WALLS_FILE).write_text(text)
    rows = [{"scenario": name, "seed": seed} for name, seed in (("a", 1), ("a", 2), ("b", 1))]
    rows.append({"scenario": "b", "seed": 2})  # never timed: no wall time
    assert wall_times(tmp_path, rows) == {"a": [12.0, 20.0], "b": [30.0]}
    assert wall_times(tmp_path / "nowhere", rows) == {}


def test_a_complete_log_without_its_wall_time_runs_again(tmp_path: Path) -> None:
    """A batch killed after a worker wrote its log but before the batch timed it."""
    found = {
        0: {"scenario": "a", "seed": 1},
        1: {"scenario": "a", "seed": 2},  # complete log, never timed
        2: None,  # no complete log
    }
    assert timed_rows(found, tmp_path) == {0: found[0], 1: found[1]}  # no walls.jsonl at all
    line = {"type": "wall", "scenario": "a", "seed": 1, "wall_s": 10.0, "workers": 2}
    (tmp_path / WALLS_FILE).write_text(json.dumps(line) + "\n")
    assert timed_rows(found, tmp_path) == {0: found[0]}
