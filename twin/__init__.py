"""The PyBullet digital twin: table, arm and hand, soft-body garments, camera.

Imports neither planning nor behaviors (DESIGN.md).
"""
