"""Garments like laundry: seeded draws of sizes, fabrics, colours and patterns.

The workcell stands for a real one at about 1:2: each table area is
0.40 x 0.42 m (a real robot's ~0.8 m), the hand's fingers are 0.09 m (a
BarrettHand's are ~0.14 m), so a garment of 0.12-0.24 m stands for a real
item of 0.25-0.5 m: a hand towel, a T-shirt folded in half, a child's
garment.  A draw (:func:`laundry_garments`) takes, per garment:

- a size, uniform in :attr:`LaundryDraw.size_m` per side;
- a fabric: light, medium or heavy (:data:`FABRICS`, mass ranges for the
  garment; the deformable solver is stable from 0.05 kg);
- a base colour from :data:`LAUNDRY_COLOURS`, drawn *with replacement*, so
  two garments of one pile can share a colour (and white, grey and black
  share the colour histogram's achromatic class);
- a pattern kind (:data:`PATTERN_WEIGHTS`: plain, stripes, a contrasting
  collar or pocket, a print) with an accent colour other than the base.

The weights are the world's look, fitted with ``clothsep bench fidelity``
(docs/twin.md says to what); the clean world's garments are
``twin.config.default_garments`` (one far-apart hue each, no pattern).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from twin.appearance import Pattern
from twin.config import MAX_GARMENTS, GarmentSpec
from twin.errors import TwinInputError

RGB = tuple[float, float, float]

#: Everyday laundry colours (RGB 0..1): the achromatic three first.
LAUNDRY_COLOURS: dict[str, RGB] = {
    "white": (0.92, 0.92, 0.90),
    "grey": (0.55, 0.55, 0.56),
    "black": (0.10, 0.10, 0.11),
    "navy": (0.12, 0.16, 0.42),
    "denim": (0.25, 0.40, 0.62),
    "red": (0.80, 0.12, 0.14),
    "burgundy": (0.45, 0.08, 0.15),
    "pink": (0.95, 0.55, 0.70),
    "green": (0.15, 0.55, 0.25),
    "yellow": (0.95, 0.80, 0.20),
    "orange": (0.95, 0.50, 0.10),
    "sky": (0.50, 0.75, 0.95),
}

#: How often each colour is drawn (relative weights): everyday laundry is mostly
#: white, black, grey and blues.  Fitted with the pattern weights to the paper's
#: Table II row 2 (two garments seen as one in 26 % of frames, as three in 3 %): with
#: the twelve colours equally likely the colour histogram saw two garments as one in 3
#: of 32 partially occluded frames and as three in 12 (``clothsep bench fidelity``,
#: seed 1).
COLOUR_WEIGHTS: dict[str, float] = {
    "white": 2.0,
    "grey": 1.5,
    "black": 2.0,
    "navy": 2.0,
    "denim": 1.5,
    "red": 1.0,
    "burgundy": 0.5,
    "pink": 0.5,
    "green": 0.75,
    "yellow": 0.5,
    "orange": 0.5,
    "sky": 1.0,
}

#: Fabric → garment mass range (kg).  Light: thin cotton or silk; heavy: towelling, denim.
FABRICS: dict[str, tuple[float, float]] = {
    "light": (0.05, 0.065),
    "medium": (0.07, 0.11),
    "heavy": (0.12, 0.18),
}

#: How often each pattern kind is drawn (probabilities).  Fitted to the paper's Table II
#: rows 1 and 2 (a lone garment seen as two in 9 % of its frames; two seen as three in
#: 3 %): with 45 % patterned garments the colour histogram saw a lone garment as two in
#: 11 of 30 frames, with 22 % in 9 of 60 and two garments as three in 12 of 32
#: (``clothsep bench fidelity``, seed 1).
PATTERN_WEIGHTS: dict[str, float] = {
    "plain": 0.86,
    "stripes": 0.04,
    "collar": 0.03,
    "pocket": 0.03,
    "print": 0.04,
}


@dataclass(frozen=True)
class LaundryDraw:
    """What a laundry draw draws from (the fitted look of the hard world).

    Attributes:
        size_m: (low, high) of each side, metres.
        pattern_weights: pattern kind → relative weight.
        colours: the names of :data:`LAUNDRY_COLOURS` drawn from, each as often as
            its :data:`COLOUR_WEIGHTS` says (the accent from the others likewise).
        fabric_weights: fabric → relative weight.
    """

    size_m: tuple[float, float] = (0.12, 0.24)
    pattern_weights: tuple[tuple[str, float], ...] = tuple(PATTERN_WEIGHTS.items())
    colours: tuple[str, ...] = tuple(LAUNDRY_COLOURS)
    fabric_weights: tuple[tuple[str, float], ...] = (
        ("light", 1.0),
        ("medium", 2.0),
        ("heavy", 1.0),
    )

    def __post_init__(self) -> None:
        low, high = self.size_m
        if not (0.08 <= low <= high <= 0.5):
            raise TwinInputError(
                f"options: laundry.size_m: expected 0.08 <= low <= high <= 0.5, found {self.size_m}"
            )
        unknown = [c for c in self.colours if c not in LAUNDRY_COLOURS]
        if unknown or len(self.colours) < 2:
            raise TwinInputError(
                f"options: laundry.colours: expected 2 or more of {', '.join(LAUNDRY_COLOURS)}, "
                f"found {list(self.colours)}"
            )


def _weighted(rng: np.random.Generator, weights: tuple[tuple[str, float], ...]) -> str:
    names = [name for name, _ in weights]
    p = np.array([w for _, w in weights], dtype=np.float64)
    return names[int(rng.choice(len(names), p=p / p.sum()))]


def _pattern(
    rng: np.random.Generator, kind: str, base: RGB, accent: RGB, width: float, length: float
) -> Pattern:
    """A pattern of ``kind`` that fits a ``width`` x ``length`` garment (metres)."""
    if kind == "stripes":
        period = float(rng.uniform(0.02, 0.05))
        return Pattern(
            kind,
            base,
            accent,
            stripe_width_m=period * float(rng.uniform(0.3, 0.6)),
            stripe_period_m=period,
            stripe_angle_deg=float(rng.choice([0.0, 90.0])),
        )
    if kind == "collar":
        return Pattern(kind, base, accent, collar_depth_m=float(rng.uniform(0.02, 0.04)))
    if kind == "pocket":
        size = (float(rng.uniform(0.04, 0.06)), float(rng.uniform(0.04, 0.06)))
        room = (width / 2 - size[0] / 2, length / 2 - size[1] / 2)
        centre = (float(rng.uniform(-room[0], room[0])), float(rng.uniform(-room[1], room[1])))
        return Pattern(kind, base, accent, pocket_size_m=size, pocket_centre_m=centre)
    if kind == "print":
        return Pattern(
            kind,
            base,
            accent,
            print_fraction=float(rng.uniform(0.15, 0.35)),
            print_blob_m=float(rng.uniform(0.008, 0.015)),
            seed=int(rng.integers(0, 2**31)),
        )
    return Pattern("plain", base, accent)


def laundry_garment(rng: np.random.Generator, draw: LaundryDraw = LaundryDraw()) -> GarmentSpec:
    """One garment drawn as :func:`laundry_garments` draws each."""
    width, length = (float(v) for v in rng.uniform(*draw.size_m, size=2))
    low, high = FABRICS[_weighted(rng, draw.fabric_weights)]
    mass = float(rng.uniform(low, high))
    base_name = _weighted(rng, tuple((c, COLOUR_WEIGHTS[c]) for c in draw.colours))
    others = tuple((c, COLOUR_WEIGHTS[c]) for c in draw.colours if c != base_name)
    accent_name = _weighted(rng, others)
    base, accent = LAUNDRY_COLOURS[base_name], LAUNDRY_COLOURS[accent_name]
    kind = _weighted(rng, draw.pattern_weights)
    pattern = _pattern(rng, kind, base, accent, width, length)
    return GarmentSpec(width, length, mass, (*base, 1.0), None if kind == "plain" else pattern)


def laundry_garments(
    count: int, rng: np.random.Generator, draw: LaundryDraw = LaundryDraw()
) -> tuple[GarmentSpec, ...]:
    """``count`` laundry garments (see the module docstring), in drop order."""
    if not (1 <= count <= MAX_GARMENTS):
        raise TwinInputError(f"options: garments: expected 1..{MAX_GARMENTS}, found {count}")
    return tuple(laundry_garment(rng, draw) for _ in range(count))
