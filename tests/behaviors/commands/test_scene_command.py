"""``clothsep scene --scenario``: the pile an episode of that scenario starts from."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from behaviors.cli import main
from behaviors.episodes.scenario import SCENARIO_DIR
from perception.frame import load_frame


@pytest.mark.physics
def test_scene_from_a_scenario_builds_its_pile(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    status = main(
        ["scene", "--scenario", str(SCENARIO_DIR / "ci-2-partial.yaml"), "--out", str(tmp_path)]
    )
    assert status == 0
    printed = capsys.readouterr().out
    report = json.loads(printed[: printed.rindex("}") + 1])
    assert sorted(report["truth_before"]["right"]) == [0, 1]  # the scenario's two garments
    assert report["truth_before"]["left"] == []
    frame = load_frame(tmp_path / "frame.npz")
    assert frame.shape == (480, 640)
    assert {p.name for p in tmp_path.glob("*.png")} >= {"camera.png", "side.png"}


def test_scene_with_a_missing_scenario_is_one_clear_error(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    status = main(["scene", "--scenario", str(tmp_path / "nope.yaml"), "--out", str(tmp_path)])
    assert status == 2
    err = capsys.readouterr().err
    assert err.strip() == f"clothsep: error: {tmp_path / 'nope.yaml'}: no such scenario file"
