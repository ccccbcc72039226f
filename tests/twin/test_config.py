"""Bad twin options raise TwinInputError naming the field."""

from __future__ import annotations

import numpy as np
import pytest

from twin.config import GarmentSpec, Occlusion, TwinConfig, default_garments, make_config
from twin.errors import TwinInputError


def test_garment_count_out_of_range_names_the_field() -> None:
    with pytest.raises(TwinInputError, match="garments"):
        make_config(7, seed=0)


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
