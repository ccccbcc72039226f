"""The clothes-separation POMDP: model, checks, file formats, belief, solvers.

Imports no other project package and never pybullet (DESIGN.md).
"""
