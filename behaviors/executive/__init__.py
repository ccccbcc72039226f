"""The executive: the behaviour tree and its leaves, what they tick.

Motions, timeouts, the simulated clock, the blackboard keys, the ports to the
parts, and the planners behind the planning leaf.
"""
