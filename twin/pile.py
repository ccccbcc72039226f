"""The seeded pile generator: where each garment is dropped on the right area.

A plan gives every garment a drop pose; the twin drops them all at once and
steps until the pile is at rest: the 95th percentile of all nodes' speeds
stays below ``REST_SPEED_M_S`` and no garment's centre moves faster than
``REST_CENTROID_SPEED_M_S``, for ``REST_STEPS`` consecutive steps, within
``SETTLE_BUDGET_STEPS``.  (Not the maximum: in the deformable world a few
nodes in contact keep jittering at 0.05-0.2 m/s in about a third of the
steps of a pile that is otherwise still.)

- *partial* occlusion: the garments' centres are pushed out from the pile
  centre in evenly spread directions (radius 0.035-0.07 m, jittered; 0.06-0.10 m
  for piles of ``WIDE_PILE_FROM`` or more, which otherwise never come to rest), each
  tilted up to 0.45 rad so it crumples; every garment keeps a visible part.
- *total* occlusion: the smallest garment is dropped first, nearly flat, at
  the pile centre, and the others are dropped flat over it, aligned with it
  (turned 90 deg where that covers it better), centres within 5 mm, so it
  ends up fully hidden.

After settling, the twin checks the mode in the camera's segmentation (every
garment seen / at least one garment not seen at all); if it does not hold it rebuilds with
the generator's next draw, up to ``MAX_ATTEMPTS`` times, then up to
``FALLBACK_ATTEMPTS`` more at the after-an-action rest rule.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from twin import layout
from twin._pybullet import pb
from twin.cloth_mesh import wrinkle_heights
from twin.config import GarmentSpec, Occlusion

REST_SPEED_M_S = 0.03
#: No garment's centre may creep faster than this at rest, m/s.
REST_CENTROID_SPEED_M_S = 0.004
REST_STEPS = 20
SETTLE_BUDGET_STEPS = 2400
MAX_ATTEMPTS = 6
#: Draws made only once all MAX_ATTEMPTS were rejected, each accepted at the rest rule
#: the twin applies after every action (garment centres below 10 mm/s, not 4): in
#: three of fifty piles of ten (seeds 1037, 1042, 1045 of ``twin-10-partial``) the
#: draws not redrawn for crossing still crept at 5-8 mm/s after 2,400 steps.  A pile
#: built within MAX_ATTEMPTS is drawn exactly as before.
FALLBACK_ATTEMPTS = 4
#: A draw whose garments landed through each other deeper than this is redrawn,
#: metres (twin/penetration.py): crossed garments move as one from the start.
MAX_CROSSING_M = 0.0005
#: From this draw on a pile whose garments crossed is accepted: piles of five cross
#: on landing in most draws (4.5-7 mm; dropping them one at a time, each just over
#: the pile, crossed as often), piles of three in about one draw of six.
CROSSING_ATTEMPTS = 3
#: Partial piles: how far each garment's centre is pushed out from the pile centre,
#: metres (uniform in the range).
PARTIAL_RADIUS_M = (0.035, 0.07)
#: Partial piles of this many garments or more are spread wider: at 0.035-0.07 m a
#: pile of ten (0.14-0.19 m garments, cloth-on-cloth friction 0.6) stood 7 cm high
#: and its flanks kept sliding (garment centres creeping 2-3 mm per 100 steps after
#: 2,400), never at rest; at 0.06-0.10 m piles of eight and ten came to rest
#: within 600-1,700 steps in 3 of 4 draws (scratch runs, seeds 1-2).
WIDE_PILE_FROM = 7
WIDE_PARTIAL_RADIUS_M = (0.06, 0.10)
#: Fewest camera pixels a garment needs to count as visible in a partial pile.
MIN_VISIBLE_PIXELS = 150


#: Wrinkle amplitude of the garments' rest shapes, metres (twin/cloth_mesh.py).
WRINKLE_AMPLITUDE_M = 0.016


@dataclass(frozen=True)
class DropPose:
    """Where one garment starts falling: (3,) position (m) and xyzw orientation,
    and its rest shape's (n*n,) wrinkle heights (m)."""

    position: NDArray[np.float64]
    orientation: tuple[float, float, float, float]
    heights: NDArray[np.float64]


@dataclass(frozen=True)
class PilePlan:
    """Drop poses in garment order, and which garment must end hidden (-1: none)."""

    poses: tuple[DropPose, ...]
    hidden: int


def plan_pile(
    garments: tuple[GarmentSpec, ...],
    occlusion: Occlusion,
    rng: np.random.Generator,
    nodes_per_side: int,
) -> PilePlan:
    """Draw drop poses for the garments on the right area."""
    centre = layout.area_centre(layout.RIGHT_AREA)
    n = len(garments)
    hidden = -1
    order = list(range(n))
    if occlusion is Occlusion.TOTAL:
        hidden = min(order, key=lambda i: garments[i].width_m * garments[i].length_m)
        order.remove(hidden)
        order.insert(0, hidden)
    base_angle = rng.uniform(0, 2 * np.pi)
    hidden_yaw = 0.0
    poses: dict[int, DropPose] = {}
    z = layout.TABLE_TOP_Z + 0.015
    for rank, i in enumerate(order):
        g = garments[i]
        half = 0.5 * max(g.width_m, g.length_m)
        yaw = rng.uniform(0, np.pi)
        if occlusion is Occlusion.TOTAL:
            tilt = rng.uniform(-0.03, 0.03, size=2)
            offset = rng.uniform(-0.005, 0.005, size=2) if rank > 0 else np.zeros(2)
            if rank == 0:
                hidden_yaw = yaw
            else:  # cover the hidden garment: align with it, turned 90 deg if that fits better
                h = garments[hidden]
                straight = min(g.width_m - h.width_m, g.length_m - h.length_m)
                turned = min(g.length_m - h.width_m, g.width_m - h.length_m)
                turn = np.pi / 2 if turned > straight else 0.0
                yaw = hidden_yaw + turn + rng.uniform(-0.03, 0.03)
        else:
            tilt = rng.uniform(-0.45, 0.45, size=2)
            angle = base_angle + 2 * np.pi * rank / n + rng.uniform(-0.4, 0.4)
            low, high = PARTIAL_RADIUS_M if n < WIDE_PILE_FROM else WIDE_PARTIAL_RADIUS_M
            radius = rng.uniform(low, high) if n > 1 else 0.0
            offset = radius * np.array([np.cos(angle), np.sin(angle)])
        rise = half * float(np.max(np.abs(np.sin(tilt)))) + WRINKLE_AMPLITUDE_M
        position = np.array([centre[0] + offset[0], centre[1] + offset[1], z + rise])
        z += 2 * rise + 0.025
        q = pb.getQuaternionFromEuler([float(tilt[0]), float(tilt[1]), float(yaw)])
        heights = wrinkle_heights(nodes_per_side, g.width_m, g.length_m, WRINKLE_AMPLITUDE_M, rng)
        orientation = (float(q[0]), float(q[1]), float(q[2]), float(q[3]))
        poses[i] = DropPose(position, orientation, heights)
    return PilePlan(poses=tuple(poses[i] for i in range(n)), hidden=hidden)


def occlusion_holds(
    plan: PilePlan, garment_bodies: list[int], segmentation: NDArray[np.int32]
) -> bool:
    """Does the settled pile's camera segmentation meet the plan's occlusion mode?"""
    ids, counts = np.unique(segmentation, return_counts=True)
    seen = dict(zip(ids.tolist(), counts.tolist(), strict=True))
    if plan.hidden >= 0:  # total: at least one garment (usually the planned one) unseen
        return any(seen.get(body, 0) == 0 for body in garment_bodies)
    return all(seen.get(body, 0) >= MIN_VISIBLE_PIXELS for body in garment_bodies)
