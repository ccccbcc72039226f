"""Garments seen per area: k coloured patches → k, capped; documented failures behave as stated."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from perception.garments import cap_count, count_label
from perception.params import CountParams, PerceptionParams
from perception.perceive import perceive
from perception.synthetic import PALETTE, HeightField, add_layer, rectangle
from tests.perception.scenes import patches, shoot, table


@pytest.mark.parametrize("k", range(6))
def test_k_patches_in_one_area_and_5_minus_k_in_the_other(k: int) -> None:
    field = patches(patches(table(), "left", k), "right", 5 - k, first_colour=k)
    result = perceive(shoot(field, np.random.default_rng(k), noisy=True))
    assert (result.left.raw_count, result.right.raw_count) == (k, 5 - k)
    assert result.observation == (cap_count(k, 3), cap_count(5 - k, 3))


def test_noise_free_and_noisy_frames_give_the_same_counts() -> None:
    field = patches(patches(table(), "left", 2), "right", 4, first_colour=2)
    clean = perceive(shoot(field)).observation
    for seed in range(3):
        assert perceive(shoot(field, np.random.default_rng(seed), noisy=True)).observation == clean
    assert clean == (2, 4)


def _white_and_black(spacing_m: float) -> HeightField:
    """A white and a black garment ``spacing_m`` apart centre to centre (0.14 m wide)."""
    field = table()
    for n, rgb in enumerate([(240, 240, 240), (30, 30, 30)]):
        shape = rectangle(field, (0.25 + spacing_m * n, 0.0), (0.14, 0.12), 0.0, 0.01)
        field = add_layer(field, shape, rgb)
    return field


def test_garments_of_different_grey_levels_count_apart_by_their_value() -> None:
    one_class = PerceptionParams(count=replace(CountParams(), value_cuts=()))
    assert perceive(shoot(_white_and_black(0.2))).right.raw_count == 2
    # Side by side at one level, touching, no depth step between them: the value
    # bands (black, grey, white) tell them apart; with one achromatic class they
    # are one blob of one class.
    touching = shoot(_white_and_black(0.14))
    assert perceive(touching).right.raw_count == 2
    assert perceive(touching, one_class).right.raw_count == 1
    # One lying on the other: the depth step tells them apart either way.
    on_top = shoot(_white_and_black(0.10))
    assert perceive(on_top).right.raw_count == 2
    assert perceive(on_top, one_class).right.raw_count == 2


def test_touching_garments_of_different_hues_are_told_apart() -> None:
    field = table()
    for n in range(3):
        shape = rectangle(
            field, (0.15 + 0.12 * n, 0.05 * n), (0.16, 0.14), 0.2 * n, 0.01 + 0.005 * n
        )
        field = add_layer(field, shape, PALETTE[n])
    assert perceive(shoot(field)).right.raw_count == 3


def test_documented_failure_same_colour_garments_side_by_side_count_as_one() -> None:
    field = table()
    for n in range(2):
        shape = rectangle(field, (0.25 + 0.14 * n, 0.0), (0.14, 0.12), 0.0, 0.01)
        field = add_layer(field, shape, PALETTE[1])
    assert perceive(shoot(field)).right.raw_count == 1


def test_same_colour_garments_one_on_the_other_count_apart() -> None:
    field = table()
    for n in range(2):
        shape = rectangle(field, (0.25 + 0.12 * n, 0.0), (0.14, 0.12), 0.0, 0.01 + 0.005 * n)
        field = add_layer(field, shape, PALETTE[1])
    assert perceive(shoot(field)).right.raw_count == 2


def test_a_garment_cut_in_two_by_another_lying_across_it_counts_once() -> None:
    field = table()
    field = add_layer(field, rectangle(field, (0.3, 0.0), (0.20, 0.16), 0.0, 0.006), PALETTE[0])
    strip = rectangle(field, (0.3, 0.0), (0.05, 0.30), 0.0, 0.01)
    field = add_layer(field, strip, PALETTE[2])
    result = perceive(shoot(field))
    assert result.right.raw_count == 2


def test_documented_failure_same_colour_garments_in_one_pile_count_as_one() -> None:
    field = table()
    for x in (0.2, 0.4):
        sheet = rectangle(field, (x, 0.0), (0.12, 0.12), 0.0, 0.006)
        field = add_layer(field, sheet, PALETTE[0])
    bridge = rectangle(field, (0.3, 0.0), (0.16, 0.06), 0.0, 0.012)
    field = add_layer(field, bridge, PALETTE[2])
    assert perceive(shoot(field)).right.raw_count == 2  # 3 garments


def test_documented_failure_a_hidden_garment_is_not_seen() -> None:
    field = table()
    small = rectangle(field, (0.3, 0.0), (0.10, 0.08), 0.0, 0.005)
    field = add_layer(field, small, PALETTE[0])
    big = rectangle(field, (0.3, 0.0), (0.18, 0.16), 0.0, 0.01)
    field = add_layer(field, big, PALETTE[2])
    assert perceive(shoot(field)).right.raw_count == 1


def test_a_garment_across_the_border_counts_in_one_area_only() -> None:
    field = table()
    across = rectangle(field, (0.0, 0.0), (0.30, 0.12), 0.0, 0.01)
    field = add_layer(field, across, PALETTE[4])
    result = perceive(shoot(field))
    assert sorted(result.observation) == [0, 1] and result.stray_seen == 0


def test_a_garment_off_the_areas_is_not_counted_in_them_but_as_stray() -> None:
    field = table()
    field = add_layer(field, rectangle(field, (0.0, 0.2), (0.06, 0.12), 0.0, 0.01), PALETTE[0])
    result = perceive(shoot(field))
    assert result.observation == (0, 0) and result.stray_seen == 1


def test_caps_and_labels() -> None:
    assert [cap_count(n, 3) for n in range(7)] == [0, 1, 2, 3, 4, 4, 4]
    assert [count_label(cap_count(n, 3), 3) for n in (0, 3, 4, 9)] == ["0", "3", ">3", ">3"]


#: The twin's ten garment colours (twin/config.py PALETTE, as 0-255 RGB): hues 0,
#: 221, 130, 53, 280, 28, 90, 175, 250 and 320 degrees.
TWIN_TEN = (
    (217, 26, 26),
    (26, 89, 230),
    (26, 178, 51),
    (242, 217, 26),
    (140, 38, 191),
    (255, 128, 13),
    (125, 217, 33),
    (33, 217, 201),
    (64, 33, 217),
    (217, 33, 156),
)


@pytest.mark.parametrize("noisy", [False, True])
def test_a_pile_of_the_twins_ten_colours_counts_ten_past_the_cap(noisy: bool) -> None:
    # Ten garments overlapping round the right area's centre, each partly covered by
    # the next: the raw count is not capped (a model with K = 8 buckets it itself).
    field = table()
    for n, rgb in enumerate(TWIN_TEN):
        angle = 2 * np.pi * n / len(TWIN_TEN)
        centre = (0.27 + 0.08 * np.cos(angle), 0.08 * np.sin(angle))
        shape = rectangle(field, centre, (0.13, 0.11), angle, 0.008)
        field = add_layer(field, shape, rgb)
    result = perceive(shoot(field, np.random.default_rng(10), noisy=noisy))
    assert (result.left.raw_count, result.right.raw_count) == (0, 10)
    assert result.right.seen == 4  # ">3" with the default cap
