"""Where everything stands: the fixed geometry of the twin's workcell (world frame, metres).

World frame: z up, the table top at ``z = 0``; the robot base stands at the
origin at the table's near edge and the table extends along +x.  Seen from
the robot, *left* is +y and *right* is -y (the paper's left and right areas).
The basket stands beyond the right area's far side.  The camera hangs above
the table centre looking straight down (OpenCV axes: image right = world -y,
image down = world -x), so the left area is on the left of the picture.

The table top is the two areas, which meet at ``y = 0``, and a 2.5 cm margin
inside a low rim: cloth resting on the table lies in the left or the right
area, for perception and ground truth alike (twin/truth.py counts a garment
where most of its nodes lie; one that has no majority in either area but
still touches the table is *stray*).  The areas are 0.40 x 0.42 m, the
garments 0.14-0.20 m (``scenarios/``): a pile of five fits inside one area,
and a garment hanging from the hand, dropped at an area's centre, lands
inside it.

The arm's reach bounds this layout.  The KUKA iiwa of ``pybullet_data``
loaded at scale ``ARM_SCALE`` (twin/arm.py) reaches, with the hand pointing
down, an annulus about 0.55-1.10 m around its base at the table top; its
base stands 0.58 m before the areas' near edge so that both areas and the
basket lie inside it (measured on a 5 cm grid at the grasp and the carrying
heights; tests/twin check the corners).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from perception.frame import AreaBounds, TableGeometry

#: Table top height (world z, metres).
TABLE_TOP_Z = 0.0
#: Table top rectangle: x_min, x_max, y_min, y_max (metres): the union of the areas
#: and a margin of ``RIM_GAP_M`` round it, inside the rim.
RIM_GAP_M = 0.025
TABLE_EXTENT = (0.38 - RIM_GAP_M, 0.78 + RIM_GAP_M, -0.42 - RIM_GAP_M, 0.42 + RIM_GAP_M)
#: Floor height (world z, metres): garments dropped off the table land here.
FLOOR_Z = -0.75
#: Table thickness below the top (metres): a solid block down to the floor, so
#: soft bodies cannot tunnel through it.
TABLE_THICKNESS = TABLE_TOP_Z - FLOOR_Z

#: A rim round the table top, this thick (metres; its height is a world's:
#: ``TwinConfig.rim_height_m``): cloth dragged to the edge stays on the table instead
#: of sliding off it.  It stands ``RIM_GAP_M`` outside the areas: seen from the
#: camera, the top of a rim right at an area's edge lies up to 1.4 cm inside the area
#: (at |y| = 0.42 m), and perception took it for the area's highest cloth.
RIM_THICKNESS_M = 0.02

LEFT_AREA = AreaBounds(x_min=0.38, x_max=0.78, y_min=0.0, y_max=0.42)
RIGHT_AREA = AreaBounds(x_min=0.38, x_max=0.78, y_min=-0.42, y_max=0.0)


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
    x_min=0.10, x_max=0.46, y_min=-0.94, y_max=-0.56, floor_z=-0.12, wall_height=0.20
)

#: Robot base position (world, metres).
ROBOT_BASE = (-0.20, 0.0, 0.0)

#: Camera optical centre (world, metres), looking straight down at the table centre.
CAMERA_POSITION = (0.58, 0.0, 0.90)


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
#: between the right area and the basket, outside the camera's view (the camera
#: sees x >= 0.37 m and |y| <= 0.29 m at the fingertips' height there), so captures
#: see the whole table, and close to where most motions start and end.
HOME_FLANGE = np.array([0.26, -0.36, 0.50])
#: Fingertip height above the table top while carrying, metres.
CARRY_HEIGHT_M = 0.40
#: Fingertip height above the table top when letting go over an area, metres.
DROP_HEIGHT_M = 0.10
#: Fingertip height above the basket floor when letting go into it, metres (below
#: the rim: the garment hanging from the hand comes to lie in the basket first).
BASKET_DROP_HEIGHT_M = 0.14
