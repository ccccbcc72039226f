"""Garments hidden under the visible cloth (perception/hidden.py), on known heights and on
two frames of the laundry world's calibration.

The two fixtures are frames kept by ``clothsep calibrate --world laundry --seed 12
--frames DIR`` (trials 0 and 16), their colour rounded to multiples of 8 so that the
files compress (~0.3 MB each): trial 0 is one garment on the right area, trial 16 two
garments in total occlusion there (one lies wholly under the other).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from perception.errors import PerceptionInputError
from perception.frame import load_frame
from perception.hidden import stands_on_hidden_cloth
from perception.params import CountParams, PerceptionParams
from perception.perceive import perceive

DATA = Path(__file__).parent / "data"
BASE_M = 0.011


def _hides(heights: np.ndarray) -> bool:
    everywhere = np.ones(heights.shape, dtype=bool)
    return stands_on_hidden_cloth(heights.astype(np.float32), everywhere, 0.4, BASE_M)


@pytest.mark.parametrize(
    ("level_m", "hides"), [(0.006, False), (0.011, False), (0.0115, True), (0.040, True)]
)
def test_cloth_standing_higher_than_one_layer_hides_a_garment(level_m: float, hides: bool) -> None:
    heights = np.full((10, 10), level_m)
    heights[:2] = 0.060  # a fold standing high over a fifth of the cloth changes nothing
    assert _hides(heights) is hides


def test_a_low_quantile_reads_the_cloth_not_its_folds() -> None:
    heights = np.full((10, 10), 0.006)
    heights[:5] = 0.030  # half the cloth raised: the 40 % height is still one layer
    assert not _hides(heights)
    heights[:7] = 0.030  # most of it raised: something lies under it
    assert _hides(heights)


def test_pixels_without_depth_and_empty_areas_hide_nothing() -> None:
    heights = np.full((4, 4), np.nan)
    assert not _hides(heights)
    heights[0, 0] = 0.020
    assert _hides(heights)  # the one return there is
    none = np.zeros((4, 4), dtype=bool)
    assert not stands_on_hidden_cloth(heights.astype(np.float32), none, 0.4, BASE_M)


def test_the_cue_adds_one_garment_only_where_few_are_seen() -> None:
    from perception.synthetic import PALETTE, add_layer, rectangle
    from tests.perception.scenes import shoot, table

    field = table()
    for n, x in enumerate((0.16, 0.30, 0.44)):  # three garments side by side, 25 mm thick
        field = add_layer(field, rectangle(field, (x, 0.0), (0.12, 0.20), 0.0, 0.025), PALETTE[n])
    frame = shoot(field)
    cue = {m: CountParams(hidden_layers=True, hidden_max_seen=m) for m in (2, 3)}
    assert perceive(frame).observation == (0, 3)
    assert perceive(frame, PerceptionParams(count=cue[2])).observation == (0, 3)
    seen = perceive(frame, PerceptionParams(count=cue[3]))
    assert seen.observation == (0, 4) and seen.right.hidden == 1  # at most one added


def test_a_garment_wholly_under_another_is_counted_by_the_cue() -> None:
    frame = load_frame(DATA / "laundry_2garments_total_seed12_trial16.npz")
    cue = PerceptionParams(count=CountParams(hidden_layers=True))
    assert perceive(frame).observation == (0, 1)  # colour and depth steps see one
    seen = perceive(frame, cue)
    assert seen.observation == (0, 2) and seen.right.hidden == 1
    paper = PerceptionParams(mode="colour-histogram", count=CountParams(hidden_layers=True))
    assert perceive(frame, paper).observation == (0, 1)  # the paper's count has no cue


def test_a_lone_garment_stays_one_with_the_cue() -> None:
    frame = load_frame(DATA / "laundry_1garment_seed12_trial0.npz")
    seen = perceive(frame, PerceptionParams(count=CountParams(hidden_layers=True)))
    assert seen.observation == (0, 1) and seen.right.hidden == 0


@pytest.mark.parametrize(
    "count",
    [
        CountParams(hidden_quantile=0.0),
        CountParams(hidden_quantile=1.0),
        CountParams(hidden_max_seen=0),
        CountParams(hidden_base_m=-0.001),
    ],
)
def test_bad_cue_parameters_are_named(count: CountParams) -> None:
    with pytest.raises(PerceptionInputError, match=r"count\.hidden_"):
        PerceptionParams(count=count)
