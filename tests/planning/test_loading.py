"""load_model tells statistics files from .pomdp files."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from planning.cassandra import write_pomdp
from planning.clothes import load_clothes_model
from planning.errors import PlanningInputError
from planning.loading import is_statistics_file, load_model

PAPER = Path(__file__).resolve().parents[2] / "models" / "paper.yaml"


def test_statistics_and_pomdp_give_the_same_model(tmp_path: Path) -> None:
    built = load_clothes_model(PAPER).pomdp
    pomdp = tmp_path / "paper.pomdp"
    write_pomdp(built, pomdp)
    assert load_model(PAPER).digest() == built.digest()
    assert load_model(pomdp).digest() == built.digest()


def test_unknown_suffix_is_told_by_content(tmp_path: Path) -> None:
    stats = tmp_path / "paper.model"
    shutil.copy(PAPER, stats)
    pomdp = tmp_path / "paper.txt"
    write_pomdp(load_model(PAPER), pomdp)
    assert is_statistics_file(stats) and not is_statistics_file(pomdp)
    assert load_model(stats).digest() == load_model(pomdp).digest()


def test_missing_file(tmp_path: Path) -> None:
    with pytest.raises(PlanningInputError, match=r"absent\.pomdp"):
        load_model(tmp_path / "absent.pomdp")
    with pytest.raises(PlanningInputError, match=r"absent\.yaml"):
        load_model(tmp_path / "absent.yaml")
