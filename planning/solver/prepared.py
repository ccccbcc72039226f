"""The arrays every backup reuses, computed once per model.

Beliefs are handled unnormalised wherever possible: every bound used here is
positively homogeneous (``V(λ b) = λ V(b)``), so ``P(o | b, a) V(τ(b, a, o))``
is simply ``V`` of the unnormalised successor ``(b T_a) ⊙ O_a[:, o]``.

Where the transition matrices are sparse (:mod:`planning.solver.sparse`), a
belief's successors are computed and held on the states they can reach
only (:class:`Expansion`), and ``T[a] @ v`` over each state's successors.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from planning.model import POMDP, FloatArray
from planning.solver.sparse import SparseRows, SuccessorTable


@dataclass(frozen=True, eq=False)
class Expansion:
    """The successors of one belief, on the states they can reach.

    Attributes:
        columns: ``(C,)`` sorted states; every successor is zero elsewhere.
        x: ``(A, O, C)`` ``x[a, o, j] = P(o, columns[j] | b, a)``.
        dense: True if ``columns`` is every state (``0 … S−1``).
    """

    columns: NDArray[np.int64]
    x: FloatArray
    dense: bool
    _rows: dict[float, SparseRows] = field(default_factory=dict)

    def live_rows(self, threshold: float) -> SparseRows:
        """The rows ``x[a, o]`` of probability above ``threshold``, sparse, in ``(a, o)`` order.

        Computed once per threshold (not for dense expansions).
        """
        rows = self._rows.get(threshold)
        if rows is None:
            flat = self.x.reshape(-1, self.x.shape[2])
            live = flat[flat.sum(axis=1) > threshold]
            rows = self._rows[threshold] = SparseRows.of(live, self.columns)
        return rows

    def belief(self, action: int, observation: int, n_states: int) -> FloatArray:
        """The normalised successor belief ``τ(b, action, observation)``, ``(S,)``."""
        row = self.x[action, observation]
        if self.dense:
            dense: FloatArray = row / row.sum()
            return dense
        full = np.zeros(n_states)
        full[self.columns] = row / row.sum()
        return full


@dataclass(frozen=True, eq=False)
class Prepared:
    """A POMDP's arrays laid out for batched backups.

    Attributes:
        transition: ``(A, S, S)`` P(s2 | s, a).
        obs_t: ``(A, O, S)`` P(o | s2, a), observation axis before the state axis.
        reward: ``(A, S)`` expected immediate reward.
        discount: γ in (0, 1).
        initial_belief: ``(S,)``.
        table: the successors of each state where ``transition`` is sparse, else None.
    """

    transition: FloatArray
    obs_t: FloatArray
    reward: FloatArray
    discount: float
    initial_belief: FloatArray
    table: SuccessorTable | None = None

    @classmethod
    def of(cls, model: POMDP) -> Prepared:
        """Lay out ``model``'s arrays (copies; C-contiguous float64)."""
        transition = np.ascontiguousarray(model.transition, dtype=np.float64)
        return cls(
            transition=transition,
            obs_t=np.ascontiguousarray(model.observation.transpose(0, 2, 1), dtype=np.float64),
            reward=np.ascontiguousarray(model.reward, dtype=np.float64),
            discount=float(model.discount),
            initial_belief=np.ascontiguousarray(model.initial_belief, dtype=np.float64),
            table=SuccessorTable.of(transition),
        )

    @property
    def shape(self) -> tuple[int, int, int]:
        """``(A, S, O)``."""
        n_a, n_o, n_s = self.obs_t.shape
        return n_a, n_s, n_o

    def successors(self, belief: FloatArray) -> FloatArray:
        """Unnormalised successors ``x[a, o, s2] = P(o, s2 | b, a)``; shape ``(A, O, S)``.

        ``x[a, o].sum()`` is P(o | b, a) and ``x[a, o] / x[a, o].sum()`` the
        updated belief.
        """
        predicted = belief @ self.transition  # (A, S): P(s2 | b, a)
        result: FloatArray = predicted[:, None, :] * self.obs_t
        return result

    def expand(self, belief: FloatArray) -> Expansion:
        """:meth:`successors` on the states they can reach (all of them without a table)."""
        if self.table is None:
            n_s = self.shape[1]
            return Expansion(np.arange(n_s), self.successors(belief), dense=True)
        columns, predicted = self.table.predict(belief)
        x = predicted[:, None, :] * self.obs_t[:, :, columns]
        return Expansion(columns, x, dense=False)

    def expect(self, values: FloatArray) -> FloatArray:
        """``E[a, s] = Σ_s2 T[a, s, s2] values[s2]`` for ``values`` ``(S,)``; ``(A, S)``."""
        if self.table is None:
            dense: FloatArray = self.transition @ values
            return dense
        return self.table.expect(values)

    def expect_one(self, action: int, values: FloatArray) -> FloatArray:
        """``T[action] @ values`` for ``values`` ``(S,)``; shape ``(S,)``."""
        if self.table is None:
            dense: FloatArray = self.transition[action] @ values
            return dense
        table = self.table
        sparse: FloatArray = (table.probability[action] * values[table.index[action]]).sum(axis=1)
        return sparse
