"""The scenario's perception mode reaches the executive's perception (no physics)."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from behaviors.episodes import wiring
from behaviors.episodes.scenario import SCENARIO_DIR, load_scenario
from behaviors.episodes.session import seed_streams
from behaviors.episodes.wiring import PerceptionAdapter, build_real
from perception.frame import Frame
from perception.synthetic import PALETTE, add_layer, rectangle
from tests.perception.scenes import shoot, table


def _two_greens_apart() -> Frame:
    field = table()
    for x in (0.18, 0.42):
        field = add_layer(field, rectangle(field, (x, 0.0), (0.14, 0.12), 0.2, 0.01), PALETTE[1])
    return shoot(field)


def test_the_adapter_counts_in_its_mode() -> None:
    frame = _two_greens_apart()
    project = PerceptionAdapter(np.random.default_rng(0)).perceive(frame)
    paper = PerceptionAdapter(np.random.default_rng(0), "colour-histogram").perceive(frame)
    assert (project.seen_left, project.seen_right) == (0, 2)
    assert (paper.seen_left, paper.seen_right) == (0, 1)  # one colour: one garment
    assert project.grasp_points == paper.grasp_points  # the same grasp points


class _NoTwin:
    """Stands in for the twin (build_real builds it first)."""

    def __init__(self, config: object) -> None:
        self.config = config

    def ground_truth(self) -> object:
        raise AssertionError("not read")

    def close(self) -> None:
        """Nothing to close."""


@pytest.mark.parametrize("mode", ["project", "colour-histogram"])
def test_build_real_gives_perception_the_scenario_mode(
    mode: str, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setattr(wiring, "TwinAdapter", _NoTwin)
    base = load_scenario(Path(SCENARIO_DIR / "default.yaml"))
    scenario = dataclasses.replace(base, planner="mdp", perception=mode)  # type: ignore[arg-type]
    parts = build_real(scenario, seed_streams(scenario.seed))
    assert isinstance(parts.perception, PerceptionAdapter)
    assert parts.perception.mode == mode == parts.perception.params.mode
