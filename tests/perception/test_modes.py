"""Perception modes: the project's count and the paper's colour histogram, on the same frames.

Each test states what each mode counts.  The colour histogram errs exactly as
the paper's robot did (one count per colour class in an area); the project's
count tells same-coloured garments apart when they lie apart (or one on the
other), and counts a two-coloured garment (stripes, a collar) once: its two
colours meet level, with no step between them.
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from perception.errors import PerceptionInputError
from perception.frame import Frame, load_frame
from perception.histogram import count_colour_histogram
from perception.params import PERCEPTION_MODES, CountParams, PerceptionMode, PerceptionParams
from perception.perceive import perceive
from perception.synthetic import (
    PALETTE,
    HeightField,
    add_layer,
    add_striped_layer,
    demo_frame,
    rectangle,
)
from tests.perception.scenes import shoot, table

HISTOGRAM = PerceptionParams(mode="colour-histogram")


def _counts(frame: Frame) -> dict[PerceptionMode, tuple[int, int]]:
    """``(left, right)`` raw counts of ``frame`` in each mode."""
    out: dict[PerceptionMode, tuple[int, int]] = {}
    for mode in PERCEPTION_MODES:
        seen = perceive(frame, PerceptionParams(mode=mode))
        out[mode] = (seen.left.raw_count, seen.right.raw_count)
    return out


def _striped(stripe_rgb: tuple[int, int, int], period_m: float) -> HeightField:
    field = table()
    shape = rectangle(field, (0.3, 0.0), (0.16, 0.14), 0.3, 0.01)
    return add_striped_layer(field, shape, PALETTE[2], stripe_rgb, period_m, angle_rad=0.3)


def test_the_modes_and_the_default() -> None:
    assert PERCEPTION_MODES == ("project", "colour-histogram")
    assert PerceptionParams().mode == "project"
    with pytest.raises(PerceptionInputError, match="params: mode: expected project or colour-"):
        PerceptionParams(mode="paper")  # type: ignore[arg-type]


def _collared(
    field: HeightField,
    center: tuple[float, float],
    size: tuple[float, float],
    rgb: tuple[int, int, int],
    collar_rgb: tuple[int, int, int],
    collar_m: float = 0.03,
    thickness: float = 0.01,
) -> HeightField:
    """Lay an upright rectangle of ``rgb`` whose band ``collar_m`` deep along its +y
    edge is ``collar_rgb``: one cloth of two colours, no step between them."""
    shape = rectangle(field, center, size, 0.0, thickness)
    out = add_layer(field, shape, rgb)
    _, y = field.grid()
    band = (shape > 0) & (y >= center[1] + size[1] / 2 - collar_m)
    colors = np.where(band[..., None], np.array(collar_rgb, np.uint8), out.colors)
    return replace(out, colors=colors.astype(np.uint8))


@pytest.mark.parametrize(("stripe_rgb", "period_m"), [(PALETTE[3], 0.04), ((240, 240, 240), 0.03)])
@pytest.mark.parametrize("noisy", [False, True])
def test_a_striped_garment_alone_counts_once_by_project_twice_by_histogram(
    stripe_rgb: tuple[int, int, int], period_m: float, noisy: bool
) -> None:
    # Blue with yellow (two hue classes) or white (a hue and the achromatic class)
    # stripes: one garment, no step between its stripes.  The histogram counts each
    # colour; the project's count joins colour pieces that meet level along a long
    # boundary (perception.layers.colour_joins).
    frame = shoot(_striped(stripe_rgb, period_m), np.random.default_rng(1), noisy=noisy)
    assert _counts(frame) == {"project": (0, 1), "colour-histogram": (0, 2)}


@pytest.mark.parametrize("collar_rgb", [(240, 240, 240), PALETTE[3]])
@pytest.mark.parametrize("noisy", [False, True])
def test_a_collared_garment_alone_counts_once_by_project_twice_by_histogram(
    collar_rgb: tuple[int, int, int], noisy: bool
) -> None:
    # Navy-like blue with a white (achromatic) or yellow collar 3 cm deep.
    field = _collared(table(), (0.3, 0.0), (0.16, 0.18), PALETTE[2], collar_rgb)
    frame = shoot(field, np.random.default_rng(3), noisy=noisy)
    assert _counts(frame) == {"project": (0, 1), "colour-histogram": (0, 2)}


@pytest.mark.parametrize("noisy", [False, True])
def test_two_garments_of_two_colours_one_on_the_other_still_count_two_by_project(
    noisy: bool,
) -> None:
    # Red lying half on blue: their boundary is a 1 cm step, so the colours are
    # two garments, not one garment's two colours.
    field = table()
    field = add_layer(field, rectangle(field, (0.25, 0.0), (0.16, 0.14), 0.0, 0.01), PALETTE[2])
    field = add_layer(field, rectangle(field, (0.35, 0.02), (0.16, 0.14), 0.2, 0.01), PALETTE[0])
    frame = shoot(field, np.random.default_rng(4), noisy=noisy)
    assert _counts(frame) == {"project": (0, 2), "colour-histogram": (0, 2)}


@pytest.mark.parametrize("noisy", [False, True])
def test_a_garment_on_a_collared_garment_of_its_collars_colour_counts_two_by_project(
    noisy: bool,
) -> None:
    # Blue with a white collar, and a white garment lying on its other half: the
    # collar joins the blue (level), the white garment stays apart (a step), and
    # one garment cannot be both the collar's and lie on it.  The colour histogram
    # sees blue, white, and grey: the white cloth's shaded edges, in its grey bin.
    field = _collared(table(), (0.25, 0.0), (0.16, 0.2), PALETTE[2], (240, 240, 240))
    field = add_layer(
        field, rectangle(field, (0.33, -0.06), (0.14, 0.12), 0.1, 0.01), (240, 240, 240)
    )
    frame = shoot(field, np.random.default_rng(5), noisy=noisy)
    assert _counts(frame) == {"project": (0, 2), "colour-histogram": (0, 3)}
    one_grey = PerceptionParams(mode="colour-histogram", count=CountParams(histogram_value_cuts=()))
    assert perceive(frame, one_grey).right.raw_count == 2


@pytest.mark.parametrize("noisy", [False, True])
def test_two_collared_garments_of_one_colour_one_on_the_other_count_two_by_project(
    noisy: bool,
) -> None:
    # Two blue garments with white collars, one lying on the other.
    field = _collared(table(), (0.22, 0.0), (0.16, 0.18), PALETTE[2], (240, 240, 240))
    field = _collared(
        field, (0.34, -0.02), (0.16, 0.18), PALETTE[2], (240, 240, 240), thickness=0.012
    )
    frame = shoot(field, np.random.default_rng(6), noisy=noisy)
    assert _counts(frame) == {"project": (0, 2), "colour-histogram": (0, 2)}


@pytest.mark.parametrize("noisy", [False, True])
def test_two_same_coloured_garments_apart_count_two_by_project_one_by_histogram(
    noisy: bool,
) -> None:
    field = table()
    for x in (0.18, 0.42):
        field = add_layer(field, rectangle(field, (x, 0.0), (0.14, 0.12), 0.2, 0.01), PALETTE[1])
    frame = shoot(field, np.random.default_rng(2), noisy=noisy)
    assert _counts(frame) == {"project": (0, 2), "colour-histogram": (0, 1)}


def test_two_same_coloured_garments_one_on_the_other_count_two_by_project_one_by_histogram() -> (
    None
):
    field = table()
    for n in range(2):
        shape = rectangle(field, (0.25 + 0.12 * n, 0.0), (0.14, 0.12), 0.0, 0.01 + 0.005 * n)
        field = add_layer(field, shape, PALETTE[1])
    assert _counts(shoot(field)) == {"project": (0, 2), "colour-histogram": (0, 1)}


def test_a_garment_across_the_border_counts_once_by_project_in_both_areas_by_histogram() -> None:
    field = table()
    field = add_layer(field, rectangle(field, (0.0, 0.0), (0.30, 0.12), 0.0, 0.01), PALETTE[4])
    counts = _counts(shoot(field))
    assert sorted(counts["project"]) == [0, 1]
    assert counts["colour-histogram"] == (1, 1)  # 10 x 12 cm of it on each area


@pytest.mark.parametrize("seed", range(3))
def test_separate_garments_of_distinct_colours_count_alike_in_both_modes(seed: int) -> None:
    frame = demo_frame(np.random.default_rng(seed), garments_left=2, garments_right=4)
    assert _counts(frame) == {"project": (2, 4), "colour-histogram": (2, 4)}


def test_the_histogram_mode_changes_the_counts_only() -> None:
    frame = demo_frame(np.random.default_rng(4), garments_left=1, garments_right=3)
    project, histogram = perceive(frame), perceive(frame, HISTOGRAM)
    assert perceive(frame, PerceptionParams()).observation == project.observation
    for a, b in ((project.left, histogram.left), (project.right, histogram.right)):
        assert a.highest is not None and b.highest is not None
        assert a.highest.pixel == b.highest.pixel and a.highest.world == b.highest.world
        assert a.wrinkled is not None and b.wrinkled is not None
        assert a.wrinkled.pixel == b.wrinkled.pixel
        assert np.array_equal(a.mask, b.mask) and a.grasp_mask is not None
        assert b.grasp_mask is not None and np.array_equal(a.grasp_mask, b.grasp_mask)


def test_the_histogram_counts_classes_with_the_least_area_in_each_region() -> None:
    from perception.garments import ColourClasses

    labels = np.full((4, 6), -1, dtype=np.int16)
    labels[0, :3] = 1  # three pixels of hue class 1 on the left half
    labels[1, :2] = 0  # two achromatic
    labels[2:, 3:] = 2  # six of class 2 on the right half, cut in two pieces
    labels[3, 4] = -1
    classes = ColourClasses(labels, (10, 100), stride=1)
    left = np.zeros((4, 6), dtype=bool)
    left[:, :3] = True
    assert count_colour_histogram(classes, [left, ~left], 3.0) == (1, 1)
    assert count_colour_histogram(classes, [left, ~left], 2.0) == (2, 1)
    assert count_colour_histogram(classes, [left, ~left], 6.0) == (0, 0)
    assert count_colour_histogram(classes, [], 1.0) == ()


def test_the_histogram_tells_black_grey_and_white_apart() -> None:
    from perception.garments import ColourClasses

    labels = np.zeros((3, 4), dtype=np.int16)  # every pixel achromatic
    value = np.array([[20, 20, 20, 20], [120, 120, 120, 120], [210, 210, 210, 210]], np.uint8)
    classes = ColourClasses(labels, (), stride=1, value=value)
    everything = np.ones((3, 4), dtype=bool)
    assert count_colour_histogram(classes, [everything], 4.0) == (1,)  # one class
    assert count_colour_histogram(classes, [everything], 4.0, (65, 155)) == (3,)
    assert count_colour_histogram(classes, [everything], 4.0, (155,)) == (2,)
    top = np.zeros((3, 4), dtype=bool)
    top[0] = True
    assert count_colour_histogram(classes, [top, ~top], 4.0, (65, 155)) == (1, 2)
    with pytest.raises(PerceptionInputError, match=r"count\.histogram_value_cuts"):
        PerceptionParams(count=CountParams(histogram_value_cuts=(155, 65)))


def test_twin_frames_count_alike_in_both_modes() -> None:
    # The three twin fixture piles (distinct colours): both modes see what they hold.
    data = Path(__file__).parent / "data"
    for name, n in (("twin_3garments_seed1.npz", 3), ("twin_4garments_seed4.npz", 4)):
        assert _counts(load_frame(data / name)) == {"project": (0, n), "colour-histogram": (0, n)}
