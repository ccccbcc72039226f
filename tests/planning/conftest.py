"""Shared fixtures: a synthetic count-cap-8 statistics file and its model (100 states)."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from planning.clothes import ClothesModel, load_clothes_model
from planning.synthetic import synthetic_statistics


@pytest.fixture(scope="session")
def k8_file(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A statistics file with ``count_cap: 8`` (``planning.synthetic``'s rule-made tables)."""
    path = tmp_path_factory.mktemp("k8") / "k8.yaml"
    path.write_text(yaml.safe_dump(synthetic_statistics(8), sort_keys=False))
    return path


@pytest.fixture(scope="session")
def k8(k8_file: Path) -> ClothesModel:
    """The clothes model of :func:`k8_file`."""
    return load_clothes_model(k8_file)
