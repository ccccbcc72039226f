"""Baseline policies and bounds: MDP value iteration, QMDP, the fast informed bound.

- :func:`mdp_baseline` — the paper's MDP comparison: the MDP solved by value
  iteration, acted on the state the robot sees (a :class:`~planning.simulate.TrustingAgent`).
- :func:`qmdp_policy` / :func:`fib_policy` — alpha-vector policies from the
  QMDP and FIB vectors (one per action).  Their values are *upper* bounds,
  not values the policy achieves.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from planning.model import POMDP, FloatArray
from planning.policy import AlphaVectorPolicy
from planning.simulate import TrustingAgent
from planning.solver.bounds import fib_alphas, mdp_q_values, qmdp_alphas
from planning.solver.prepared import Prepared


@dataclass(frozen=True)
class UpperBounds:
    """Upper bounds at b0 computed without search (value units)."""

    mdp: float
    qmdp: float
    fib: float


def upper_bounds_at_b0(model: POMDP) -> UpperBounds:
    """MDP (``Σ_s b0(s) V_MDP(s)``), QMDP and FIB bounds at the initial belief."""
    prep = Prepared.of(model)
    b0 = prep.initial_belief
    q = mdp_q_values(prep)
    return UpperBounds(
        mdp=float(b0 @ q.max(axis=0)),
        qmdp=float((qmdp_alphas(prep) @ b0).max()),
        fib=float((fib_alphas(prep) @ b0).max()),
    )


def mdp_baseline(model: POMDP) -> TrustingAgent:
    """The MDP policy that trusts what it sees (value iteration, Q-values ``(A, S)``)."""
    q: FloatArray = mdp_q_values(Prepared.of(model))
    return TrustingAgent(model=model, q=q)


def qmdp_policy(model: POMDP) -> AlphaVectorPolicy:
    """QMDP: act by ``argmax_a Q_MDP(·, a) · b``."""
    alphas = qmdp_alphas(Prepared.of(model))
    return AlphaVectorPolicy.for_model(
        model, alphas, np.arange(model.n_actions, dtype=np.int64), provenance="QMDP"
    )


def fib_policy(model: POMDP) -> AlphaVectorPolicy:
    """Fast informed bound: act by ``argmax_a F_a · b``."""
    alphas = fib_alphas(Prepared.of(model))
    return AlphaVectorPolicy.for_model(
        model, alphas, np.arange(model.n_actions, dtype=np.int64), provenance="fast informed bound"
    )
