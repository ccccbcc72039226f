"""The Bayes belief update on a :class:`~planning.model.POMDP`.

``b'(s2) ∝ O[a, s2, o] · Σ_s b(s) T[a, s, s2]``

An observation the model deems impossible from the current belief
(``P(o | b, a) = 0``) never yields zeros or NaN: :func:`update` raises
:class:`ZeroLikelihoodError`.  The documented recovery, which the executive
uses and logs, is :func:`update_with_floor`: when (and only when) the exact
update fails, it mixes a uniform floor into the *predicted* belief,
``(1 - floor) · b T + floor / S``, and conditions that on the observation.
That says "the model's prediction may be wrong, with probability ``floor``,
in any way" — the least committal repair; it still fails (raises) if the
observation has zero probability in every state under that action.

The per-action arrays are cached per model (a weak reference: the cache goes
with the model), so an update on the 25-state clothes model costs a handful
of small numpy calls (a few microseconds).
"""

from __future__ import annotations

import weakref
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from planning.model import POMDP, FloatArray

__all__ = [
    "BeliefUpdater",
    "ZeroLikelihoodError",
    "observation_probabilities",
    "update",
    "update_with_floor",
    "updater",
]


class ZeroLikelihoodError(ValueError):
    """The observation has probability 0 under the belief and action.

    Attributes:
        action: index of the action taken.
        observation: index of the observation received.
    """

    def __init__(self, model: POMDP, action: int, observation: int) -> None:
        self.action = action
        self.observation = observation
        super().__init__(
            f"observation {model.observations[observation]!r} has probability 0 after "
            f"action {model.actions[action]!r} from this belief (failed belief update)"
        )


@dataclass(frozen=True, eq=False)
class BeliefUpdater:
    """Precomputed arrays for fast updates on one model.

    Attributes:
        model: the model.
        transition: ``(A, S, S)`` float64, C-contiguous ``T[a, s, s2]``.
        likelihood: ``(A, O, S)`` float64, C-contiguous ``O[a, s2, o]`` transposed,
            so ``likelihood[a, o]`` is a contiguous ``(S,)`` row.
    """

    model: POMDP
    transition: FloatArray
    likelihood: FloatArray

    @classmethod
    def for_model(cls, model: POMDP) -> BeliefUpdater:
        """Build the updater's arrays for ``model``."""
        transition = np.ascontiguousarray(model.transition, dtype=np.float64)
        likelihood = np.ascontiguousarray(np.swapaxes(model.observation, 1, 2), dtype=np.float64)
        return cls(model, transition, likelihood)

    def _check(self, belief: ArrayLike, action: int, observation: int) -> FloatArray:
        b = np.asarray(belief, dtype=np.float64)
        n_a, n_o, n_s = self.likelihood.shape
        if b.shape != (n_s,):
            raise ValueError(f"belief has shape {b.shape}, expected ({n_s},)")
        if not 0 <= action < n_a:
            raise ValueError(f"action index {action} out of range [0, {n_a})")
        if not 0 <= observation < n_o:
            raise ValueError(f"observation index {observation} out of range [0, {n_o})")
        return b

    def predict(self, belief: ArrayLike, action: int) -> FloatArray:
        """``(S,)``: the predicted belief ``b T[a]`` before the observation."""
        b = np.asarray(belief, dtype=np.float64)
        result: FloatArray = b @ self.transition[action]
        return result

    def update(self, belief: ArrayLike, action: int, observation: int) -> FloatArray:
        """``(S,)``: the posterior; raises :class:`ZeroLikelihoodError` if ``P(o|b,a) = 0``."""
        b = self._check(belief, action, observation)
        predicted = b @ self.transition[action]
        column = self.likelihood[action, observation]
        total = float(predicted @ column)
        if not total > 0.0:
            if total != total:  # NaN
                raise ValueError("belief contains NaN")
            raise ZeroLikelihoodError(self.model, action, observation)
        posterior: FloatArray = predicted * column
        posterior /= total
        return posterior

    def update_with_floor(
        self, belief: ArrayLike, action: int, observation: int, floor: float = 1e-3
    ) -> tuple[FloatArray, bool]:
        """See :func:`update_with_floor`."""
        if not 0.0 < floor <= 1.0:
            raise ValueError(f"floor must be in (0, 1], got {floor!r}")
        try:
            return self.update(belief, action, observation), False
        except ZeroLikelihoodError:
            pass
        b = self._check(belief, action, observation)
        n_s = b.shape[0]
        predicted = (1.0 - floor) * (b @ self.transition[action]) + floor / n_s
        column = self.likelihood[action, observation]
        total = float(predicted @ column)
        if not total > 0.0:
            raise ZeroLikelihoodError(self.model, action, observation)
        posterior: FloatArray = predicted * column / total
        return posterior, True


_CACHE: weakref.WeakKeyDictionary[POMDP, BeliefUpdater] = weakref.WeakKeyDictionary()


def updater(model: POMDP) -> BeliefUpdater:
    """The (cached) :class:`BeliefUpdater` of ``model``."""
    cached = _CACHE.get(model)
    if cached is None:
        cached = BeliefUpdater.for_model(model)
        _CACHE[model] = cached
    return cached


def update(model: POMDP, belief: ArrayLike, action: int, observation: int) -> FloatArray:
    """Bayes update of ``belief`` (``(S,)``) after ``action`` and ``observation`` (indices).

    Returns:
        ``(S,)`` float64, a distribution.

    Raises:
        ZeroLikelihoodError: if the observation has probability 0 (``P(o | b, a) = 0``).
        ValueError: if the belief's shape or an index is wrong.
    """
    return updater(model).update(belief, action, observation)


def update_with_floor(
    model: POMDP, belief: ArrayLike, action: int, observation: int, floor: float = 1e-3
) -> tuple[FloatArray, bool]:
    """Bayes update that recovers from an impossible observation.

    If :func:`update` succeeds its result is returned with ``recovered=False``.
    Otherwise the predicted belief is mixed with a uniform floor,
    ``(1 - floor) · b T[a] + floor / S``, then conditioned on the observation,
    and ``recovered=True`` is returned (the caller should log it).

    Returns:
        ``(belief, recovered)``: ``(S,)`` float64 distribution and whether the floor was used.

    Raises:
        ZeroLikelihoodError: if the observation is impossible in every state after ``action``.
        ValueError: if ``floor`` is not in (0, 1], or the belief's shape or an index is wrong.
    """
    return updater(model).update_with_floor(belief, action, observation, floor)


def observation_probabilities(model: POMDP, belief: ArrayLike, action: int) -> FloatArray:
    """``(O,)``: ``P(o | b, a)`` for every observation."""
    predicted = updater(model).predict(belief, action)
    result: FloatArray = predicted @ model.observation[action]
    return result
