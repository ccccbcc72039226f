"""Point-based POMDP solving with lower and upper bounds (HSVI2 / SARSOP style).

``solve(model, SolverSettings(...)) -> SolveResult``; see :mod:`planning.solver.search`.
Baselines (MDP, QMDP, FIB) are in :mod:`planning.solver.baselines`.
"""

from planning.solver.search import SolveResult, SolverSettings, solve

__all__ = ["SolveResult", "SolverSettings", "solve"]
