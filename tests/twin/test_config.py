"""Bad twin options raise TwinInputError naming the field."""

from __future__ import annotations

import colorsys
import itertools

import numpy as np
import pytest

from twin.config import (
    MAX_GARMENTS,
    PALETTE,
    GarmentSpec,
    Occlusion,
    TwinConfig,
    default_garments,
    make_config,
)
from twin.errors import TwinInputError


def test_garment_count_out_of_range_names_the_field() -> None:
    with pytest.raises(TwinInputError, match="garments"):
        make_config(MAX_GARMENTS + 1, seed=0)


def test_bad_garment_field_names_file_and_field() -> None:
    bad = GarmentSpec(0.25, 0.9, 0.1, (1.0, 0.0, 0.0, 1.0))
    with pytest.raises(TwinInputError, match=r"scene\.yaml: garments\[0\]\.length_m"):
        TwinConfig(garments=(bad,), source="scene.yaml")


def test_total_occlusion_needs_two_garments() -> None:
    with pytest.raises(TwinInputError, match="occlusion"):
        make_config(1, seed=0, occlusion=Occlusion.TOTAL)


def test_default_garments_have_distinct_colours_and_are_seeded() -> None:
    a = default_garments(6, np.random.default_rng(3))
    b = default_garments(6, np.random.default_rng(3))
    assert a == b
    assert len({g.color for g in a}) == 6


def test_ten_garments_get_ten_hues_at_least_24_degrees_apart() -> None:
    assert MAX_GARMENTS == 10
    garments = default_garments(10, np.random.default_rng(0))
    assert len({g.color for g in garments}) == 10
    hues = [360 * colorsys.rgb_to_hsv(*c[:3])[0] for c in PALETTE]
    gaps = [min(abs(a - b), 360 - abs(a - b)) for a, b in itertools.combinations(hues, 2)]
    assert min(gaps) >= 24  # orange and yellow, 24.5 deg
    assert len(make_config(10, seed=1).garments) == 10


def test_rim_height_out_of_range_names_the_field() -> None:
    with pytest.raises(TwinInputError, match=r"s\.yaml: rim_height_m: expected 0\.01\.\.0\.30 m"):
        make_config(2, seed=0, rim_height_m=0.5, source="s.yaml")
