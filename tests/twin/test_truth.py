"""Ground truth's places on hand-made node sets: areas, stray, basket, lost (no physics)."""

from __future__ import annotations

import numpy as np

from twin import layout
from twin.truth import ground_truth, place_of, wholly_inside


def _square(cx: float, cy: float, z: float = 0.005, half: float = 0.08) -> np.ndarray:
    xs = np.linspace(cx - half, cx + half, 8)
    ys = np.linspace(cy - half, cy + half, 8)
    gx, gy = np.meshgrid(xs, ys)
    return np.stack([gx.ravel(), gy.ravel(), np.full(64, z)], axis=1)


def test_a_garment_inside_an_area_is_in_it_wholly() -> None:
    left = layout.area_centre(layout.LEFT_AREA)
    nodes = _square(left[0], left[1])
    assert place_of(nodes) == "left"
    assert wholly_inside(nodes, "left") and not wholly_inside(nodes, "right")
    right = layout.area_centre(layout.RIGHT_AREA)
    assert place_of(_square(right[0], right[1])) == "right"


def test_a_garment_counts_where_most_of_its_cloth_lies() -> None:
    left = layout.area_centre(layout.LEFT_AREA)
    # centred 3 cm left of the border: 5 of 8 columns over the left area
    nodes = _square(left[0], 0.03)
    assert place_of(nodes) == "left"
    assert not wholly_inside(nodes, "left")


def test_a_garment_hanging_over_the_table_edge_without_a_majority_is_stray() -> None:
    x_max = layout.TABLE_EXTENT[1]
    nodes = _square(x_max + 0.03, -0.2)  # 3 of 8 columns over the table
    assert place_of(nodes) == "stray"
    truth = ground_truth([nodes], carried=())
    assert truth.stray == (0,) and truth.counts == (0, 0)


def test_a_garment_on_the_floor_is_lost_and_one_in_the_basket_is_in_it() -> None:
    assert place_of(_square(0.5, 0.0, z=layout.FLOOR_Z + 0.01)) == "elsewhere"
    b = layout.BASKET
    inside = _square((b.x_min + b.x_max) / 2, (b.y_min + b.y_max) / 2, z=b.floor_z + 0.01)
    assert place_of(inside) == "basket" and wholly_inside(inside, "basket")
    over_rim = inside + np.array([0.0, 0.12, 0.0])  # a third of it beyond the wall
    assert place_of(over_rim) == "basket" and not wholly_inside(over_rim, "basket")


def test_ground_truth_sorts_every_garment_into_one_place() -> None:
    left = layout.area_centre(layout.LEFT_AREA)
    right = layout.area_centre(layout.RIGHT_AREA)
    nodes = [_square(left[0], left[1]), _square(right[0], right[1]), _square(0.5, 0.0, -0.7)]
    truth = ground_truth(nodes, carried=(1,))
    assert (truth.left, truth.right, truth.elsewhere, truth.basket, truth.stray) == (
        (0,),
        (1,),
        (2,),
        (),
        (),
    )
    assert truth.carried == (1,)
