"""The pile generator's drop poses (no physics): piles of up to ten garments."""

from __future__ import annotations

import numpy as np
import pytest

from twin import layout, pile
from twin.config import Occlusion, default_garments


@pytest.mark.parametrize("count", [3, 6, 8, 10])
def test_partial_piles_drop_every_garment_over_the_right_area_spread_by_size(count: int) -> None:
    garments = default_garments(count, np.random.default_rng(count))
    plan = pile.plan_pile(garments, Occlusion.PARTIAL, np.random.default_rng(7), 8)
    centre = np.asarray(layout.area_centre(layout.RIGHT_AREA))[:2]
    radii = [float(np.linalg.norm(p.position[:2] - centre)) for p in plan.poses]
    low, high = pile.PARTIAL_RADIUS_M if count < pile.WIDE_PILE_FROM else pile.WIDE_PARTIAL_RADIUS_M
    assert all(low <= r <= high for r in radii)
    heights = [p.position[2] for p in plan.poses]
    assert heights == sorted(heights)  # dropped in order: the first lies lowest
    assert plan.hidden == -1


def test_piles_up_to_six_keep_the_draws_they_had() -> None:
    # the wider spread must not change the piles every bundled result was measured on
    assert pile.WIDE_PILE_FROM > 6
    plan = pile.plan_pile(
        default_garments(5, np.random.default_rng(1)),
        Occlusion.PARTIAL,
        np.random.default_rng(2),
        8,
    )
    centre = np.asarray(layout.area_centre(layout.RIGHT_AREA))[:2]
    assert all(0.035 <= np.linalg.norm(p.position[:2] - centre) <= 0.07 for p in plan.poses)


def test_a_total_pile_of_ten_drops_its_smallest_garment_first_at_the_centre() -> None:
    garments = default_garments(10, np.random.default_rng(3))
    plan = pile.plan_pile(garments, Occlusion.TOTAL, np.random.default_rng(4), 8)
    areas = [g.width_m * g.length_m for g in garments]
    assert plan.hidden == int(np.argmin(areas))
    hidden = plan.poses[plan.hidden].position
    assert hidden[2] == min(p.position[2] for p in plan.poses)
    centre = np.asarray(layout.area_centre(layout.RIGHT_AREA))[:2]
    assert all(np.linalg.norm(p.position[:2] - hidden[:2]) <= 0.0075 for p in plan.poses)
    assert np.allclose(hidden[:2], centre)
