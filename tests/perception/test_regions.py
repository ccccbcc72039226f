"""One garment, one area; cloth outside the areas (issue #11 points 4 and 5).

Synthetic frames with known answers: a garment across the border counts once,
in the area holding most of its *visible* cloth; cloth on the table outside
both areas is reported as stray (garments and m²), never in an area's count;
garments wholly inside one area count exactly as the per-area rule counts them.
"""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from numpy.typing import NDArray

from perception.areas import Area
from perception.frame import Frame
from perception.garments import (
    ColourClasses,
    colour_classes,
    count_garments,
    count_regions,
    min_component_pixels,
)
from perception.params import CountParams, PerceptionParams
from perception.perceive import Perception, perceive
from perception.synthetic import demo_frame
from tests.perception.scenes import MEETING, patches, shoot, strip, table

#: Height and width of the default frames.
SHAPE = (480, 640)


def _per_area_rule(frame: Frame, result: Perception) -> tuple[int, int]:
    """The counts of the per-area rule (each area alone, on the areas' garment pixels)."""
    p = PerceptionParams().count
    classes = colour_classes(frame.color, result.garments, p)
    k = frame.intrinsics
    min_px = min_component_pixels(frame.depth, result.garments, k.fx, k.fy, p)
    left, right = (
        count_garments(classes, result.garments & (result.labels == a), min_px, p)
        for a in (Area.LEFT, Area.RIGHT)
    )
    return left, right


# -- a garment across the border ----------------------------------------------------------


@pytest.mark.parametrize("noisy", [False, True])
def test_a_garment_across_the_strip_with_70_percent_on_the_right_counts_right_only(
    noisy: bool,
) -> None:
    # x from -0.11 to 0.42: 6 cm on the left area, 10 cm on the strip, 37 cm on the right (70 %).
    frame = shoot(strip(table(), -0.11, 0.42, colour=4), np.random.default_rng(1), noisy)
    result = perceive(frame)
    assert _per_area_rule(frame, result) == (1, 1)  # each part alone is large enough
    assert (result.left.raw_count, result.right.raw_count) == (0, 1)
    assert result.stray_seen == 0  # the strip's part belongs to the garment on the right
    assert result.stray_area_m2 == pytest.approx(0.10 * 0.12, rel=0.1)


def test_a_garment_across_the_strip_mostly_on_the_left_counts_left_only() -> None:
    result = perceive(shoot(strip(table(), -0.42, 0.11, colour=2)))
    assert (result.left.raw_count, result.right.raw_count, result.stray_seen) == (1, 0, 0)


def test_a_garment_across_meeting_areas_counts_where_70_percent_of_it_lies() -> None:
    frame = shoot(strip(table(), -0.09, 0.21, colour=1), table=MEETING)
    result = perceive(frame)
    assert _per_area_rule(frame, result) == (1, 1)
    assert result.observation == (0, 1)
    assert result.stray_seen == 0 and result.stray_area_m2 == 0.0


def test_the_area_is_the_one_holding_most_of_the_visible_cloth_not_of_the_garment() -> None:
    # Red lies 15 cm left and 25 cm right of the border, but blue covers 20 cm of
    # its right part: 15 cm of it is seen on the left, 5 cm on the right.
    field = strip(table(), -0.15, 0.25, colour=0, thickness=0.006)
    field = strip(field, 0.05, 0.30, width=0.16, colour=2, thickness=0.012)
    result = perceive(shoot(field, table=MEETING))
    assert (result.left.raw_count, result.right.raw_count) == (1, 1)


def test_garments_of_different_colours_across_the_border_count_each_once() -> None:
    field = strip(table(), -0.09, 0.21, y=0.15, colour=0)  # 70 % right
    field = strip(field, -0.25, 0.05, y=-0.15, colour=2)  # 83 % left
    result = perceive(shoot(field, table=MEETING))
    assert (result.left.raw_count, result.right.raw_count) == (1, 1)


def test_documented_failure_same_colour_garments_touching_across_the_border_count_once() -> None:
    # Side by side at one level: no depth step between them.
    field = strip(table(), -0.20, 0.0, colour=3, thickness=0.01)
    field = strip(field, 0.0, 0.15, colour=3, thickness=0.01)
    result = perceive(shoot(field, table=MEETING))
    assert (result.left.raw_count, result.right.raw_count) == (1, 0)


def test_same_colour_garments_one_on_the_other_across_the_border_count_each_once() -> None:
    # The right one's edge lies 3 cm over the left one, 6 mm up: a depth step.
    field = strip(table(), -0.20, 0.03, colour=3, thickness=0.006)
    field = strip(field, 0.0, 0.18, width=0.14, colour=3, thickness=0.006)
    result = perceive(shoot(field, np.random.default_rng(3), noisy=True, table=MEETING))
    assert (result.left.raw_count, result.right.raw_count) == (1, 1)


# -- cloth outside the areas ---------------------------------------------------------------


@pytest.mark.parametrize("noisy", [False, True])
def test_a_garment_on_the_strip_between_the_areas_is_stray(noisy: bool) -> None:
    frame = shoot(strip(table(), -0.03, 0.03, y=0.2), np.random.default_rng(2), noisy)
    result = perceive(frame)
    assert result.observation == (0, 0)
    assert result.stray_seen == 1
    assert result.stray_area_m2 == pytest.approx(0.06 * 0.12, rel=0.1)
    assert result.stray_mask.shape == SHAPE and not (result.stray_mask & result.garments).any()


def test_two_separate_stray_garments_and_one_too_small_to_count() -> None:
    field = strip(table(), -0.03, 0.03, y=0.2, colour=0)
    field = strip(field, -0.03, 0.03, y=-0.2, colour=0)
    field = strip(field, -0.01, 0.01, y=0.0, width=0.03, colour=2)  # 6 cm² < 10 cm²
    result = perceive(shoot(field))
    assert result.stray_seen == 2
    assert result.stray_area_m2 == pytest.approx(2 * 0.0072 + 0.0006, rel=0.1)


def test_cloth_beyond_the_stray_margin_is_not_looked_at() -> None:
    # The default areas end at y = ±0.35; the stray region reaches 2 cm beyond.
    result = perceive(shoot(strip(table(), 0.1, 0.3, y=0.40, width=0.03)))
    assert result.observation == (0, 0)
    assert result.stray_seen == 0 and result.stray_area_m2 == 0.0


# -- garments wholly inside one area count as before ---------------------------------------

DEMO_SCENES = [(0, 0, 6), (1, 1, 5), (2, 2, 4), (3, 3, 3), (4, 0, 2), (5, 1, 1), (6, 6, 0)]


@pytest.mark.parametrize(("seed", "left", "right"), DEMO_SCENES)
def test_demo_scenes_count_as_the_per_area_rule(seed: int, left: int, right: int) -> None:
    frame = demo_frame(np.random.default_rng(seed), left, right)
    result = perceive(frame)
    counts = (result.left.raw_count, result.right.raw_count)
    assert counts == _per_area_rule(frame, result) == (left, right)
    assert result.stray_seen == 0


@pytest.mark.parametrize("k", [0, 2, 3, 5])
def test_patch_scenes_count_as_the_per_area_rule(k: int) -> None:
    field = patches(patches(table(), "left", k), "right", 5 - k, first_colour=k)
    frame = shoot(field, np.random.default_rng(k), noisy=True)
    result = perceive(frame)
    counts = (result.left.raw_count, result.right.raw_count)
    assert counts == _per_area_rule(frame, result) == (k, 5 - k)
    assert (result.stray_seen, result.stray_area_m2) == (0, 0.0)


# -- count_regions on hand-made class images -------------------------------------------------


def _classes(labels: NDArray[np.int16], n_hues: int = 2) -> ColourClasses:
    return ColourClasses(labels, tuple(range(n_hues)), stride=1)


def _columns(shape: tuple[int, int], *bounds: int) -> list[NDArray[np.bool_]]:
    """Masks of the column ranges ``[bounds[i], bounds[i + 1])``."""
    cols = np.arange(shape[1])[None, :]
    return [
        np.broadcast_to((cols >= a) & (cols < b), shape).copy()
        for a, b in itertools.pairwise(bounds)
    ]


PARAMS = CountParams(stride=1, open_px=1)


def test_count_regions_joins_a_bar_across_three_regions_and_puts_it_in_the_largest() -> None:
    labels = np.full((20, 40), -1, np.int16)
    labels[5:10, 2:29] = 1  # 8 columns left, 10 in the middle, 9 right
    regions = [r & (labels >= 0) for r in _columns(labels.shape, 0, 10, 20, 40)]
    assert count_regions(_classes(labels), regions, 30, PARAMS) == (0, 1, 0)
    labels[5:10, 2:35] = 1  # now 15 columns right
    regions = [r & (labels >= 0) for r in _columns(labels.shape, 0, 10, 20, 40)]
    assert count_regions(_classes(labels), regions, 30, PARAMS) == (0, 0, 1)


def test_count_regions_joined_parts_count_by_their_sum() -> None:
    labels = np.full((20, 20), -1, np.int16)
    labels[5:10, 7:13] = 2  # 15 + 15 pixels: each part alone below 20, together above
    regions = [r & (labels >= 0) for r in _columns(labels.shape, 0, 10, 20)]
    assert count_regions(_classes(labels), regions, 20, PARAMS) == (1, 0)
    assert [count_garments(_classes(labels), r, 20, PARAMS) for r in regions] == [0, 0]


def test_count_regions_keeps_other_classes_and_far_parts_apart() -> None:
    labels = np.full((20, 20), -1, np.int16)
    labels[2:6, 5:10] = 1
    labels[2:6, 10:15] = 2  # touches class 1 across the border: another garment
    labels[12:16, 2:6] = 1  # same class, far from the border
    labels[12:16, 14:18] = 1
    regions = [r & (labels >= 0) for r in _columns(labels.shape, 0, 10, 20)]
    assert count_regions(_classes(labels), regions, 10, PARAMS) == (2, 2)


def test_count_regions_without_regions_or_garments() -> None:
    labels = np.full((8, 8), -1, np.int16)
    assert count_regions(_classes(labels), [], 1, PARAMS) == ()
    empty = np.zeros((8, 8), bool)
    assert count_regions(_classes(labels), [empty, empty], 1, PARAMS) == (0, 0)


@pytest.mark.parametrize(("width_m", "counted"), [(0.03, 1), (0.015, 0)])
def test_a_garment_showing_12_cm2_counts_and_one_showing_6_does_not(
    width_m: float, counted: int
) -> None:
    # 4 cm long on the right area (x 0.05-0.55 in the synthetic table): 12 or 6 cm² seen,
    # beside perception's floor of 10 cm² (CountParams.min_area_m2).
    field = strip(table(), 0.28, 0.32, y=0.1, width=width_m, colour=1)
    assert perceive(shoot(field, np.random.default_rng(4), noisy=True)).observation == (0, counted)


# -- grasp points on the garments an area counts -------------------------------------------


@pytest.mark.parametrize("noisy", [False, True])
def test_an_areas_grasp_points_avoid_cloth_of_a_garment_counted_in_the_other_area(
    noisy: bool,
) -> None:
    # A heap 4 cm high lies on the left area and reaches 5 cm over the border; a lone
    # 1 cm garment lies on the right.  The right area's highest cloth is the heap's
    # overhang; its grasp points must lie on the lone garment it counts (seen in the
    # twin: a remove from the right area took the heap of four from the left one).
    field = strip(table(), -0.30, 0.05, colour=0, thickness=0.04)
    field = strip(field, 0.20, 0.40, colour=2, thickness=0.01)
    frame = shoot(field, np.random.default_rng(4), noisy, table=MEETING)
    result = perceive(frame)
    assert result.observation == (1, 1)
    right, left = result.right, result.left
    assert right.highest is not None and right.wrinkled is not None
    assert left.highest is not None
    assert 0.20 <= right.highest.world[0] <= 0.40 and right.highest.position[2] < 0.02
    assert 0.20 <= right.wrinkled.world[0] <= 0.40
    assert left.highest.world[0] < 0.0 and left.highest.position[2] > 0.03
    assert right.grasp_mask is not None and right.mask is not None
    overhang = right.mask & ~right.grasp_mask
    assert overhang.any() and not (overhang & left.mask).any()
    # Without the lone garment the right area counts none and offers the overhang (a
    # planner believing a garment lies there can still grasp the cloth it holds).
    alone = perceive(shoot(strip(table(), -0.30, 0.05, colour=0, thickness=0.04), table=MEETING))
    assert alone.observation == (1, 0)
    assert alone.right.highest is not None and 0.0 <= alone.right.highest.world[0] <= 0.05
    assert alone.right.grasp_mask is not None
    assert np.array_equal(alone.right.grasp_mask, alone.right.mask)
