"""The fast informed bound's look-ahead, over each state's successors only.

``look_ahead(α)[a, s] = Σ_o max_a' Σ_s2 M[a, o, s, s2] α[a', s2]`` with
``M[a, o, s, s2] = P(s2 | s, a) P(o | s2, a)``.  Held dense, ``M`` has
A·O·S² entries: 0.9 GB for SARSOP's TagAvoid, 176 MB for the K = 8 clothes
model, and the product costs A·O·S²·A multiply-adds per iteration.  But a
state has few successors (TagAvoid: at most 5 of 870; K = 8: 19 of 100), so
``M`` is held per ``(a, s)`` over the ``m`` successors of ``s`` at the most,
``W[a, s, o, j] = P(succ_j | s, a) P(o | succ_j, a)`` (padded with zeros),
and one batched product ``W[a, s] @ α[:, succ]ᵀ`` costs A·S·O·m·A: the same
sums, in another order.  Where some state has more than half of the states as
successors (Hallway's goal resets anywhere) the dense ``M`` is used.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from planning.model import FloatArray
from planning.solver.prepared import Prepared


class InformedLookAhead:
    """``α (A', S) ↦ Σ_o max_a' M[a, o] α[a']``, an ``(A, S)`` array."""

    def __init__(self, prep: Prepared, successors_only: bool | None = None) -> None:
        """Hold ``M`` over successors or dense (None: successors if at most S/2 per state)."""
        n_a, n_s, _ = prep.shape
        counts = (prep.transition > 0.0).sum(axis=2)  # (A, S)
        m = int(counts.max())
        if successors_only is None:
            successors_only = 2 * m <= n_s
        self.joint: FloatArray | None = None
        self.weights: FloatArray | None = None
        self.successors: NDArray[np.int64] | None = None
        if not successors_only:
            self.joint = prep.transition[:, None, :, :] * prep.obs_t[:, :, None, :]
            return
        # The successors of each (a, s) first, in state order (a stable sort of "is zero").
        order = np.argsort(prep.transition <= 0.0, axis=2, kind="stable")[:, :, :m]
        probability = np.take_along_axis(prep.transition, order, axis=2)  # (A, S, m), 0-padded
        likelihood = prep.obs_t[np.arange(n_a)[:, None, None], :, order]  # (A, S, m, O)
        self.successors = order
        self.weights = (probability[..., None] * likelihood).transpose(0, 1, 3, 2)  # (A, S, O, m)

    def __call__(self, alphas: FloatArray) -> FloatArray:
        """The look-ahead of ``alphas`` ``(A', S)``; shape ``(A, S)``."""
        if self.joint is not None:
            projected = self.joint @ alphas.T  # (A, O, S, A')
            dense: FloatArray = projected.max(axis=3).sum(axis=1)
            return dense
        assert self.weights is not None and self.successors is not None
        values = alphas.T[self.successors]  # (A, S, m, A')
        projected = self.weights @ values  # (A, S, O, A')
        result: FloatArray = projected.max(axis=3).sum(axis=2)
        return result
