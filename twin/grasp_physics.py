"""The numbers that decide what a closing hand holds, named once (the grip rule's inputs).

The grip rule itself is in :mod:`twin.hand` (``grip_mask``) and
:meth:`twin.scene.Twin.grip`: every garment with cloth (simulated nodes)
between the closing fingertips, from ``pad_reach_m`` below the tips up to
the height the fingers wrap, is held, whatever layer it lies in.  No
probability is drawn: which garments a grasp holds follows from where the
cloth lies when the hand closes.  Garments lying on or hanging from a held
one are not held; they ride along or slide off as the physics decides
(cloth–cloth friction: ``GraspPhysics.cloth_friction`` squared).

Two presets:

- :data:`LAUNDRY` (the hard world): the rule above; a shallow grasp's
  fingertips stop where they reach (they do not sweep a lone flat garment up
  from the table), so a shallow grasp on flat cloth can close on nothing, and
  a pinch on a pile holds every layer its fingertips reach.
- :data:`CLEAN` (the world before: a perfect single-layer singulator): a
  shallow or remove grasp holds only the garments whose highest node in the
  grip volume lies within ``top_layer_m`` of the highest one, and every
  grasp whose fingertips are down at the table sweeps up what lies flat.

What the values stand for and where they come from:

- cloth thickness: a garment's layer is ``twin.garments.COLLISION_MARGIN_M``
  (6 mm) on either side of its nodes, so two garments lying on each other
  have their nodes ~12 mm apart (measured in the twin's piles,
  ``perception.params.CountParams.step_m``); a real cloth is 1–3 mm thick,
  so depths below are measured in the twin's layers, not a real hand's
  millimetres (a 12 mm reach under the surface is "one layer down").
- finger pad: ``twin.hand.FINGER_HALF_WIDTH_M`` (12 mm, the BarrettHand
  BH8-280's finger is ~25 mm wide) and ``pad_reach_m`` (how far below the
  fingertip's nominal point the rounded pad pinches cloth).
- cloth–finger friction: the hand's links' default lateral friction (0.5,
  PyBullet's default; the anchors hold pinched nodes rigidly, so it acts only
  on cloth touching the fingers outside the pinch).
"""

from __future__ import annotations

from dataclasses import dataclass, field

from twin.errors import TwinInputError

#: Height above the fingertips over which closing fingers wrap and hold cloth, metres
#: (the clean world's; ``twin.hand.GRIP_HEIGHT_M``).
GRIP_HEIGHT_M = 0.025
#: Slack below the fingertips counted as inside the grip, metres (the clean world's).
GRIP_BELOW_M = 0.002


@dataclass(frozen=True)
class GraspPhysics:
    """Fingertip depths and pad reach per grasp kind (metres), and the world's rule.

    Attributes:
        shallow_below_m: a shallow move's fingertips stop this far under the
            grasp point (the surface seen there), metres.
        remove_below_m: the remove grasp's fingertips stop this far under its
            grasp point, metres.
        deep_clearance_m: a deep grasp's fingertips stop this high above the
            table top, metres.
        pad_reach_m: cloth this far below the fingertips is still pinched, metres.
        grip_height_m: how far above the fingertips the closing fingers wrap and
            hold cloth in a remove grasp, metres (the grip volume's height).
        deep_grip_height_m: the same for a deep grasp, whose fingers close from the
            table up: the cloth of a heap between the finger shafts is squeezed too,
            metres.
        min_pinch_m2: a deep or remove grasp holds a garment only with at least this
            much of its cloth in the grip volume, m² (its nodes there times its mesh
            cell's area): a fold's tip or a corner caught by the fingers slips out.
        shallow_grip_height_m, shallow_min_pinch_m2: the same for a shallow
            ("lifted") grasp, which closes its fingertips only: it pinches, it does
            not wrap, so it holds less cloth and needs more of it to hold.
        shallow_sweeps_table: a shallow grasp whose fingertips end down at the
            table (the point was low) sweeps up the cloth lying flat there, as a
            deep grasp does.
        remove_sweeps_table: the same for the remove grasp (its fingertips
            pressed to the table close on a flat lone garment).
        transit_accel_m_s2: how fast the loaded hand may speed up and slow down on
            its way to the other area or the basket, m/s² (the robot's choice for
            the cloth it handles).  A garment lying on the carried one, not held,
            rides along only while the transit accelerates less than cloth-on-cloth
            friction times g (``cloth_friction`` squared × 9.81 m/s²); faster, it
            slides off at the stop and may land beyond the table.
        top_layer_m: ``None`` in the hard world; a number makes shallow and
            remove grasps perfect singulators (the clean world): they hold only
            the garments whose highest node in the grip volume lies within this
            of the highest one, metres.
        cloth_friction: the garments' soft-body friction coefficient (PyBullet's
            ``frictionCoeff``).  The solver multiplies the two bodies'
            coefficients, so cloth on cloth slides at its square; the rigid
            bodies' lateral friction is scaled by ``twin.garments.FRICTION /
            cloth_friction`` so that cloth on the table, the hand and the basket
            keeps the friction it has at the default (0.6 × 0.5 = 0.30).
        source: where the values came from, for error messages.
    """

    shallow_below_m: float = 0.012
    remove_below_m: float = 0.008
    deep_clearance_m: float = 0.008
    pad_reach_m: float = GRIP_BELOW_M
    grip_height_m: float = GRIP_HEIGHT_M
    deep_grip_height_m: float = GRIP_HEIGHT_M
    min_pinch_m2: float = 0.0
    shallow_grip_height_m: float = GRIP_HEIGHT_M
    shallow_min_pinch_m2: float = 0.0
    shallow_sweeps_table: bool = False
    remove_sweeps_table: bool = True
    top_layer_m: float | None = None
    cloth_friction: float = 0.6
    # Stopping at full speed within a step flung cloth lying on the gripped garment beyond
    # the table (5-garment POMDP batch, seed 1019: 5 of 72 episodes lost a garment), hence
    # a ramp.  4 m/s² was set against a friction of 0.6 (0.6 g ≈ 5.9 m/s²), but PyBullet
    # multiplies the two bodies' coefficients: cloth on cloth slides above 0.36 g ≈ 3.5
    # m/s² in the clean world and 0.20 g ≈ 2.0 m/s² in the laundry world.
    transit_accel_m_s2: float = 4.0
    source: str = field(default="options", compare=False)

    def __post_init__(self) -> None:
        for name, value, low, high, unit in (
            ("shallow_below_m", self.shallow_below_m, 0.0, 0.05, " m"),
            ("remove_below_m", self.remove_below_m, 0.0, 0.05, " m"),
            ("deep_clearance_m", self.deep_clearance_m, 0.0, 0.03, " m"),
            ("pad_reach_m", self.pad_reach_m, 0.0, 0.02, " m"),
            ("grip_height_m", self.grip_height_m, 0.002, 0.05, " m"),
            ("deep_grip_height_m", self.deep_grip_height_m, 0.002, 0.09, " m"),
            ("min_pinch_m2", self.min_pinch_m2, 0.0, 0.02, " m"),
            ("shallow_grip_height_m", self.shallow_grip_height_m, 0.002, 0.05, " m"),
            ("shallow_min_pinch_m2", self.shallow_min_pinch_m2, 0.0, 0.02, " m"),
            ("cloth_friction", self.cloth_friction, 0.2, 1.0, ""),
            ("transit_accel_m_s2", self.transit_accel_m_s2, 0.5, 8.0, " m/s²"),
        ):
            if (
                isinstance(value, bool)
                or not isinstance(value, int | float)
                or not (low <= value <= high)
            ):
                raise TwinInputError(
                    f"{self.source}: grasps.{name}: expected a number in {low}..{high}{unit}, "
                    f"found {value!r}"
                )
        if self.top_layer_m is not None and not (0.0 <= self.top_layer_m <= 0.05):
            raise TwinInputError(
                f"{self.source}: grasps.top_layer_m: expected 0..0.05 m or none, "
                f"found {self.top_layer_m!r}"
            )

    def grip_volume(self, shallow: bool, deep: bool = False) -> tuple[float, float]:
        """(grip height, m; least pinched cloth, m²) of a shallow, a deep or a remove
        grasp (neither ``shallow`` nor ``deep``)."""
        if shallow:
            return self.shallow_grip_height_m, self.shallow_min_pinch_m2
        if deep:
            return self.deep_grip_height_m, self.min_pinch_m2
        return self.grip_height_m, self.min_pinch_m2

    def sweeps_table(self, remove: bool) -> bool:
        """Does a shallow (``remove=False``) or remove grasp down at the table sweep it?"""
        return self.remove_sweeps_table if remove else self.shallow_sweeps_table


#: The hard world (see the module docstring).  Fitted (docs/twin.md, "The two worlds") to the
#: paper's Table I (its action 9, a shallow grasp, piles of 1-3) and to a remove on a
#: pile of two taking both in >= 25 % of trials with a lone garment still removed every
#: time, from the grip columns ``clothsep bench fidelity`` records (every node under the
#: hand, its height above the fingertips), evaluated offline for pad reach, grip
#: heights and least pinch: first on 15 trials per row at 12 and 18 mm, then the shallow
#: pinch on 90 trials per row of seeds 2 and 3; each choice then measured by the bench
#: itself on a fresh seed.
LAUNDRY = GraspPhysics(
    shallow_below_m=0.012,
    remove_below_m=0.012,
    pad_reach_m=0.004,
    grip_height_m=0.025,
    # two thirds of the 0.09 m fingers.  At 0.025 m (the remove's) a deep grasp on a lone
    # garment the robot had moved, lying heaped with its cloth between the fingertips 3-6
    # cm up, took it in 20 of 30 calibration trials (seed 11, config-1 and config-2),
    # against 30 of 30 on a fresh one; of the 10 misses re-run at 0.05 m, 8 took it (the
    # two left had their cloth 5-6 cm up); at 0.06 m all 10 did
    deep_grip_height_m=0.06,
    min_pinch_m2=0.0015,
    shallow_grip_height_m=0.006,
    shallow_min_pinch_m2=0.003,
    # cloth on cloth 0.45² ≈ 0.20 (smooth cotton or polyester on itself, 0.2-0.3): at the
    # default 0.36 a pinch on three that held a lower garment carried the ones on it in
    # 14 of 17 (Table I, three present: one taken in 4 of 30, the paper's 30 %); at 0.20
    # one was taken in 11 of 30 and every cell of the rows for 1-3 present matched
    # (``bench fidelity --only action-9``, seed 5, 120 trials)
    cloth_friction=0.45,
    # below cloth-on-cloth friction x g (0.45² x 9.81 ≈ 2.0 m/s²): at 4 m/s² a garment
    # lying on the carried one, not held, slid off at the transit's stop and flew on over
    # the table's edge (twin/world.py, LAUNDRY_RIM_HEIGHT_M)
    transit_accel_m_s2=1.5,
)

#: The world before the hard-world change: shallow and remove grasps hold the top layer
#: only, and every grasp down at the table sweeps it (episodes byte for byte as before).
CLEAN = GraspPhysics(shallow_sweeps_table=True, remove_sweeps_table=True, top_layer_m=0.002)


#: The grasps a field shapes, where it is not all of them: ``shallow`` (a shallow
#: move's), ``remove`` (the remove's).  Every field not named here shapes the deep
#: grasps too, and deep grasps make every handled pile, so such a field shapes every
#: trial of a calibration.
FIELD_GRASPS: dict[str, frozenset[str]] = {
    "shallow_below_m": frozenset({"shallow"}),
    "shallow_grip_height_m": frozenset({"shallow"}),
    "shallow_min_pinch_m2": frozenset({"shallow"}),
    "shallow_sweeps_table": frozenset({"shallow"}),
    "remove_below_m": frozenset({"remove"}),
    "remove_sweeps_table": frozenset({"remove"}),
    "top_layer_m": frozenset({"shallow", "remove"}),
}

FIELDS = (
    "shallow_below_m",
    "remove_below_m",
    "deep_clearance_m",
    "pad_reach_m",
    "grip_height_m",
    "deep_grip_height_m",
    "min_pinch_m2",
    "shallow_grip_height_m",
    "shallow_min_pinch_m2",
    "shallow_sweeps_table",
    "remove_sweeps_table",
    "top_layer_m",
    "cloth_friction",
    "transit_accel_m_s2",
)


def grasp_physics_from_mapping(
    data: object, source: str, base: GraspPhysics = LAUNDRY
) -> GraspPhysics:
    """``base`` with the fields of a scenario's ``grasps:`` mapping replaced.

    Raises:
        TwinInputError: not a mapping, an unknown field, or a value out of range.
    """
    if not isinstance(data, dict):
        raise TwinInputError(f"{source}: grasps: expected a mapping of {', '.join(FIELDS)}")
    values: dict[str, object] = {}
    for key, value in data.items():
        if key not in FIELDS:
            raise TwinInputError(f"{source}: grasps.{key}: expected one of {', '.join(FIELDS)}")
        if key.endswith("_table") and not isinstance(value, bool):
            raise TwinInputError(f"{source}: grasps.{key}: expected true or false, found {value!r}")
        values[key] = value
    merged = {name: getattr(base, name) for name in FIELDS} | values
    return GraspPhysics(**merged, source=source)
