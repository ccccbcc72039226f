"""Wrinkledness: zero on a flat sheet, highest on a fold, known entropies, parameters."""

from __future__ import annotations

from dataclasses import replace
from functools import cache

import numpy as np
import pytest

from perception.errors import PerceptionInputError
from perception.frame import Frame
from perception.normals import NormalImage, depth_normals
from perception.params import PerceptionParams, WrinkleParams
from perception.perceive import perceive
from perception.synthetic import PALETTE, HeightField, add_layer, rectangle
from perception.wrinkles import orientation_bins, wrinkle_map
from tests.perception.scenes import draped, gaussian_fold, shoot, table

FOLD_POINT = (0.30, 0.02)
FOLD_ANGLE = np.radians(20.0)


def _sheet(fold: bool) -> HeightField:
    field = table()
    sheet = rectangle(field, (0.30, 0.0), (0.34, 0.26), 0.1, 0.006)
    if fold:
        sheet = draped(sheet, gaussian_fold(field, FOLD_POINT, FOLD_ANGLE, 0.025, 0.012))
    return add_layer(field, sheet, PALETTE[3])


@cache
def _sheet_frame(fold: bool, seed: int | None) -> Frame:
    """The sheet rendered clean (seed None) or with the stated noise; cached (read only!)."""
    rng = None if seed is None else np.random.default_rng(seed)
    return shoot(_sheet(fold), rng, noisy=seed is not None)


def _distance_to_fold(x: float, y: float) -> float:
    return abs(-np.sin(FOLD_ANGLE) * (x - FOLD_POINT[0]) + np.cos(FOLD_ANGLE) * (y - FOLD_POINT[1]))


@pytest.mark.parametrize("noisy", [False, True])
def test_a_flat_sheet_has_near_zero_wrinkledness(noisy: bool) -> None:
    result = perceive(_sheet_frame(False, 5 if noisy else None))
    w = result.right.wrinkled
    assert w is not None
    assert w.score < 0.02
    # Everywhere away from the sheet's edge, too.
    assert float(w.score_map[result.right.mask].mean()) < 0.02


@pytest.mark.parametrize("noisy", [False, True])
def test_a_fold_has_the_maximum_on_its_crest(noisy: bool) -> None:
    result = perceive(_sheet_frame(True, 6 if noisy else None))
    w = result.right.wrinkled
    assert w is not None
    assert w.score > 0.3
    assert _distance_to_fold(w.position[0], w.position[1]) < 0.008
    # The crest is ~2.5 cm above the 6 mm sheet.
    assert w.position[2] > 0.025
    # Approach: roughly downwards, against the surface.
    assert w.approach[2] < -0.9


def test_the_map_is_read_only_and_zero_off_the_garments() -> None:
    result = perceive(_sheet_frame(True, None))
    m = result.wrinkles.score
    assert not m.flags.writeable
    assert np.all(m[~result.garments] == 0)
    assert result.right.wrinkled is not None
    assert result.right.wrinkled.score_map is m


def _normal_image(normals: np.ndarray) -> NormalImage:
    return NormalImage(normals.astype(np.float32), np.ones(normals.shape[:2], bool), 1)


def test_orientation_bins_for_known_normals() -> None:
    p = WrinkleParams()
    incl = np.radians([0.0, 5.0, 20.0, 40.0, 40.0, 70.0])
    az = np.radians([0.0, 100.0, -180.0 + 10.0, 0.0 + 10.0, 90.0 + 10.0, 180.0 - 10.0])
    n = np.stack([np.sin(incl) * np.cos(az), np.sin(incl) * np.sin(az), np.cos(incl)], axis=1)
    bins = orientation_bins(n[None].astype(np.float32), np.array([0, 0, 1], np.float32), p)
    # flat, flat, ring 1 sector 0, ring 2 sector 4, ring 2 sector 6, ring 3 sector 7
    assert bins[0].tolist() == [0, 0, 1, 1 + 8 + 4, 1 + 8 + 6, 1 + 16 + 7]


def test_entropy_of_a_half_and_half_window_is_log2_over_log_bins() -> None:
    p = replace(WrinkleParams(), window_px=5, map_sigma_px=0.0, stride=1)
    n = np.zeros((21, 21, 3), np.float32)
    n[..., 2] = 1.0
    tilt = np.radians(40.0)
    n[:, 11:] = (np.sin(tilt), 0.1, np.cos(tilt))  # ring 2, azimuth sector 4
    n /= np.linalg.norm(n, axis=2, keepdims=True)
    garments = np.ones((21, 21), bool)
    wmap = wrinkle_map(_normal_image(n), garments, (0.0, 0.0, 1.0), p)
    # A 5-wide window centred on column 9 sees columns 7..11: 4 flat, 1 tilted.
    ent = lambda q: -(q * np.log(q) + (1 - q) * np.log(1 - q)) / np.log(p.n_bins)  # noqa: E731
    assert wmap.score[10, 9] == pytest.approx(ent(0.2), abs=1e-5)
    assert wmap.score[10, 3] == pytest.approx(0.0, abs=1e-6)
    assert wmap.score[10, 17] == pytest.approx(0.0, abs=1e-6)


def test_only_garment_pixels_count_in_a_window() -> None:
    p = replace(WrinkleParams(), window_px=5, map_sigma_px=0.0, stride=1)
    n = np.zeros((21, 21, 3), np.float32)
    n[..., 2] = 1.0
    n[:, 11:] = (0.0, 0.7071, 0.7071)
    garments = np.zeros((21, 21), bool)
    garments[:, :11] = True  # the tilted half is not garment
    wmap = wrinkle_map(_normal_image(n), garments, (0.0, 0.0, 1.0), p)
    assert np.all(wmap.score == 0.0)


def test_bins_and_window_are_parameters() -> None:
    p = WrinkleParams(inclination_edges_deg=(0.0, 15.0, 90.0), azimuth_bins=4, window_px=11)
    assert p.n_bins == 5
    result = perceive(_sheet_frame(True, None), PerceptionParams(wrinkle=p))
    w = result.right.wrinkled
    assert w is not None
    assert _distance_to_fold(w.position[0], w.position[1]) < 0.01


@pytest.mark.parametrize(
    "wrinkle",
    [
        WrinkleParams(inclination_edges_deg=(0.0, 90.0)),
        WrinkleParams(inclination_edges_deg=(0.0, 30.0, 20.0, 90.0)),
        WrinkleParams(stride=3),
        WrinkleParams(window_px=1),
        WrinkleParams(depth_median_px=4),
    ],
)
def test_bad_parameters_are_refused(wrinkle: WrinkleParams) -> None:
    with pytest.raises(PerceptionInputError, match="params: "):
        PerceptionParams(wrinkle=wrinkle)


def test_computing_only_around_the_garments_changes_nothing() -> None:
    frame = _sheet_frame(True, 6)
    result = perceive(frame)
    p = WrinkleParams()
    whole = wrinkle_map(depth_normals(frame, p), result.garments, result.plane.normal, p)
    assert result.wrinkles.normals.valid.size < whole.normals.valid.size / 4
    assert np.allclose(result.wrinkles.score, whole.score, atol=1e-5)


def test_a_garment_too_small_for_the_window_still_gets_a_point() -> None:
    field = table()
    field = add_layer(field, rectangle(field, (0.3, 0.0), (0.02, 0.02), 0.0, 0.01), PALETTE[0])
    result = perceive(shoot(field))
    w = result.right.wrinkled
    assert w is not None and result.right.mask[w.pixel]
    assert w.score == 0.0
