"""The upper bound: sawtooth interpolation over belief–value points (Hauskrecht 2000).

Corner values ``c`` (S,) bound the value of each state; each point
``(b_k, v_k)`` with ``v_k < c · b_k`` lowers the bound near ``b_k``:

``V_U(x) = min( c·x + min_k (v_k − c·b_k) · min_{s: b_k(s)>0} x(s)/b_k(s),
               max_a F[a] · x )``

where ``F`` (A, S) are upper-bound alpha vectors (the fast informed bound).
Every term is positively homogeneous in ``x``, so unnormalised beliefs work.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from planning.model import FloatArray


class UpperBound:
    """Sawtooth points plus corner values plus upper-bound alpha vectors."""

    def __init__(self, corners: FloatArray, alphas: FloatArray) -> None:
        n_s = corners.shape[0]
        self.corners = corners.astype(np.float64).copy()
        self._alphas = alphas.astype(np.float64).copy()
        self._points = np.empty((64, n_s))
        self._inverse_t = np.empty((n_s, 64))
        self._deltas = np.empty(64)
        self._values = np.empty(64)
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
        corner = beliefs @ self.corners
        bound = np.minimum(corner, (beliefs @ self._alphas.T).max(axis=1))
        if self._n == 0:
            return bound
        # Only points whose support lies inside the rows' joint support can
        # lower the bound (elsewhere the ratio is 0), and only those columns matter.
        columns = np.flatnonzero((beliefs > 0.0).any(axis=0))
        inverse_t = self._inverse_t[:, : self._n]  # (S, K)
        outside = np.ones(len(self.corners), dtype=bool)
        outside[columns] = False
        useful = ~np.isfinite(inverse_t[outside]).any(axis=0)
        if not useful.any():
            return bound
        chosen = np.flatnonzero(useful)
        inverse_t = inverse_t[np.ix_(columns, chosen)]
        deltas = self._deltas[: self._n][chosen]
        ratio = np.full((beliefs.shape[0], len(chosen)), np.inf)
        term = np.empty_like(ratio)
        with np.errstate(invalid="ignore"):
            # ratio[m, k] = min over supp(b_k) of x(s) / b_k(s); 0·inf → NaN is skipped by fmin.
            for j, s in enumerate(columns):
                np.multiply(beliefs[:, s, None], inverse_t[j][None, :], out=term)
                np.fmin(ratio, term, out=ratio)
        ratio *= deltas
        saw = corner + ratio.min(axis=1)
        np.minimum(bound, saw, out=bound)
        return bound

    def add(self, belief: FloatArray, value: float) -> bool:
        """Add the point ``(belief, value)`` (belief normalised) if it lowers the bound there."""
        delta = value - float(belief @ self.corners)
        if delta >= 0.0 or value >= float(self.value(belief[None, :])[0]) - 1e-12:
            return False
        if self._n == len(self._points):
            grow = len(self._points)
            self._points = np.concatenate([self._points, np.empty_like(self._points[:grow])])
            self._inverse_t = np.concatenate(
                [self._inverse_t, np.empty_like(self._inverse_t)], axis=1
            )
            self._deltas = np.concatenate([self._deltas, np.empty(grow)])
            self._values = np.concatenate([self._values, np.empty(grow)])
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
        self._inverse_t[:, self._n] = inverse
        self._deltas[self._n] = delta
        self._values[self._n] = value
        self._n += 1
        return True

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
        self._inverse_t[:, :n] = self._inverse_t[:, : self._n][:, keep]
        self._deltas[:n] = self._deltas[: self._n][keep]
        self._values[:n] = self._values[: self._n][keep]
        self._n = n
