"""The prediction step ``b T[a]`` for a batch of beliefs, each taking its own action.

Each action's ``(S, S)`` matrix is used dense (one BLAS product per action
taken) or, when at most :data:`SPARSE_DENSITY` of it is non-zero, as its
non-zero entries sorted by column: the products ``b(s) T[a, s, s2]`` are
summed per column with ``np.add.reduceat``, ``E_a × nnz`` multiply-adds
instead of ``E_a × S²`` (SARSOP's TagAvoid: 2.1 non-zeros per row of 870).
Never the ``(E, S, S)`` gather of every row's matrix.

:func:`predictor` caches a model's :class:`Predictor` (a weak reference:
the cache goes with the model).
"""

from __future__ import annotations

import weakref
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from planning.model import POMDP, FloatArray

#: Share of non-zero entries up to which an action's matrix is used sparse.
SPARSE_DENSITY = 1 / 16


@dataclass(frozen=True, eq=False)
class _Sparse:
    rows: NDArray[np.int64]  # (nnz,) source state of each entry, entries sorted by column
    values: FloatArray  # (nnz,)
    starts: NDArray[np.int64]  # (C,) first entry of each non-empty column
    columns: NDArray[np.int64]  # (C,) those columns


@dataclass(frozen=True, eq=False)
class Predictor:
    """``b T[a]`` for batches, per action dense or sparse.

    Attributes:
        transition: ``(A, S, S)`` the model's matrices.
        sparse: per action, its non-zero entries, or None where it is used dense.
    """

    transition: FloatArray
    sparse: tuple[_Sparse | None, ...]

    @classmethod
    def for_transition(cls, transition: FloatArray) -> Predictor:
        """Choose dense or sparse for each ``transition[a]`` ``(S, S)``."""
        n_s = transition.shape[1]
        sparse: list[_Sparse | None] = []
        for matrix in transition:
            cols_rows = np.nonzero(matrix.T)  # sorted by column, then row
            if len(cols_rows[0]) > SPARSE_DENSITY * n_s * n_s:
                sparse.append(None)
                continue
            columns, rows = (np.asarray(i, dtype=np.int64) for i in cols_rows)
            change = np.flatnonzero(np.diff(columns)) + 1
            starts = np.concatenate([[0], change]).astype(np.int64)
            sparse.append(_Sparse(rows, matrix[rows, columns], starts, columns[starts]))
        return cls(transition, tuple(sparse))

    def products_per_belief(self) -> int:
        """Multiply-adds one belief's prediction costs at the most (the costliest action)."""
        n_s = self.transition.shape[1]
        return max(n_s * n_s if s is None else len(s.rows) for s in self.sparse)

    def predict(self, beliefs: FloatArray, actions: NDArray[np.int64]) -> FloatArray:
        """``(E, S)``: row ``e`` is ``beliefs[e] @ transition[actions[e]]``."""
        predicted = np.zeros_like(beliefs)
        for a in np.unique(actions):
            rows = np.flatnonzero(actions == a)
            entries = self.sparse[a]
            if entries is None:
                predicted[rows] = beliefs[rows] @ self.transition[a]
                continue
            products = beliefs[np.ix_(rows, entries.rows)] * entries.values  # (E_a, nnz)
            sums = np.add.reduceat(products, entries.starts, axis=1)  # (E_a, C)
            predicted[np.ix_(rows, entries.columns)] = sums
        return predicted


_CACHE: weakref.WeakKeyDictionary[POMDP, Predictor] = weakref.WeakKeyDictionary()


def predictor(model: POMDP) -> Predictor:
    """The (cached) :class:`Predictor` of ``model``."""
    cached = _CACHE.get(model)
    if cached is None:
        cached = Predictor.for_transition(np.asarray(model.transition, dtype=np.float64))
        _CACHE[model] = cached
    return cached
