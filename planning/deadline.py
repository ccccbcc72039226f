"""The chance of separating every garment within the actions left, by rollouts on the model.

An episode has a step budget: when it runs out the episode fails, however
sure the belief is.  The alpha-vector policy maximises the discounted return
and does not count actions, so near the end of the budget it may keep moving
a pile it believes holds two garments when a remove, a gamble, is the only
way left to succeed.  :func:`success_within` estimates, by rollouts on the
clothes model, the probability that taking ``first`` and then following the
policy separates every garment within ``actions_left`` actions: every remove
takes exactly one garment, and the belief's P(empty table) reaches
``goal_threshold`` when the table is empty.  :func:`best_within` compares
every action on the same draws (common random numbers) and keeps the
policy's action unless another one is more likely to succeed by more than
``margin``.  This is a one-step rollout improvement of the policy for that
objective: exact rollouts could not do worse than the policy.

Shapes: ``S`` states, ``A`` actions, ``O`` observations, ``N`` rollouts.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

import numpy as np
from numpy.typing import NDArray

from planning.clothes import EMPTY, OTHERWISE, REMOVE_SEVERAL, ClothesModel, outcome_table
from planning.model import FloatArray

#: The floor of the belief update when a rollout's observation has zero likelihood
#: (as the executive's planner: ``planning.belief.update_with_floor``).
FLOOR = 1e-3


class BatchPolicy(Protocol):
    """A policy that acts on many beliefs at once (``planning.policy.AlphaVectorPolicy``)."""

    def action(self, belief: FloatArray) -> int:
        """Index of the action for one ``(S,)`` belief."""
        ...

    def actions(self, beliefs: FloatArray) -> NDArray[np.int64]:
        """``(N,)`` action indices for ``(N, S)`` beliefs."""
        ...


@dataclass(frozen=True, eq=False)
class RolloutTables:
    """The clothes model as cumulative tables to draw from.

    Attributes:
        step_cdf: ``(A, S, S * 4)``: the cumulative joint distribution of the next
            state and the grasp's outcome (``planning.clothes.OUTCOMES``), flattened
            as ``s2 * 4 + outcome``; the empty table stays empty.
        observation_cdf: ``(A, S, O)``: the cumulative P(o | s2, a).
        transition: ``(A, S, S)``; observation: ``(A, S, O)`` (the belief update's).
    """

    step_cdf: FloatArray
    observation_cdf: FloatArray
    transition: FloatArray
    observation: FloatArray

    @classmethod
    def of(cls, model: ClothesModel) -> RolloutTables:
        """The tables of ``model``."""
        joint = outcome_table(model).copy()
        joint[:, EMPTY, EMPTY, OTHERWISE] = 1.0
        n_a, n_s = joint.shape[:2]
        step_cdf = np.cumsum(joint.reshape(n_a, n_s, -1), axis=2)
        observation_cdf = np.cumsum(model.pomdp.observation, axis=2)
        return cls(
            step_cdf=step_cdf,
            observation_cdf=observation_cdf,
            transition=np.asarray(model.pomdp.transition),
            observation=np.asarray(model.pomdp.observation),
        )


def _draw(cdf_rows: FloatArray, u: FloatArray) -> NDArray[np.intp]:
    """Index drawn from each ``(N, K)`` cumulative row by its uniform ``u`` ``(N,)``."""
    top = cdf_rows[:, -1:]
    return np.minimum((cdf_rows < u[:, None] * top).sum(axis=1), cdf_rows.shape[1] - 1)


def _update(
    tables: RolloutTables, beliefs: FloatArray, actions: NDArray[np.intp], seen: NDArray[np.intp]
) -> FloatArray:
    """``(N, S)`` beliefs after each rollout's action and observation (Bayes, floor)."""
    predicted = np.einsum("ns,nst->nt", beliefs, tables.transition[actions])
    likelihood = tables.observation[actions, :, seen]
    posterior = predicted * likelihood
    total = posterior.sum(axis=1)
    lost = total <= 0.0
    if lost.any():
        n_s = beliefs.shape[1]
        floored = (1.0 - FLOOR) * predicted[lost] + FLOOR / n_s
        posterior[lost] = floored * likelihood[lost]
        total[lost] = posterior[lost].sum(axis=1)
    total = np.where(total > 0.0, total, 1.0)
    return posterior / total[:, None]


def success_within(
    tables: RolloutTables,
    policy: BatchPolicy,
    states: NDArray[np.intp],
    belief: FloatArray,
    first: int,
    draws: FloatArray,
    goal_threshold: float,
) -> float:
    """Fraction of rollouts that separate every garment within ``draws.shape[1]`` actions.

    Args:
        tables: the model's (:class:`RolloutTables`).
        policy: the policy followed after ``first``.
        states: ``(N,)`` the true states the rollouts start from (drawn from ``belief``).
        belief: ``(S,)`` the robot's belief now.
        first: the action taken first.
        draws: ``(N, T, 2)`` uniforms in [0, 1): the grasp's and the observation's per
            action; ``T`` is the actions left.
        goal_threshold: the belief's P(empty table) at which an episode ends as goal.
    """
    n, horizon = draws.shape[:2]
    state = states.copy()
    beliefs = np.repeat(belief[None, :], n, axis=0)
    running = np.ones(n, dtype=bool)
    success = np.zeros(n, dtype=bool)
    for t in range(horizon):
        idx = np.flatnonzero(running)
        if idx.size == 0:
            break
        if t == 0:
            act = np.full(idx.size, first, dtype=np.intp)
        else:
            act = policy.actions(beliefs[idx]).astype(np.intp)
        step = _draw(tables.step_cdf[act, state[idx]], draws[idx, t, 0])
        next_state, outcome = np.divmod(step, 4)
        seen = _draw(tables.observation_cdf[act, next_state], draws[idx, t, 1])
        beliefs[idx] = _update(tables, beliefs[idx], act, seen)
        state[idx] = next_state
        failed = outcome == REMOVE_SEVERAL
        goal = ~failed & (beliefs[idx, EMPTY] >= goal_threshold)
        success[idx[goal & (next_state == EMPTY)]] = True
        running[idx[failed | goal]] = False
    return float(success.mean())


@dataclass(frozen=True)
class DeadlineChoice:
    """What :func:`best_within` chose.

    Attributes:
        action: the action to take.
        policy_action: the policy's own action at this belief.
        success: ``(A,)`` the estimated P(every garment separated within the actions
            left) of taking each action first and then following the policy.
    """

    action: int
    policy_action: int
    success: FloatArray


def best_within(
    tables: RolloutTables,
    policy: BatchPolicy,
    belief: FloatArray,
    actions_left: int,
    rollouts: int,
    goal_threshold: float,
    rng: np.random.Generator,
    margin: float = 0.02,
) -> DeadlineChoice:
    """The action most likely to separate every garment within ``actions_left``
    actions (the policy's own unless another beats it by more than ``margin``),
    every action judged on the same ``rollouts`` draws from ``rng``."""
    cdf = np.cumsum(belief)
    states = np.minimum(
        np.searchsorted(cdf, rng.random(rollouts) * cdf[-1], side="right"), len(belief) - 1
    ).astype(np.intp)
    draws = rng.random((rollouts, actions_left, 2))
    n_actions = tables.step_cdf.shape[0]
    success = np.array(
        [
            success_within(tables, policy, states, belief, a, draws, goal_threshold)
            for a in range(n_actions)
        ]
    )
    own = int(policy.action(belief))
    best = int(np.argmax(success))
    action = best if success[best] > success[own] + margin else own
    return DeadlineChoice(action=action, policy_action=own, success=success)
