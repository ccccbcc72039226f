"""The upper bound: sawtooth interpolation over belief–value points (Hauskrecht 2000).

Corner values ``c`` (S,) bound the value of each state; each point
``(b_k, v_k)`` with ``v_k < c · b_k`` lowers the bound near ``b_k``:

``V_U(x) = min( c·x + min_k (v_k − c·b_k) · min_{s: b_k(s)>0} x(s)/b_k(s),
               max_a F[a] · x )``

where ``F`` (A, S) are upper-bound alpha vectors (the fast informed bound).
Every term is positively homogeneous in ``x``, so unnormalised beliefs work.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from planning.model import FloatArray
from planning.solver.sparse import SparseRows

#: Elements of one block of the sawtooth's ratio computation at most.
_BLOCK = 1 << 18


class UpperBound:
    """Sawtooth points plus corner values plus upper-bound alpha vectors."""

    def __init__(self, corners: FloatArray, alphas: FloatArray, sparse: bool = False) -> None:
        """Corners ``(S,)``, alpha vectors ``(A, S)``; ``sparse``: every evaluation by
        :meth:`value_sparse` (for beliefs with few non-zeros among many states)."""
        n_s = corners.shape[0]
        self._sparse = sparse
        self.corners = corners.astype(np.float64).copy()
        self._alphas = alphas.astype(np.float64).copy()
        self._points = np.empty((64, n_s))
        self._inverse_t = np.empty((n_s, 0 if sparse else 64))
        self._deltas = np.empty(64)
        self._values = np.empty(64)
        self._sizes = np.empty(64, dtype=np.int64)
        #: Each point's support and ``1 / b_k(s)`` there, for :meth:`value_sparse`.
        self._supports: list[NDArray[np.int64]] = []
        self._inverses: list[FloatArray] = []
        self._point_index: _PointIndex | None = None
        self._n = 0

    def __len__(self) -> int:
        return self._n

    @property
    def points(self) -> FloatArray:
        """Beliefs of the points, ``(K, S)``."""
        return self._points[: self._n]

    @property
    def point_values(self) -> FloatArray:
        """Values of the points, ``(K,)``."""
        return self._values[: self._n]

    def value(self, beliefs: FloatArray) -> FloatArray:
        """Upper bound at each row of ``beliefs`` (m, S); shape ``(m,)``."""
        beliefs = np.atleast_2d(beliefs)
        if self._sparse:
            return self._value_via_sparse(beliefs)
        corner = beliefs @ self.corners
        bound = np.minimum(corner, (beliefs @ self._alphas.T).max(axis=1))
        if self._n == 0:
            return bound
        # Only points whose support lies inside the rows' joint support can
        # lower the bound (elsewhere the ratio is 0), and only those columns matter.
        states = np.flatnonzero((beliefs > 0.0).any(axis=0))
        inverse_t = self._inverse_t[states, : self._n]  # (C', K)
        useful = np.isfinite(inverse_t).sum(axis=0) == self._sizes[: self._n]
        if not useful.any():
            return bound
        chosen = np.flatnonzero(useful)
        inverse_t = inverse_t[:, chosen]
        rows = beliefs[:, states]  # (m, C')
        deltas = self._deltas[: self._n][chosen]
        ratio = np.full((rows.shape[0], len(chosen)), np.inf)
        block = max(1, _BLOCK // ratio.size)
        with np.errstate(invalid="ignore"):
            # ratio[m, k] = min over supp(b_k) of x(s) / b_k(s); 0·inf → NaN is skipped by fmin.
            for start in range(0, len(states), block):
                term = rows[:, start : start + block, None] * inverse_t[None, start : start + block]
                np.fmin(ratio, np.fmin.reduce(term, axis=1), out=ratio)
        ratio *= deltas
        saw = corner + ratio.min(axis=1)
        np.minimum(bound, saw, out=bound)
        return bound

    def _value_via_sparse(self, beliefs: FloatArray) -> FloatArray:
        """:meth:`value` by :meth:`value_sparse` (all-zero rows: 0)."""
        columns = np.arange(beliefs.shape[1])
        result = np.zeros(beliefs.shape[0])
        present = np.flatnonzero((beliefs != 0.0).any(axis=1))
        if len(present):
            result[present] = self.value_sparse(SparseRows.of(beliefs[present], columns))
        return result

    def value_sparse(self, rows: SparseRows) -> FloatArray:
        """:meth:`value` of rows held sparse, ``(L,)``.

        A point ``b_k`` lowers row ``x``'s bound by ``δ_k · min_{s ∈ supp b_k} x(s)/b_k(s)``,
        which is zero unless ``supp b_k ⊆ supp x``: so only the points whose
        first state (their *anchor*) is one of the row's states are candidates,
        and the ratio is taken over each candidate's own support.
        """
        states, data, starts = rows.states, rows.data, rows.starts
        corner = np.add.reduceat(self.corners[states] * data, starts)
        informed = rows.dot(self._alphas).max(axis=0)
        bound: FloatArray = np.minimum(corner, informed)
        if self._n == 0:
            return bound
        index = self._index()
        row_of = np.repeat(np.arange(len(rows)), np.diff(np.append(starts, len(states))))
        # Candidate (row, point) pairs: the points anchored at each of the row's states.
        first, count = index.anchor_ptr[states], np.diff(index.anchor_ptr)[states]
        pair_row = np.repeat(row_of, count)
        if not len(pair_row):
            return bound
        pair_point = index.by_anchor[_ragged_arange(first, count)]
        # Each pair's entries: the point's support.
        size = self._sizes[pair_point]
        entries = _ragged_arange(index.point_ptr[pair_point], size)
        # x_row(s) at each entry: looked up among the row's entries (sorted by row, then state).
        n_s = len(self.corners)
        keys = row_of * n_s + states
        wanted = np.repeat(pair_row, size) * n_s + index.states[entries]
        found = np.minimum(np.searchsorted(keys, wanted), len(keys) - 1)
        x = np.where(keys[found] == wanted, data[found], 0.0)
        terms = x * index.inverse[entries]
        pair_starts = np.cumsum(size) - size
        ratio = np.minimum.reduceat(terms, pair_starts)
        lowered = np.zeros(len(rows))
        np.minimum.at(lowered, pair_row, ratio * self._deltas[pair_point])
        np.minimum(bound, corner + lowered, out=bound)
        return bound

    def add(self, belief: FloatArray, value: float) -> bool:
        """Add the point ``(belief, value)`` (belief normalised) if it lowers the bound there."""
        delta = value - float(belief @ self.corners)
        if delta >= 0.0 or value >= float(self.value(belief[None, :])[0]) - 1e-12:
            return False
        if self._n == len(self._points):
            grow = len(self._points)
            self._points = np.concatenate([self._points, np.empty_like(self._points[:grow])])
            if not self._sparse:
                self._inverse_t = np.concatenate(
                    [self._inverse_t, np.empty_like(self._inverse_t)], axis=1
                )
            self._deltas = np.concatenate([self._deltas, np.empty(grow)])
            self._values = np.concatenate([self._values, np.empty(grow)])
            self._sizes = np.concatenate([self._sizes, np.empty(grow, dtype=np.int64)])
        with np.errstate(divide="ignore"):
            inverse = np.where(belief > 0.0, 1.0 / np.where(belief > 0.0, belief, 1.0), np.inf)
        if self._n:
            # Drop points whose value the new point alone already implies at their belief.
            points = self._points[: self._n]
            support = np.flatnonzero(belief > 0.0)
            ratio = (points[:, support] * inverse[support]).min(axis=1)
            implied = points @ self.corners + delta * ratio
            stale = implied <= self._values[: self._n] + 1e-12
            if stale.any():
                self._compact(~stale)
        self._points[self._n] = belief
        if not self._sparse:
            self._inverse_t[:, self._n] = inverse
        self._deltas[self._n] = delta
        self._values[self._n] = value
        support = np.flatnonzero(belief > 0.0)
        self._sizes[self._n] = len(support)
        self._supports.append(support)
        self._inverses.append(inverse[support])
        self._point_index = None
        self._n += 1
        return True

    def _index(self) -> _PointIndex:
        """The points' supports as one ragged array, and the points by anchor (built lazily)."""
        if self._point_index is None:
            n_s = len(self.corners)
            anchors = np.array([support[0] for support in self._supports], dtype=np.int64)
            by_anchor = np.argsort(anchors, kind="stable")
            self._point_index = _PointIndex(
                point_ptr=np.cumsum(self._sizes[: self._n]) - self._sizes[: self._n],
                states=np.concatenate(self._supports),
                inverse=np.concatenate(self._inverses),
                by_anchor=by_anchor,
                anchor_ptr=np.searchsorted(anchors[by_anchor], np.arange(n_s + 1)),
            )
        return self._point_index

    def set_corners(self, corners: FloatArray) -> None:
        """Lower the corner values to ``corners`` (element-wise min); recompute deltas."""
        np.minimum(self.corners, corners, out=self.corners)
        if self._n:
            self._deltas[: self._n] = self._values[: self._n] - self.points @ self.corners
            keep = self._deltas[: self._n] < 0.0
            if not keep.all():
                self._compact(keep)

    def _compact(self, keep: NDArray[np.bool_]) -> None:
        n = int(keep.sum())
        self._points[:n] = self._points[: self._n][keep]
        if not self._sparse:
            self._inverse_t[:, :n] = self._inverse_t[:, : self._n][:, keep]
        self._deltas[:n] = self._deltas[: self._n][keep]
        self._values[:n] = self._values[: self._n][keep]
        self._sizes[:n] = self._sizes[: self._n][keep]
        kept = np.flatnonzero(keep)
        self._supports = [self._supports[i] for i in kept]
        self._inverses = [self._inverses[i] for i in kept]
        self._point_index = None
        self._n = n


@dataclass(frozen=True, eq=False)
class _PointIndex:
    """The sawtooth points' supports, ragged, and the points sorted by anchor.

    Attributes:
        point_ptr: ``(K,)`` where each point's entries start in ``states``.
        states: ``(Σ|supp|,)`` each point's support, point after point.
        inverse: ``(Σ|supp|,)`` ``1 / b_k(s)`` at those states.
        by_anchor: ``(K,)`` the points sorted by their first support state.
        anchor_ptr: ``(S + 1,)`` the points anchored at ``s`` are
            ``by_anchor[anchor_ptr[s] : anchor_ptr[s + 1]]``.
    """

    point_ptr: NDArray[np.int64]
    states: NDArray[np.int64]
    inverse: FloatArray
    by_anchor: NDArray[np.int64]
    anchor_ptr: NDArray[np.int64]


def _ragged_arange(first: NDArray[np.int64], count: NDArray[np.int64]) -> NDArray[np.int64]:
    """``concatenate([arange(f, f + c) for f, c in zip(first, count)])``."""
    total = int(count.sum())
    offsets = np.repeat(first - (np.cumsum(count) - count), count)
    result: NDArray[np.int64] = offsets + np.arange(total)
    return result
