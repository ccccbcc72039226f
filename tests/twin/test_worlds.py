"""The PyBullet facts the twin's design rests on, re-measured (docs/twin.md)."""

from __future__ import annotations

import pytest

from twin.config import SoftWorld
from twin.worlds import centre_sag, release_works

pytestmark = pytest.mark.physics


def test_deformable_world_releases_anchors_and_honours_stiffness() -> None:
    assert release_works(SoftWorld.DEFORMABLE)
    assert centre_sag(SoftWorld.DEFORMABLE, 5.0) > centre_sag(SoftWorld.DEFORMABLE, 200.0) + 0.005


def test_classic_world_neither_releases_nor_honours_stiffness() -> None:
    assert not release_works(SoftWorld.CLASSIC)
    assert centre_sag(SoftWorld.CLASSIC, 5.0) == pytest.approx(
        centre_sag(SoftWorld.CLASSIC, 200.0), abs=1e-3
    )
