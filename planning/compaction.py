"""Compacting a solved policy: keep the alpha vectors its simulated episodes use, anytime.

The greedy policy of a set of vectors ``Γ`` (N, S) is simulated on the model
from b0, in waves of episodes run in lockstep; at every belief met the
vector ``Γ`` picks there is kept (and b0's is kept first).  The episodes
follow the full policy, so the compacted policy acts exactly as the full one
on every belief met; only beliefs never met may be handled differently.

It stops by its own rule (``episodes`` consecutive episodes added no vector,
or ``rounds × episodes`` were run) or at ``deadline``, whichever comes first,
keeping the vectors found so far.  The clock is read once per simulated step,
and a step costs at most about :data:`STEP_PRODUCTS` multiply-adds, so it
stops within one step of its deadline.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from planning.model import POMDP, FloatArray
from planning.prediction import predictor
from planning.simulate import IntArray, bayes_update, default_horizon, draw

#: Multiply-adds one lockstep step may cost (beliefs × vectors and the prediction):
#: ~10 ms on one core.  It sets how many episodes a wave runs at once.
STEP_PRODUCTS = 1 << 24


@dataclass(frozen=True, eq=False)
class Compaction:
    """What :func:`compact_vectors` kept and how far it got.

    Attributes:
        keep: ``(K,)`` sorted indices of the vectors kept (b0's best among them).
        episodes: episodes simulated to their end or the horizon.
        steps: beliefs visited (decisions simulated), cut episodes included.
        complete: True if it stopped by its own rule, False if at the deadline.
    """

    keep: IntArray
    episodes: int
    steps: int
    complete: bool


def wave_size(n_states: int, n_vectors: int, prediction: int, episodes: int) -> int:
    """Episodes run in lockstep so that one step costs about :data:`STEP_PRODUCTS`
    (``prediction``: multiply-adds of one belief's prediction ``b T[a]``)."""
    per_episode = n_states * n_vectors + prediction
    return max(1, min(episodes, STEP_PRODUCTS // per_episode))


def compact_vectors(
    model: POMDP,
    alphas: FloatArray,
    vector_actions: IntArray,
    episodes: int = 2000,
    rounds: int = 3,
    seed: int = 0,
    deadline: float = math.inf,
    clock: Callable[[], float] = time.perf_counter,
) -> Compaction:
    """The vectors of ``alphas`` ``(N, S)`` that the greedy policy uses in simulated episodes.

    Args:
        model: the model the vectors were solved for.
        alphas: ``(N, S)`` alpha vectors; ``vector_actions``: ``(N,)`` their actions.
        episodes: stop once this many consecutive episodes added no vector.
        rounds: stop after ``rounds × episodes`` episodes at the most.
        seed: seeds the simulation (a wave holding every episode draws exactly
            what :func:`planning.simulate.simulate` draws with this seed).
        deadline: clock reading after which no further step is simulated.
        clock: seconds (``time.perf_counter`` by default; tests pass a fake one).
    """
    if episodes < 1 or rounds < 1:
        raise ValueError(
            f"compact_vectors: episodes and rounds must be ≥ 1, not {episodes}, {rounds}"
        )
    n_s = model.n_states
    kept = np.zeros(len(alphas), dtype=bool)
    kept[int(np.argmax(alphas @ model.initial_belief))] = True
    rng = np.random.default_rng(seed)
    horizon = default_horizon(model)
    wave = wave_size(n_s, len(alphas), predictor(model).products_per_belief(), episodes)
    done = steps = 0
    last_new = 0  # episodes done when a wave last added a vector
    while done < rounds * episodes and done - last_new < episodes:
        size = min(wave, rounds * episodes - done)
        added, taken, finished = _wave(
            model, alphas, vector_actions, kept, size, horizon, rng, deadline, clock
        )
        steps += taken
        if not finished:
            return Compaction(np.flatnonzero(kept), done, steps, complete=False)
        done += size
        if added:
            last_new = done
    return Compaction(np.flatnonzero(kept), done, steps, complete=True)


def _wave(
    model: POMDP,
    alphas: FloatArray,
    vector_actions: IntArray,
    kept: np.ndarray,
    size: int,
    horizon: int,
    rng: np.random.Generator,
    deadline: float,
    clock: Callable[[], float],
) -> tuple[bool, int, bool]:
    """Run ``size`` episodes of the full greedy policy, marking in ``kept`` (N,) the
    vectors picked; ``(any added, steps taken, finished before the deadline)``."""
    before = int(kept.sum())
    states = draw(rng, np.tile(model.initial_belief, (size, 1)))
    beliefs = np.tile(model.initial_belief, (size, 1))
    alive = ~model.terminal[states]
    taken = 0
    for _ in range(horizon):
        if not alive.any():
            break
        if clock() > deadline:
            return int(kept.sum()) > before, taken, False
        live = np.flatnonzero(alive)
        best = np.argmax(beliefs[live] @ alphas.T, axis=1)
        kept[best] = True
        taken += len(live)
        actions = vector_actions[best]
        s = states[live]
        nxt = draw(rng, model.transition[actions, s])
        obs = draw(rng, model.observation[actions, nxt])
        beliefs[live] = bayes_update(model, beliefs[live], actions, obs)
        states[live] = nxt
        alive[live] = ~model.terminal[nxt]
    return int(kept.sum()) > before, taken, True
