"""Text on the perception pictures: the outline stays under its letters."""

from __future__ import annotations

import numpy as np
import pytest

from perception.pictures import outlined_text

CAPTION = "triangle: highest point  circle: most wrinkled point  stray: 0"


@pytest.mark.parametrize(("scale", "thickness"), [(0.5, 1), (0.6, 2)])
def test_the_outline_ends_where_the_letters_end(scale: float, thickness: int) -> None:
    img = np.full((60, 720, 3), 128, dtype=np.uint8)
    outlined_text(img, CAPTION, (8, 40), scale, (255, 255, 255), thickness)
    white = np.flatnonzero((img > 200).all(axis=2).any(axis=0))
    dark = np.flatnonzero((img < 60).all(axis=2).any(axis=0))
    assert white.size and dark.size
    # a one-pixel ring: the dark outline reaches at most two pixels past the letters
    assert abs(int(dark.min()) - int(white.min())) <= 2
    assert abs(int(dark.max()) - int(white.max())) <= 2
