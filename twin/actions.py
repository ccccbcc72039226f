"""What a motion is asked to do: how deep to grasp and where to leave the cloth.

Kept apart from twin/motions.py (which needs PyBullet) so that the command
line can offer these choices without loading the simulator.
"""

from __future__ import annotations

import enum


class GraspDepth(enum.Enum):
    """The grasp's height modifier (paper Fig. 2d)."""

    DEEP = "deep"  # fingertips just above the table
    SHALLOW = "shallow"  # fingertips just below the surface at the grasp point


class Target(enum.Enum):
    """Where ``leave`` puts what the hand holds."""

    LEFT = "left"
    RIGHT = "right"
    BASKET = "basket"
