"""Each state's few successors, for models whose transition matrices are sparse.

SARSOP's TagAvoid has 870 states and at most 5 successors per state and
action (2.1 on average): a dense ``b @ T[a]`` costs S² multiply-adds per
action where the successors of the belief's support cost ``|supp b|·m``.
:class:`SuccessorTable` holds ``T`` per ``(a, s)`` over the at most ``m``
successors of ``s`` (padded with zero probabilities) and gives the
predictions restricted to the states they can reach, and ``T[a] @ v``.
Models whose states have many successors (more than :data:`SPARSE_SHARE`
of the states) keep their dense products: :meth:`SuccessorTable.of`
returns None for them.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from planning.model import FloatArray

#: Largest share of the states a state may have as successors for the table to be used.
SPARSE_SHARE = 1 / 16


@dataclass(frozen=True, eq=False)
class SuccessorTable:
    """``T[a, s, ·]`` over the successors of ``s``.

    Attributes:
        index: ``(A, S, m)`` the successors of ``(a, s)`` first, in state
            order, then padding (state 0 with probability 0).
        probability: ``(A, S, m)`` ``P(index[a, s, j] | s, a)``, 0 for padding.
    """

    index: NDArray[np.int64]
    probability: FloatArray

    @classmethod
    def of(cls, transition: FloatArray, share: float = SPARSE_SHARE) -> SuccessorTable | None:
        """The table of ``transition`` ``(A, S, S)``; None if a state has too many successors."""
        n_s = transition.shape[1]
        nonzero = transition > 0.0
        m = max(1, int(nonzero.sum(axis=2).max()))
        if m > share * n_s:
            return None
        order = np.argsort(~nonzero, axis=2, kind="stable")[:, :, :m]  # (A, S, m)
        probability = np.take_along_axis(transition, order, axis=2)
        index = np.where(probability > 0.0, order, 0).astype(np.int64)
        return cls(np.ascontiguousarray(index), np.ascontiguousarray(probability))

    def expect(self, values: FloatArray) -> FloatArray:
        """``E[a, s] = Σ_s2 T[a, s, s2] values[a, s2]``; ``values`` ``(A, S)`` or ``(S,)``.

        Returns ``(A, S)``.
        """
        if values.ndim == 1:
            gathered = values[self.index]  # (A, S, m)
        else:
            rows = np.arange(len(values))[:, None, None]
            gathered = values[rows, self.index]  # (A, S, m)
        result: FloatArray = (self.probability * gathered).sum(axis=2)
        return result

    def predict(self, belief: FloatArray) -> tuple[NDArray[np.int64], FloatArray]:
        """``(columns (C,), predicted (A, C))``: ``b @ T[a]`` on the states it can reach.

        ``columns`` is sorted: every state some action can reach from the
        support of ``belief`` ``(S,)``; ``predicted[a, j]`` is
        ``P(columns[j] | b, a)`` (zero where only other actions reach it).
        """
        n_a = self.index.shape[0]
        support = np.flatnonzero(belief)
        index = self.index[:, support, :]  # (A, k, m)
        weight = self.probability[:, support, :] * belief[support, None]  # (A, k, m)
        live = weight > 0.0
        columns = np.unique(index[live])
        position = np.searchsorted(columns, index)
        position = np.minimum(position, len(columns) - 1)  # padding: its weight is 0
        flat = position + len(columns) * np.arange(n_a)[:, None, None]
        sums = np.bincount(flat[live], weights=weight[live], minlength=n_a * len(columns))
        predicted: FloatArray = sums.astype(np.float64).reshape(n_a, len(columns))
        return columns, predicted


@dataclass(frozen=True, eq=False)
class SparseRows:
    """Unnormalised beliefs held by their non-zero entries, row after row.

    Within a row the entries are in state order.

    Attributes:
        starts: ``(L,)`` the first entry of each row (every row has one at least).
        states: ``(nnz,)`` the state of each entry.
        data: ``(nnz,)`` its probability (unnormalised).
    """

    starts: NDArray[np.int64]
    states: NDArray[np.int64]
    data: FloatArray

    @classmethod
    def of(cls, rows: FloatArray, columns: NDArray[np.int64]) -> SparseRows:
        """The rows ``(L, C)`` on ``columns`` ``(C,)``; each row needs a non-zero entry."""
        row, column = np.nonzero(rows)
        starts = np.searchsorted(row, np.arange(rows.shape[0]))
        return cls(starts.astype(np.int64), columns[column], rows[row, column])

    @classmethod
    def of_entries(cls, states: NDArray[np.int64], data: FloatArray) -> SparseRows:
        """Rows of ``states`` / ``data`` ``(L, w)`` (each row's states sorted; zeros dropped)."""
        row, entry = np.nonzero(data)
        starts = np.searchsorted(row, np.arange(data.shape[0]))
        return cls(starts.astype(np.int64), states[row, entry], data[row, entry])

    def __len__(self) -> int:
        return len(self.starts)

    def dot(self, matrix: FloatArray) -> FloatArray:
        """``matrix @ rowsᵀ`` for ``matrix`` ``(N, S)``; shape ``(N, L)``."""
        products = matrix[:, self.states] * self.data  # (N, nnz)
        result: FloatArray = np.add.reduceat(products, self.starts, axis=1)
        return result
