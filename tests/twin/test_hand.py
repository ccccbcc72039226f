"""The hand's configurations and the grip rule (pure geometry, no physics)."""

from __future__ import annotations

import numpy as np

from twin.hand import CONFIGURATIONS, GRIP_HEIGHT_M, Preshape, closing_directions, grip_mask


def _triangle_area(tips: np.ndarray) -> float:
    (ax, ay), (bx, by), (cx, cy) = tips[:, :2]
    return float(abs((bx - ax) * (cy - ay) - (by - ay) * (cx - ax)) / 2)


def test_at_least_four_configurations_with_both_preshapes() -> None:
    assert len(CONFIGURATIONS) >= 4
    assert {c.preshape for c in CONFIGURATIONS.values()} == set(Preshape)
    assert len({c.spread_rad for c in CONFIGURATIONS.values()}) >= 2


def test_open_wide_covers_more_than_slightly_closed() -> None:
    for arrangement in ("parallel", "tripod"):
        wide = CONFIGURATIONS[f"{arrangement}-wide"]
        narrow = CONFIGURATIONS[f"{arrangement}-narrow"]
        assert _triangle_area(wide.fingertips(wide.preshape_flex_rad)) > _triangle_area(
            narrow.fingertips(narrow.preshape_flex_rad)
        )


def test_tripod_closes_fingers_from_directions_120_degrees_apart() -> None:
    d = closing_directions(np.pi / 3)
    angles = np.sort(np.degrees(np.arctan2(d[:, 1], d[:, 0])) % 360)
    gaps = np.diff(np.concatenate([angles, angles[:1] + 360]))
    np.testing.assert_allclose(gaps, 120.0, atol=1e-6)


def test_grip_volume_holds_nodes_between_the_fingers_at_fingertip_height() -> None:
    config = CONFIGURATIONS["tripod-wide"]
    tips = config.fingertips(config.preshape_flex_rad)
    tip_z = config.tip_depth_m()
    centre = tips.mean(axis=0)
    nodes = np.array(
        [
            [centre[0], centre[1], tip_z - 0.01],  # between the fingers: held
            [centre[0], centre[1], tip_z - GRIP_HEIGHT_M - 0.01],  # above the grip: not
            [centre[0], centre[1], tip_z + 0.03],  # below the fingertips: not
            [centre[0] + 0.3, centre[1], tip_z - 0.01],  # outside the fingers: not
        ]
    )
    assert grip_mask(nodes, config).tolist() == [True, False, False, False]


def test_a_deep_grasp_closing_from_the_table_holds_a_heaps_cloth_higher_up_than_a_remove() -> None:
    from twin.grasp_physics import LAUNDRY

    config = CONFIGURATIONS["parallel-narrow"]
    tips = config.fingertips(config.preshape_flex_rad)
    centre = tips.mean(axis=0)
    # the cloth of a heaped garment between the fingers, 4 cm above the fingertips
    # (hand frame: z grows downwards from the flange)
    heap = np.array([[centre[0], centre[1], config.tip_depth_m() - 0.04]])
    deep_height, _ = LAUNDRY.grip_volume(shallow=False, deep=True)
    remove_height, _ = LAUNDRY.grip_volume(shallow=False)
    assert grip_mask(heap, config, height_m=deep_height).tolist() == [True]
    assert grip_mask(heap, config, height_m=remove_height).tolist() == [False]
