"""Where everything stands: the fixed geometry of the twin's workcell (world frame, metres).

World frame: z up, the table top at ``z = 0``; the robot base stands at the
origin at the table's near edge and the table extends along +x.  Seen from
the robot, *left* is +y and *right* is -y (the paper's left and right areas).
The basket stands beyond the right area's far side.  The camera hangs above
the table centre looking straight down (OpenCV axes: image right = world -y,
image down = world -x), so the left area is on the left of the picture.

The arm's reach bounds this layout: with the hand pointing down, the KUKA
iiwa (base 0.03 m behind the table's near edge line x = 0) reaches the areas'
far corners only below the carrying height, and cannot point the hand down
closer than about 0.35 m to its base; the areas, the basket and the home
pose lie inside what it reaches (checked point by point while building it).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from perception.frame import AreaBounds, TableGeometry

#: Table top height (world z, metres).
TABLE_TOP_Z = 0.0
#: Table top rectangle: x_min, x_max, y_min, y_max (metres).
TABLE_EXTENT = (0.10, 0.86, -0.50, 0.50)
#: Floor height (world z, metres): garments dropped off the table land here.
FLOOR_Z = -0.75
#: Table thickness below the top (metres): a solid block down to the floor, so
#: soft bodies cannot tunnel through it.
TABLE_THICKNESS = TABLE_TOP_Z - FLOOR_Z

LEFT_AREA = AreaBounds(x_min=0.34, x_max=0.66, y_min=0.04, y_max=0.30)
RIGHT_AREA = AreaBounds(x_min=0.34, x_max=0.66, y_min=-0.30, y_max=-0.04)


@dataclass(frozen=True)
class BasketGeometry:
    """An open box: inner floor rectangle, floor height and wall height (metres, world)."""

    x_min: float
    x_max: float
    y_min: float
    y_max: float
    floor_z: float
    wall_height: float

    @property
    def centre(self) -> NDArray[np.float64]:
        """(3,) centre of the opening, metres."""
        return np.array(
            [(self.x_min + self.x_max) / 2, (self.y_min + self.y_max) / 2, self.floor_z]
        )

    def contains(self, point: NDArray[np.float64]) -> bool:
        """Is the (3,) world point inside the basket volume?"""
        x, y, z = (float(v) for v in point)
        return (
            self.x_min <= x <= self.x_max
            and self.y_min <= y <= self.y_max
            and self.floor_z - 0.05 <= z <= self.floor_z + self.wall_height
        )


BASKET = BasketGeometry(
    x_min=0.12, x_max=0.44, y_min=-0.82, y_max=-0.54, floor_z=-0.25, wall_height=0.30
)

#: Robot base position (world, metres).
ROBOT_BASE = (-0.06, 0.0, 0.0)

#: Camera optical centre (world, metres), looking straight down at the table centre.
CAMERA_POSITION = (0.52, 0.0, 0.90)


def table_geometry() -> TableGeometry:
    """The table top height and the two areas, in perception's record."""
    return TableGeometry(top_z=TABLE_TOP_Z, left=LEFT_AREA, right=RIGHT_AREA)


def area_centre(area: AreaBounds) -> NDArray[np.float64]:
    """(3,) centre of an area on the table top, metres."""
    return np.array([(area.x_min + area.x_max) / 2, (area.y_min + area.y_max) / 2, TABLE_TOP_Z])


def camera_pose() -> NDArray[np.float64]:
    """(4, 4) world_from_camera, OpenCV camera axes (x right, y down, z forward)."""
    pose = np.eye(4)
    # camera x = world -y, camera y = world -x, camera z = world -z
    pose[:3, :3] = np.array([[0.0, -1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, -1.0]])
    pose[:3, 3] = CAMERA_POSITION
    return pose


#: Flange position of the arm's home pose (world, metres): hand pointing down,
#: outside the camera's view, so captures see the whole table.
HOME_FLANGE = np.array([0.30, 0.40, 0.45])
#: Fingertip height above the table top while carrying, metres.
CARRY_HEIGHT_M = 0.28
#: Fingertip height above the table top when letting go over an area, metres.
DROP_HEIGHT_M = 0.10
#: Fingertip height above the basket floor when letting go into it, metres (below
#: the rim: the garment hanging from the hand comes to lie in the basket first).
BASKET_DROP_HEIGHT_M = 0.14
