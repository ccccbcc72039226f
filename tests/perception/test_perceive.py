"""The top-level call: observation, grasp points inside their areas, determinism, records."""

from __future__ import annotations

import dataclasses
from functools import cache

import numpy as np
import pytest

from perception.areas import Area
from perception.frame import Frame
from perception.perceive import perceive
from perception.synthetic import TABLE, demo_frame


@cache
def _demo() -> Frame:
    return demo_frame(np.random.default_rng(11), garments_left=1, garments_right=3)


def test_demo_frame_observation() -> None:
    assert perceive(_demo()).observation == (1, 3)


def test_grasp_points_lie_on_the_garments_of_their_area() -> None:
    result = perceive(_demo())
    for view, bounds in ((result.left, TABLE.left), (result.right, TABLE.right)):
        for point in (view.highest, view.wrinkled):
            assert point is not None
            r, c = point.pixel
            assert view.mask[r, c]
            assert result.labels[r, c] == view.area
            x, y, z = point.position
            assert bounds.x_min <= x <= bounds.x_max and bounds.y_min <= y <= bounds.y_max
            assert 0.005 < z < 0.05
            assert point.world[2] == pytest.approx(TABLE.top_z + z, abs=1e-3)
            assert np.linalg.norm(point.approach) == pytest.approx(1.0)
    assert result.area(Area.LEFT) is result.left


def test_same_frame_same_answer() -> None:
    a, b = perceive(_demo()), perceive(_demo())
    assert a.observation == b.observation
    assert a.left.highest == b.left.highest and a.right.highest == b.right.highest
    assert a.plane == b.plane
    assert np.array_equal(a.wrinkles.score, b.wrinkles.score)


def test_records_are_frozen() -> None:
    result = perceive(_demo())
    with pytest.raises(dataclasses.FrozenInstanceError):
        result.left.seen = 2  # type: ignore[misc]
    assert result.right.highest is not None
    with pytest.raises(dataclasses.FrozenInstanceError):
        result.right.highest.score = 1.0  # type: ignore[misc]


def test_no_return_pixels_are_tolerated() -> None:
    frame = _demo()
    depth = frame.depth.copy()
    depth[100:110, :] = 0.0
    depth[200:205, :] = np.nan
    result = perceive(dataclasses.replace(frame, depth=depth))
    assert np.isnan(result.heights[200, 0])
    assert result.left.highest is not None and result.right.wrinkled is not None


def test_a_frame_without_any_return_sees_nothing() -> None:
    frame = dataclasses.replace(_demo(), depth=np.zeros_like(_demo().depth))
    result = perceive(frame)
    assert result.observation == (0, 0)
    assert result.plane.source == "known"
    assert result.left.highest is None and result.right.wrinkled is None
    assert not result.garments.any()


def test_the_cloth_centre_of_an_area_is_the_middle_of_the_garment_seen_there() -> None:
    from perception.synthetic import PALETTE, add_layer, rectangle
    from tests.perception.scenes import shoot, table

    field = table()
    centre = (TABLE.right.x_min + 0.12, TABLE.right.y_min + 0.20)
    field = add_layer(field, rectangle(field, centre, (0.16, 0.12), 0.0, 0.01), PALETTE[0])
    seen = perceive(shoot(field))
    assert seen.right.seen == 1 and seen.left.cloth_centre is None
    assert seen.right.cloth_centre == pytest.approx(centre, abs=0.005)
