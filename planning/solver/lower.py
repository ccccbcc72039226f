"""The lower bound: a growing set of alpha vectors, each tagged with its action.

``V_L(b) = max_i Γ[i] · b``.  Vectors are stored in a preallocated array that
doubles when full, so adding one is O(S) and evaluating is one matrix product.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from planning.model import FloatArray
from planning.solver.sparse import SparseRows

_DOMINANCE_TOLERANCE = 1e-12


class LowerBound:
    """A set of alpha vectors ``Γ`` (N, S) with actions ``(N,)``."""

    def __init__(self, alphas: FloatArray, actions: NDArray[np.int64]) -> None:
        n, n_s = alphas.shape
        capacity = max(64, 2 * n)
        self._alphas = np.empty((capacity, n_s))
        self._actions = np.empty(capacity, dtype=np.int64)
        self._alphas[:n] = alphas
        self._actions[:n] = actions
        self._n = n

    @property
    def alphas(self) -> FloatArray:
        """The vectors, ``(N, S)`` (a view: do not modify)."""
        return self._alphas[: self._n]

    @property
    def actions(self) -> NDArray[np.int64]:
        """The action of each vector, ``(N,)``."""
        return self._actions[: self._n]

    def __len__(self) -> int:
        return self._n

    def value(self, beliefs: FloatArray) -> FloatArray:
        """``max_i Γ[i] · x`` for each row ``x`` of ``beliefs`` (…, S) (unnormalised allowed)."""
        values: FloatArray = (beliefs @ self.alphas.T).max(axis=-1)
        return values

    def value_sparse(self, rows: SparseRows) -> FloatArray:
        """:meth:`value` of rows held sparse, ``(L,)``."""
        values: FloatArray = rows.dot(self.alphas).max(axis=0)
        return values

    def add(self, alpha: FloatArray, action: int) -> bool:
        """Add ``alpha`` unless a vector already dominates it pointwise.

        Vectors that ``alpha`` dominates pointwise are removed.  Returns True
        if it was added.
        """
        current = self.alphas
        if np.any(np.all(current >= alpha - _DOMINANCE_TOLERANCE, axis=1)):
            return False
        keep = ~np.all(current <= alpha + _DOMINANCE_TOLERANCE, axis=1)
        if not keep.all():
            self._compact(keep)
        if self._n == len(self._alphas):
            self._alphas = np.concatenate([self._alphas, np.empty_like(self._alphas)])
            self._actions = np.concatenate([self._actions, np.empty_like(self._actions)])
        self._alphas[self._n] = alpha
        self._actions[self._n] = action
        self._n += 1
        return True

    def prune(self, beliefs: FloatArray) -> int:
        """Keep only vectors that are best at one of ``beliefs`` (K, S); return how many left.

        The bound is unchanged at every belief in ``beliefs`` and stays a
        valid lower bound everywhere (a subset of valid vectors).
        """
        if len(beliefs) == 0:
            return self._n
        best = np.argmax(beliefs @ self.alphas.T, axis=1)
        keep = np.zeros(self._n, dtype=bool)
        keep[best] = True
        self._compact(keep)
        return self._n

    def _compact(self, keep: NDArray[np.bool_]) -> None:
        n = int(keep.sum())
        self._alphas[:n] = self._alphas[: self._n][keep]
        self._actions[:n] = self._actions[: self._n][keep]
        self._n = n
