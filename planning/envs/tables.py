"""What the clothes-model environments draw from: the model's own arrays, as inverse CDFs.

Every draw an environment makes is one of three distributions of the model:

- the start state, ``pomdp.initial_belief`` ``(S,)``;
- a step's next state jointly with what its grasp did,
  :func:`planning.clothes.outcome_table` ``(A, S, S, 4)`` (its sum over the
  outcome is ``pomdp.transition``, its expected reward ``pomdp.reward``);
- the observation, ``pomdp.observation`` ``(A, S, O)``.

Each row becomes the cumulative probabilities of its possible entries only
(:class:`SparseRows`: a grasp has a few of the ``4 S`` joint outcomes), so a
uniform ``u`` in [0, 1) picks the first entry whose cumulative probability
exceeds it.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from planning.clothes import (
    EMPTY,
    OUTCOMES,
    ClothesModel,
    load_clothes_model,
    outcome_rewards,
    outcome_table,
)
from planning.errors import PlanningInputError
from planning.model import FloatArray

IntArray = NDArray[np.int64]

_ROOT = Path(__file__).resolve().parents[2]
#: The model the environments use unless told otherwise: the one calibrated in the twin.
DEFAULT_MODEL = _ROOT / "models" / "twin.yaml"
#: The policy solved for :data:`DEFAULT_MODEL`.
DEFAULT_POLICY = _ROOT / "models" / "twin.policy"
#: Actions after which an episode is truncated (the bundled scenarios' budget).
DEFAULT_STEP_BUDGET = 40

N_OUTCOMES = len(OUTCOMES)


@dataclass(frozen=True, eq=False)
class SparseRows:
    """Rows of probability distributions, as cumulative probabilities of their possible entries.

    Attributes:
        cdf: ``(R, M)`` float64: row ``r``'s cumulative probabilities over its
            possible entries, the last one exactly 1.0, padded with 1.0 to the
            longest row's ``M`` entries.
        codes: ``(R, M)`` int64: the column (of the dense row) of each entry;
            padding repeats the row's last entry.
        widths: ``(R,)`` int64: possible entries per row (0 for an all-zero
            row, which draws column 0: the rows of a terminal state).
    """

    cdf: FloatArray
    codes: IntArray
    widths: IntArray

    @classmethod
    def of(cls, probabilities: FloatArray) -> SparseRows:
        """From dense rows ``(R, C)`` of non-negative probabilities (each summing to 1, or 0)."""
        p = np.asarray(probabilities, dtype=np.float64)
        possible = p > 0.0
        widths = possible.sum(axis=1).astype(np.int64)
        m = max(int(widths.max(initial=0)), 1)
        cdf = np.ones((len(p), m))
        codes = np.zeros((len(p), m), dtype=np.int64)
        for r, (row, mask) in enumerate(zip(p, possible, strict=True)):
            columns = np.flatnonzero(mask)
            if len(columns) == 0:
                continue
            cumulative = np.cumsum(row[columns])
            cumulative /= cumulative[-1]
            cumulative[-1] = 1.0  # so that every u < 1 falls inside the row
            cdf[r, : len(columns)] = cumulative
            codes[r, : len(columns)] = columns
            codes[r, len(columns) :] = columns[-1]
        return cls(cdf=cdf, codes=codes, widths=widths)

    def draw(self, rows: IntArray, uniforms: FloatArray) -> IntArray:
        """``(N,)`` columns, one drawn from each row of ``rows`` ``(N,)`` at ``uniforms``."""
        picked = (self.cdf[rows] <= uniforms[:, None]).sum(axis=1)
        drawn: IntArray = np.take_along_axis(self.codes[rows], picked[:, None], axis=1)[:, 0]
        return drawn

    def lists(self) -> tuple[list[list[float]], list[list[int]]]:
        """Per row, its cumulative probabilities and columns as Python lists (for ``bisect``)."""
        widths = [max(int(w), 1) for w in self.widths]
        cdf = [row[:w] for row, w in zip(self.cdf.tolist(), widths, strict=True)]
        codes = [row[:w] for row, w in zip(self.codes.tolist(), widths, strict=True)]
        return cdf, codes


@dataclass(frozen=True, eq=False)
class EnvTables:
    """A clothes model's distributions, ready to draw from.

    Attributes:
        n_actions: A.
        n_states: S = (K + 2)², also the number of observations.
        start: one row over the S states (b0).
        step: ``A * S`` rows, row ``a * S + s``, over ``4 S`` codes ``4 * s2 + c``:
            next state ``s2`` and outcome ``OUTCOMES[c]``.
        observe: ``A * S`` rows, row ``a * S + s2``, over the O observations.
        rewards: ``(4,)`` float64, the reward of each outcome.
        terminal: ``(S,)`` bool, the model's terminal states (the empty table).
        pairs: ``(S, 2)`` int64, state (or observation) index → ``(left, right)`` buckets.
    """

    n_actions: int
    n_states: int
    start: SparseRows
    step: SparseRows
    observe: SparseRows
    rewards: FloatArray
    terminal: NDArray[np.bool_]
    pairs: IntArray

    @classmethod
    def of(cls, model: ClothesModel) -> EnvTables:
        """The tables of ``model``."""
        pomdp = model.pomdp
        n_a, n_s = pomdp.n_actions, pomdp.n_states
        joint = outcome_table(model).reshape(n_a * n_s, n_s * N_OUTCOMES)
        pairs = np.array([model.buckets.pair(i) for i in range(n_s)], dtype=np.int64)
        return cls(
            n_actions=n_a,
            n_states=n_s,
            start=SparseRows.of(pomdp.initial_belief[None, :]),
            step=SparseRows.of(joint),
            observe=SparseRows.of(pomdp.observation.reshape(n_a * n_s, pomdp.n_observations)),
            rewards=np.array(outcome_rewards(model.rewards), dtype=np.float64),
            terminal=np.array(pomdp.terminal, dtype=bool),
            pairs=pairs,
        )


def load_env_model(path: str | os.PathLike[str]) -> ClothesModel:
    """The clothes model of a statistics file, checked to be fit for an environment.

    Raises:
        PlanningInputError: naming the file and the field: the file's own
            errors, or a start belief that gives the empty table (where an
            episode would start terminated) a probability.
    """
    model = load_clothes_model(path)
    p_empty = float(model.pomdp.initial_belief[EMPTY])
    if p_empty > 0.0:
        raise PlanningInputError(
            f"{path}: initial_belief: expected no probability on the empty table "
            f"(an episode would start terminated), found {p_empty:g}"
        )
    return model
