"""Perception on RGB-D frames: point clouds, table areas, grasp points, counts.

Works on arrays and open3d point clouds from any RGB-D camera; imports no
pybullet and no planning (DESIGN.md).
"""
