"""The twin's configuration records: garments, pile, camera and physics choices.

Every record is frozen and validated on construction; a bad value raises
:class:`twin.errors.TwinInputError` naming the field ("SOURCE: field: expected,
found").  ``source`` names where the values came from (a file or ``options``).
"""

from __future__ import annotations

import enum
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from twin.errors import TwinInputError
from twin.grasp_physics import CLEAN, GraspPhysics

if TYPE_CHECKING:  # numpy is imported where it is used: the command line's parser needs none
    import numpy as np

    from twin.appearance import Pattern  # imports numpy; only its methods are used here
    from twin.kinect import KinectNoise  # likewise

#: Distinct garment colours (RGBA, 0..1), far apart in hue so a colour histogram can
#: tell them apart: red, blue, green, yellow, purple, orange (hues 0, 221, 130, 53,
#: 280, 28 deg), then lime, cyan, violet, magenta (90, 175, 250, 320 deg): no two
#: closer than 24 deg (orange and yellow).
PALETTE: tuple[tuple[float, float, float, float], ...] = (
    (0.85, 0.10, 0.10, 1.0),
    (0.10, 0.35, 0.90, 1.0),
    (0.10, 0.70, 0.20, 1.0),
    (0.95, 0.85, 0.10, 1.0),
    (0.55, 0.15, 0.75, 1.0),
    (1.00, 0.50, 0.05, 1.0),
    (0.49, 0.85, 0.13, 1.0),
    (0.13, 0.85, 0.79, 1.0),
    (0.25, 0.13, 0.85, 1.0),
    (0.85, 0.13, 0.61, 1.0),
)

#: The most garments a twin holds (piles of up to ten: issue #13).
MAX_GARMENTS = len(PALETTE)


class Occlusion(enum.Enum):
    """How the pile hides its garments from the camera."""

    PARTIAL = "partial"  # every garment partly visible
    TOTAL = "total"  # at least one garment fully hidden under the others


class SoftWorld(enum.Enum):
    """PyBullet's two soft-body worlds (docs/twin.md compares them)."""

    DEFORMABLE = "deformable"  # resetSimulation(RESET_USE_DEFORMABLE_WORLD)
    CLASSIC = "classic"  # plain resetSimulation()


@dataclass(frozen=True)
class GarmentSpec:
    """One cloth: a rectangle of ``nodes_per_side`` x ``nodes_per_side`` simulated nodes.

    Attributes:
        width_m, length_m: flat size, metres (0.08 .. 0.5).
        mass_kg: total mass, kg (0.01 .. 1).  Very light cloth with the
            deformable solver's springs becomes unstable; 0.05-0.2 kg works.
        color: RGBA, each 0..1: the cloth's one colour when it has no ``pattern``.
        pattern: how it looks (twin/appearance.py): a texture of two colours drawn
            on the cloth instead of ``color``; None = plain ``color``.
    """

    width_m: float
    length_m: float
    mass_kg: float
    color: tuple[float, float, float, float]
    pattern: Pattern | None = None

    def validate(self, source: str, index: int) -> None:
        """Raise TwinInputError if a value is out of range."""
        where = f"{source}: garments[{index}]"
        for name, value, low, high in (
            ("width_m", self.width_m, 0.08, 0.5),
            ("length_m", self.length_m, 0.08, 0.5),
            ("mass_kg", self.mass_kg, 0.01, 1.0),
        ):
            if not (low <= value <= high):
                raise TwinInputError(f"{where}.{name}: expected {low}..{high}, found {value}")
        if len(self.color) != 4 or not all(0.0 <= c <= 1.0 for c in self.color):
            raise TwinInputError(f"{where}.color: expected 4 values in 0..1, found {self.color}")
        if self.pattern is not None:
            self.pattern.validate(source, index, (self.width_m, self.length_m))


def default_garments(count: int, rng: np.random.Generator) -> tuple[GarmentSpec, ...]:
    """``count`` garments with seeded sizes (0.14-0.20 m, the bundled scenarios' range)
    and the palette's colours."""
    if not (1 <= count <= MAX_GARMENTS):
        raise TwinInputError(f"options: garments: expected 1..{MAX_GARMENTS}, found {count}")
    sizes = rng.uniform(0.14, 0.20, size=(count, 2))
    masses = rng.uniform(0.06, 0.12, size=count)
    return tuple(
        GarmentSpec(float(w), float(h), float(m), PALETTE[i])
        for i, ((w, h), m) in enumerate(zip(sizes, masses, strict=True))
    )


#: The clean world's lip round the table top, metres (twin/layout.py has its place).
RIM_HEIGHT_M = 0.03


@dataclass(frozen=True)
class TwinConfig:
    """Everything that defines one twin episode's world.

    Attributes:
        garments: 1..MAX_GARMENTS (10) garment specs (in drop order: the first lies lowest).
        occlusion: partial or total occlusion pile.
        seed: the one seed of the run; pile layout and depth noise derive from it.
        depth_noise_m: depth noise standard deviation at 1 m range, metres
            (grows with range squared, like a Kinect); 0 = exact depth.
        world: which PyBullet soft-body world to build.
        nodes_per_side: cloth mesh resolution (nodes along each side, 4..16).
        spring_stiffness: cloth mass-spring elastic stiffness (N/m, deformable world only).
        time_step_s: physics step, seconds.  1/240 s is stable; 1/100 s explodes.
        gui: open PyBullet's GUI instead of DIRECT (needs a display).
        camera: what a Kinect v1 adds to the rendered frame (:mod:`twin.kinect`;
            its ``depth_std_m`` then replaces ``depth_noise_m``, which must be 0);
            None: Gaussian depth noise ``depth_noise_m`` only (the clean world's).
        grasps: the fingertip depths and the grip rule's world
            (:mod:`twin.grasp_physics`); default the clean world's.
        retire_in_basket: during a settle, take every garment lying wholly in the
            basket out of the simulation as soon as it does, at rest or still
            falling (its last node positions stay its truth), so that the settle
            waits only for the table's cloth.
            The deformable solver steps all cloth as one system, so a step costs in
            proportion to the garments simulated; out of the camera's view and
            touching nothing on the table, the basket's garments change no outcome
            but the numbers (a different, equally valid run).  Off by default.
        park_resting: while the hand carries cloth, take every garment at rest that
            it holds nothing of out of the solve (its nodes kept where they lie) and
            put it back, the same mesh at the same nodes, before the hand lowers its
            load onto the table and once the leave ends.  Off by default.
        rim_height_m: how high the upstand round the table top stands, metres
            (:data:`RIM_HEIGHT_M`, the clean world's lip, by default).
        source: where these values came from, for error messages.
    """

    garments: tuple[GarmentSpec, ...]
    occlusion: Occlusion = Occlusion.PARTIAL
    seed: int = 0
    depth_noise_m: float = 0.0
    world: SoftWorld = SoftWorld.DEFORMABLE
    nodes_per_side: int = 8
    spring_stiffness: float = 30.0
    time_step_s: float = 1.0 / 240.0
    gui: bool = False
    retire_in_basket: bool = False
    park_resting: bool = False
    grasps: GraspPhysics = CLEAN
    camera: KinectNoise | None = None
    rim_height_m: float = RIM_HEIGHT_M
    source: str = field(default="options", compare=False)

    def __post_init__(self) -> None:
        src = self.source
        if not (1 <= len(self.garments) <= MAX_GARMENTS):
            raise TwinInputError(
                f"{src}: garments: expected 1..{MAX_GARMENTS} garments, found {len(self.garments)}"
            )
        for i, garment in enumerate(self.garments):
            garment.validate(src, i)
        if self.occlusion is Occlusion.TOTAL and len(self.garments) < 2:
            raise TwinInputError(
                f"{src}: occlusion: 'total' needs at least 2 garments, found {len(self.garments)}"
            )
        if self.seed < 0:
            raise TwinInputError(f"{src}: seed: expected a non-negative integer, found {self.seed}")
        if not (0.0 <= self.depth_noise_m <= 0.05):
            raise TwinInputError(
                f"{src}: depth_noise_m: expected 0..0.05 m, found {self.depth_noise_m}"
            )
        if self.camera is not None:
            self.camera.validate(src)
            if self.depth_noise_m > 0:
                raise TwinInputError(
                    f"{src}: depth_noise_m: expected 0 with a Kinect camera (its depth_std_m), "
                    f"found {self.depth_noise_m}"
                )
        if not (4 <= self.nodes_per_side <= 16):
            raise TwinInputError(
                f"{src}: nodes_per_side: expected 4..16, found {self.nodes_per_side}"
            )
        if not (1.0 <= self.spring_stiffness <= 500.0):
            raise TwinInputError(
                f"{src}: spring_stiffness: expected 1..500 N/m, found {self.spring_stiffness}"
            )
        if not (0.01 <= self.rim_height_m <= 0.30):
            raise TwinInputError(
                f"{src}: rim_height_m: expected 0.01..0.30 m, found {self.rim_height_m}"
            )
        if not (1e-4 <= self.time_step_s <= 1.0 / 120.0):
            raise TwinInputError(
                f"{src}: time_step_s: expected 0.0001..1/120 s, found {self.time_step_s}"
            )


def make_config(
    n_garments: int,
    seed: int,
    occlusion: Occlusion = Occlusion.PARTIAL,
    **options: object,
) -> TwinConfig:
    """A config with default garments drawn from ``seed`` (the garment draw's own stream).

    For a totally occluded pile the first garment is drawn small (0.10-0.13 m)
    so that the others, dropped over it, can hide it completely.
    """
    import numpy as np

    rng = np.random.default_rng(np.random.SeedSequence(seed).spawn(3)[2])
    garments = default_garments(n_garments, rng)
    if occlusion is Occlusion.TOTAL and n_garments >= 2:
        w, h = (float(v) for v in rng.uniform(0.10, 0.13, size=2))
        garments = (GarmentSpec(w, h, garments[0].mass_kg, garments[0].color), *garments[1:])
    return TwinConfig(
        garments=garments,
        occlusion=occlusion,
        seed=seed,
        **options,  # type: ignore[arg-type]
    )
