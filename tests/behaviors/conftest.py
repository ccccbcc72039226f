"""Fixtures for the executive's tests: scenario files pointing at small stand-in model files."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml


def write_scenario(directory: Path, **overrides: object) -> Path:
    """A valid scenario in ``directory`` with stand-in model and policy files."""
    (directory / "model.yaml").write_text("stand-in model file\n")
    (directory / "model.policy").write_text("stand-in policy file\n")
    data: dict[str, object] = {
        "name": "fake-three",
        "seed": 11,
        "garments": [
            {"size_m": [0.3, 0.25], "colour": [200, 40, 40]},
            {"size_m": [0.3, 0.25], "colour": [40, 200, 40]},
            {"size_m": [0.3, 0.25], "colour": [40, 40, 200]},
        ],
        "occlusion": "partial",
        "model": "model.yaml",
        "policy": "model.policy",
        "planner": "pomdp",
        "step_budget": 30,
        "goal_threshold": 0.95,
        "camera_noise": {"depth_std_m": 0.001},
        "motion_timeout_s": 5.0,
    }
    data.update(overrides)
    path = directory / "scenario.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


@pytest.fixture
def scenario_file(tmp_path: Path) -> Path:
    """A valid scenario file."""
    return write_scenario(tmp_path)
