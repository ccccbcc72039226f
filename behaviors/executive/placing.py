"""Where to let go of a garment carried to the other area.

A garment held at one of its edges hangs from the hand, and when it is let go
it lies again much as it lay before, spread on the same side of the grasp
point (measured in the twin: six large garments moved by a deep grasp at a
corner, dropped with the hand over the target area's centre, lay 0.4-5.6 cm
over the area's edge, each on the side away from where it was held).  So the
hand lets go offset from the target area's centre by where the grasp point lay
from the centre of the cloth seen around it: the cloth then lands around the
centre.
"""

from __future__ import annotations

from behaviors.executive.ports import GraspPoint


def drop_offset(point: GraspPoint, cloth_centre: tuple[float, float] | None) -> tuple[float, float]:
    """``(dx, dy)`` metres: the grasp point's place from the grasped cloth's centre
    (``(0, 0)`` when the centre is unknown).  The twin bounds it to keep the drop
    over the area (``twin.motions.MAX_DROP_OFFSET_M``)."""
    if cloth_centre is None:
        return (0.0, 0.0)
    return (round(point.x - cloth_centre[0], 4), round(point.y - cloth_centre[1], 4))
