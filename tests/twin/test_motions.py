"""The motions' speed profiles (no physics)."""

from __future__ import annotations

import numpy as np
import pytest

from twin import layout
from twin.actions import Target
from twin.motions import MAX_DROP_OFFSET_M, drop_spot, path_fractions

DT = 1 / 240


def _speeds(length_m: float, fractions: np.ndarray) -> np.ndarray:
    return np.diff(np.r_[0.0, fractions]) * length_m / DT


def test_without_acceleration_the_path_runs_at_constant_speed() -> None:
    fractions = path_fractions(0.48, 1.6, DT, None)
    assert len(fractions) == 72 and fractions[-1] == 1.0
    assert _speeds(0.48, fractions) == pytest.approx(np.full(72, 1.6))


@pytest.mark.parametrize("length_m", [0.02, 0.42, 1.5])
def test_a_loaded_transit_speeds_up_and_slows_down_within_its_acceleration(
    length_m: float,
) -> None:
    fractions = path_fractions(length_m, 1.6, DT, 4.0)
    assert fractions[-1] == 1.0 and np.all(np.diff(fractions) >= 0.0)
    speeds = _speeds(length_m, fractions)
    assert speeds.max() <= 1.6 + 1e-9
    assert np.abs(np.diff(np.r_[0.0, speeds, 0.0])).max() / DT <= 4.0 * 1.01
    assert speeds[0] < 0.02 and speeds[-1] < 0.05  # starts and stops gently
    # Slower than at constant speed, but no slower than the ramps need.
    ramp_free = length_m / 1.6
    assert len(fractions) * DT >= ramp_free
    assert len(fractions) * DT <= ramp_free + 1.6 / 4.0 + 2 * np.sqrt(length_m / 4.0) + DT


def test_a_path_of_no_length_is_one_step() -> None:
    assert path_fractions(0.0, 1.6, DT, 4.0).tolist() == [1.0]


def test_a_drop_on_an_area_moves_by_the_offset_within_its_bound_and_the_basket_never() -> None:
    centre = layout.area_centre(layout.LEFT_AREA)
    assert drop_spot(Target.LEFT, (0.0, 0.0)) == pytest.approx(centre)
    assert drop_spot(Target.LEFT, (0.03, -0.05)) == pytest.approx(
        centre + np.array([0.03, -0.05, 0.0])
    )
    far = drop_spot(Target.LEFT, (0.5, -0.5))
    assert far == pytest.approx(centre + np.array([MAX_DROP_OFFSET_M, -MAX_DROP_OFFSET_M, 0.0]))
    assert layout.LEFT_AREA.contains(np.array([far[0]]), np.array([far[1]])).all()
    assert drop_spot(Target.BASKET, (0.05, 0.05)) == pytest.approx(layout.BASKET.centre)
