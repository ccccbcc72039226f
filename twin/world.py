"""Named worlds: how hard the twin makes the task (grasps, camera, garments' looks).

- ``laundry`` (the hard world, the bundled scenarios'): grasps hold every
  layer the fingertips reach (:data:`twin.grasp_physics.LAUNDRY`), a camera
  like a Kinect v1 (:data:`twin.kinect.KINECT_V1`), garments drawn like
  laundry (:mod:`twin.laundry`: prints, stripes, shared colours, fabrics).
- ``clean`` (the world before, kept to compare): the top-layer pinch
  (:data:`twin.grasp_physics.CLEAN`), Gaussian depth noise only, one
  far-apart hue per garment.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field

import numpy as np

from twin import grasp_physics, kinect
from twin.config import (
    RIM_HEIGHT_M,
    GarmentSpec,
    Occlusion,
    TwinConfig,
    default_garments,
    make_config,
)
from twin.errors import TwinInputError
from twin.grasp_physics import GraspPhysics
from twin.kinect import KinectNoise
from twin.laundry import LaundryDraw, laundry_garments


@dataclass(frozen=True)
class World:
    """One world's settings.

    Attributes:
        name: ``laundry`` or ``clean``.
        grasps: fingertip depths and the grip rule.
        camera: what the camera adds to the rendered frame.
        laundry: how garments are drawn (None: the clean world's one hue each).
        rim_height_m: the upstand round the table top, metres (twin/layout.py).
    """

    name: str
    grasps: GraspPhysics
    camera: KinectNoise
    laundry: LaundryDraw | None = field(default=None)
    rim_height_m: float = RIM_HEIGHT_M

    def garments(self, count: int, rng: np.random.Generator) -> tuple[GarmentSpec, ...]:
        """``count`` garments drawn for this world (drop order)."""
        if self.laundry is None:
            return default_garments(count, rng)
        return laundry_garments(count, rng, self.laundry)

    def config(self, count: int, seed: int, occlusion: Occlusion, **options: object) -> TwinConfig:
        """A twin config of ``count`` garments drawn from ``seed`` for this world.

        As :func:`twin.config.make_config` does for the clean world (which it
        calls, so the clean world's configs are unchanged): the garments come
        from the seed's third child stream; a totally occluded pile's first
        garment is drawn small (0.10-0.13 m) so the others can hide it (its
        collar or pocket dropped if it no longer fits).
        """
        if self.laundry is None:
            return make_config(count, seed, occlusion, **options)
        rng = np.random.default_rng(np.random.SeedSequence(seed).spawn(3)[2])
        garments = self.garments(count, rng)
        if occlusion is Occlusion.TOTAL and count >= 2:
            w, h = (float(v) for v in rng.uniform(0.10, 0.13, size=2))
            garments = (shrunk(garments[0], w, h), *garments[1:])
        return TwinConfig(
            garments=garments,
            occlusion=occlusion,
            seed=seed,
            grasps=self.grasps,
            camera=self.camera,
            **{"rim_height_m": self.rim_height_m, **options},  # type: ignore[arg-type]
        )


def shrunk(garment: GarmentSpec, width_m: float, length_m: float) -> GarmentSpec:
    """``garment`` at a new size, its pattern dropped if it no longer fits on it."""
    small = dataclasses.replace(garment, width_m=width_m, length_m=length_m)
    try:
        small.validate("options", 0)
    except TwinInputError:
        return dataclasses.replace(small, pattern=None)
    return small


#: The laundry world's upstand round the table top, metres: a sorting table's raised
#: edge.  With the clean world's 3 cm lip, 9 of the 12 failures of the oracle on 100
#: partial piles were garments lost off the table in the first carry of the heap, over
#: every edge: slid off the carried heap at the transit's stop or off its side on the
#: way down, from 30-40 cm up.  With 12 cm and the gentler transit of
#: twin/grasp_physics.py the oracle separated 98 of the same 100 (docs/experiments.md).
LAUNDRY_RIM_HEIGHT_M = 0.12

WORLDS: dict[str, World] = {
    "laundry": World(
        "laundry", grasp_physics.LAUNDRY, kinect.KINECT_V1, LaundryDraw(), LAUNDRY_RIM_HEIGHT_M
    ),
    "clean": World("clean", grasp_physics.CLEAN, kinect.CLEAN, None),
}


def world_named(name: str, source: str = "options") -> World:
    """The world called ``name``.

    Raises:
        TwinInputError: no such world.
    """
    if name not in WORLDS:
        raise TwinInputError(
            f"{source}: world: expected one of {', '.join(WORLDS)}, found {name!r}"
        )
    return WORLDS[name]
