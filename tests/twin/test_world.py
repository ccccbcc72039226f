"""Named worlds: the laundry world's table upstand and carry, built as configured."""

from __future__ import annotations

import pytest

from twin._pybullet import pb
from twin.config import RIM_HEIGHT_M, Occlusion
from twin.layout import TABLE_EXTENT, TABLE_TOP_Z
from twin.scene import Twin
from twin.world import LAUNDRY_RIM_HEIGHT_M, world_named


def test_the_laundry_world_has_an_upstand_and_a_carry_below_the_slide() -> None:
    laundry = world_named("laundry").config(3, 5, Occlusion.PARTIAL)
    clean = world_named("clean").config(3, 5, Occlusion.PARTIAL)
    assert laundry.rim_height_m == LAUNDRY_RIM_HEIGHT_M > clean.rim_height_m == RIM_HEIGHT_M
    # cloth lying on the carried garment slides off when the ramps exceed friction x g
    # (PyBullet multiplies the two cloths' coefficients)
    slide_m_s2 = laundry.grasps.cloth_friction**2 * 9.81
    assert laundry.grasps.transit_accel_m_s2 < slide_m_s2
    assert clean.grasps.transit_accel_m_s2 > clean.grasps.cloth_friction**2 * 9.81


@pytest.mark.parametrize("height_m", [0.03, 0.12])
def test_the_table_upstand_is_built_at_the_configured_height(height_m: float) -> None:
    config = world_named("clean").config(1, 0, Occlusion.PARTIAL, rim_height_m=height_m)
    x_far = TABLE_EXTENT[1]
    with Twin(config) as twin:
        tops = []
        for i in range(pb.getNumBodies(physicsClientId=twin.client)):
            body = pb.getBodyUniqueId(i, physicsClientId=twin.client)
            low, high = pb.getAABB(body, physicsClientId=twin.client)
            if low[0] >= x_far - 1e-3 and high[0] <= x_far + 0.05:  # the far side's upstand
                tops.append(high[2])
    assert len(tops) == 1
    assert tops[0] == pytest.approx(TABLE_TOP_Z + height_m, abs=2e-3)  # AABB margin
