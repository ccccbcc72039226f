"""One real episode: 2 garments, the real twin, real perception, the solved paper policy.

It must end by one of the stated rules, and its log must replay byte for byte.
Run and replay each get a fresh process (``clothsep run`` / ``clothsep
replay``, as a user runs them): the twin is bit-reproducible for the first
scene built in a process, not for later ones in the same process (measured).
"""

from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

import pytest

from behaviors.episodes.scenario import PROJECT_ROOT, SCENARIO_DIR

POLICY = PROJECT_ROOT / "models" / "paper.policy"

#: The rule behind each outcome, as the runner words it.
RULES = {
    "goal": r"P\(empty table\)=[0-9.]+ >= 0\.95",
    "truncated": r"step budget of 12 actions used up",
    "aborted": r"physics fault (during .+|while idling|while building the scene): \w+.*",
    "failed": r"a remove put [2-9] garments in the basket",
}


def _clothsep(*args: str) -> subprocess.CompletedProcess[str]:
    command = [sys.executable, "-m", "behaviors.cli", *args]
    return subprocess.run(command, capture_output=True, text=True, timeout=1200, check=False)


@pytest.mark.slow
@pytest.mark.physics
def test_real_episode_ends_by_a_rule_and_replays_exactly(tmp_path: Path) -> None:
    assert POLICY.is_file(), "models/paper.policy (the solved paper model) is part of the repo"
    log = tmp_path / "episode.jsonl"
    run = _clothsep("run", str(SCENARIO_DIR / "ci-2-partial.yaml"), "--json", "--log", str(log))
    assert run.returncode == 0, run.stderr[-2000:]
    summary = json.loads(run.stdout)
    assert summary["outcome"] in RULES
    assert re.fullmatch(RULES[summary["outcome"]], summary["reason"]), summary["reason"]
    assert summary["garments_total"] == 2
    assert summary["separated"] is (
        summary["outcome"] == "goal" and summary["garments_removed"] == 2
    )
    lines = [json.loads(line) for line in log.read_text().splitlines()]
    assert lines[0]["scenario"]["planner"] == "pomdp" and len(lines[0]["scenario"]["garments"]) == 2
    assert lines[-1]["type"] == "summary" and lines[-1]["outcome"] == summary["outcome"]
    assert lines[1]["type"] == "start"  # the scene as built, then one line per step
    for step in lines[1:-1]:  # each garment's place, agreeing with the counts
        places = step["truth"]["places"]
        assert len(places) == 2
        for place in ("left", "right", "basket", "elsewhere", "stray"):
            assert places.count(place) == step["truth"][place], step["truth"]
    replay = _clothsep("replay", str(log))
    assert replay.returncode == 0, replay.stderr[-2000:]
    assert "replayed identically" in replay.stdout
