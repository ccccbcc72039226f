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
from perception.hidden import hidden_layers
from perception.params import CountParams, PerceptionParams
from perception.perceive import perceive

DATA = Path(__file__).parent / "data"
BASE_M, LAYER_M = 0.011, 0.012


def _hidden(heights: np.ndarray) -> int:
    everywhere = np.ones(heights.shape, dtype=bool)
    return hidden_layers(heights.astype(np.float32), everywhere, 0.4, BASE_M, LAYER_M)


@pytest.mark.parametrize(
    ("level_m", "hidden"),
    [(0.006, 0), (0.011, 0), (0.0115, 1), (0.016, 1), (0.0229, 1), (0.0231, 2), (0.040, 3)],
)
def test_cloth_standing_higher_hides_one_garment_per_layer(level_m: float, hidden: int) -> None:
    heights = np.full((10, 10), level_m)
    heights[:2] = 0.060  # a fold standing high over a fifth of the cloth changes nothing
    assert _hidden(heights) == hidden


def test_a_low_quantile_reads_the_cloth_not_its_folds() -> None:
    heights = np.full((10, 10), 0.006)
    heights[:5] = 0.030  # half the cloth raised: the 40 % height is still one layer
    assert _hidden(heights) == 0
    heights[:7] = 0.030  # most of it raised: something lies under it
    assert _hidden(heights) == 2


def test_pixels_without_depth_and_empty_areas_hide_nothing() -> None:
    heights = np.full((4, 4), np.nan)
    assert _hidden(heights) == 0
    heights[0, 0] = 0.020
    assert _hidden(heights) == 1  # the one return there is
    none = np.zeros((4, 4), dtype=bool)
    assert hidden_layers(heights.astype(np.float32), none, 0.4, BASE_M, LAYER_M) == 0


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
        CountParams(hidden_layer_m=0.0),
        CountParams(hidden_base_m=-0.001),
    ],
)
def test_bad_cue_parameters_are_named(count: CountParams) -> None:
    with pytest.raises(PerceptionInputError, match=r"count\.hidden_"):
        PerceptionParams(count=count)
