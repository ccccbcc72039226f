"""The highest grasp point: known shapes give known answers, spikes do not win."""

from __future__ import annotations

import numpy as np
import pytest

from perception.perceive import perceive
from perception.synthetic import PALETTE, HeightField, add_layer, bump, rectangle
from tests.perception.scenes import draped, shoot, table


def _two_bumps() -> HeightField:
    field = table()
    sheet = rectangle(field, (0.3, 0.1), (0.2, 0.2), 0.0, 0.005)
    field = add_layer(field, draped(sheet, bump(field, (0.32, 0.08), 0.06, 0.03)), PALETTE[0])
    sheet = rectangle(field, (-0.3, -0.1), (0.2, 0.2), 0.0, 0.005)
    field = add_layer(field, draped(sheet, bump(field, (-0.28, -0.12), 0.04, 0.03)), PALETTE[2])
    return field


@pytest.mark.parametrize("noisy", [False, True])
def test_the_top_of_a_bump_is_the_highest_point_in_its_area(noisy: bool) -> None:
    frame = shoot(_two_bumps(), np.random.default_rng(3), noisy=noisy)
    result = perceive(frame)
    right, left = result.right.highest, result.left.highest
    assert right is not None and left is not None
    assert np.allclose(right.position, (0.32, 0.08, 0.065), atol=0.003)
    assert np.allclose(left.position, (-0.28, -0.12, 0.045), atol=0.003)
    assert right.score == pytest.approx(0.065, abs=0.003)
    assert right.approach == (0.0, 0.0, -1.0)
    assert right.world[2] == pytest.approx(0.7 + 0.065, abs=0.003)


def test_a_single_pixel_spike_is_not_the_highest_point() -> None:
    field = table()
    field = add_layer(field, rectangle(field, (0.3, 0.0), (0.2, 0.2), 0.0, 0.01), PALETTE[1])
    frame = shoot(field)
    r, c = 240, 480  # a pixel on the sheet (x ≈ +0.32 m)
    frame.depth[r, c] -= 0.2  # 20 cm nearer: looks 20 cm high
    result = perceive(frame)
    top = result.right.highest
    assert top is not None
    assert top.score == pytest.approx(0.01, abs=0.002)
    assert top.position[2] == pytest.approx(0.01, abs=0.002)


def test_an_empty_area_has_no_highest_point() -> None:
    field = table()
    field = add_layer(field, rectangle(field, (0.3, 0.0), (0.2, 0.2), 0.0, 0.01), PALETTE[1])
    result = perceive(shoot(field))
    assert result.left.highest is None and result.left.wrinkled is None
    assert result.right.highest is not None
