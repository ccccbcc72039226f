"""The clothes-separation POMDP (paper section III), built from a statistics file.

States are ``(n_left, n_right)``, each a garment-count bucket in
``0, 1, …, K, >K`` (:mod:`planning.buckets`; K is the statistics file's
``count_cap``, 3 by default as in the paper), index ``(K + 2) * n_left +
n_right``, named ``L{n_left}-R{n_right}`` (``>K`` written ``gt{K}``:
``L0-Rgt3``); ``L0-R0`` (the empty table) is terminal — absorbing, reward 0.
Observations are ``(seen_left, seen_right)`` with the same buckets and
indexing, named ``seen-L{i}-R{j}``.

Transition of action ``a`` from ``(n_left, n_right)``: with probability
``grasp[a][n_src, k]`` it takes ``k`` garments from its source area (column
``>K`` = K + 1 garments); a move adds them to the other area (an area in
``>K`` stays there), a remove puts them in the basket.  Taking from ``>K``
uses the statistics file's ``more_than_cap`` distribution of the actual
count ``m`` (default: exactly K + 1): ``m - k`` remain, re-bucketed.

Observation (the same after every action): ``P(seen_left, seen_right |
n_left, n_right) = observe["left"][n_left, seen_left] ·
observe["right"][n_right, seen_right]`` — the areas are independent.

Reward of ``a`` in ``s`` (expected over the grasp outcome): a remove that
takes 2 or more → ``remove_several`` (−100); exactly one → ``remove_one``
(+1), or ``remove_last`` (+5) if the table is then empty; everything else
(moves, a remove that takes nothing) → ``otherwise`` (−1).  Which of these
four a grasp outcome is (:data:`OUTCOMES`), jointly with the next state, is
:func:`outcome_table` (what a simulator draws from: the POMDP keeps only the
expectation).
"""

from __future__ import annotations

import os
from collections.abc import Iterator, Mapping
from dataclasses import dataclass
from types import MappingProxyType

import numpy as np

from planning.buckets import CountBuckets
from planning.checks import check_model
from planning.clothes_actions import ActionSpec
from planning.model import POMDP, FloatArray
from planning.statistics import Rewards, Statistics, read_statistics

__all__ = [
    "EMPTY",
    "OTHERWISE",
    "OUTCOMES",
    "REMOVE_LAST",
    "REMOVE_ONE",
    "REMOVE_SEVERAL",
    "ActionSpec",
    "ClothesModel",
    "build_clothes_model",
    "load_clothes_model",
    "outcome_rewards",
    "outcome_table",
]

#: Index of the terminal (empty-table) state, for every count cap.
EMPTY = 0

#: What a step's grasp did, as the rewards tell it apart, in index order:
#: anything but a remove that took garments, a remove that took one (the
#: table not emptied), one that took the last garment, one that took several.
OUTCOMES = ("otherwise", "remove_one", "remove_last", "remove_several")
OTHERWISE, REMOVE_ONE, REMOVE_LAST, REMOVE_SEVERAL = range(len(OUTCOMES))


@dataclass(frozen=True, eq=False)
class ClothesModel:
    """The clothes model: the action set, its tables, and the POMDP built from them.

    Attributes:
        buckets: the count buckets (cap K); ``B = K + 2`` below.
        actions: the action set; ``actions[a]`` is POMDP action ``a``.
        grasp: ``grasp[a]``, ``(B, B)`` float64: ``[n, k]`` = P(k garments taken |
            n present in the source area), buckets 0..>K (column ``>K`` = K + 1 taken).
        observe: ``{"left": (B, B), "right": (B, B)}`` float64: ``[n, j]`` =
            P(j seen | n present) in that area.
        more_than_cap: ``((m, P(m)), ...)``: the actual count behind ``>K``.
        rewards: the reward values used.
        pomdp: the POMDP (``B²`` states, ``len(actions)`` actions, ``B²`` observations).
        statistics: the parsed statistics file, with each table's provenance.
    """

    buckets: CountBuckets
    actions: tuple[ActionSpec, ...]
    grasp: tuple[FloatArray, ...]
    observe: Mapping[str, FloatArray]
    more_than_cap: tuple[tuple[int, float], ...]
    rewards: Rewards
    pomdp: POMDP
    statistics: Statistics

    @property
    def provenance(self) -> str:
        """Where the model came from (also ``pomdp.provenance``)."""
        return self.pomdp.provenance

    def action_index(self, name: str) -> int:
        """Index of the action called ``name``."""
        for i, spec in enumerate(self.actions):
            if spec.name == name:
                return i
        raise KeyError(f"no action named {name!r}")

    def sample_taken(self, action: int, present: int, rng: np.random.Generator) -> int:
        """Draw how many of ``present`` (exact count) garments ``action``'s grasp takes.

        The grasp table's row is that of the count's bucket; column ``>K`` means
        K + 1 garments (never more than are present).
        """
        row = self.grasp[action][self.buckets.bucket(present)]
        k = int(rng.choice(self.buckets.size, p=row))
        return min(k, present)

    def sample_seen(self, area: str, present: int, rng: np.random.Generator) -> int:
        """Draw the bucket (0..K+1) of garments seen in ``area`` holding ``present`` garments."""
        row = self.observe[area][self.buckets.bucket(present)]
        return int(rng.choice(self.buckets.size, p=row))


def _outcomes(
    n: int, row: FloatArray, buckets: CountBuckets, more_than_cap: tuple[tuple[int, float], ...]
) -> Iterator[tuple[int, int, int, float]]:
    """``(k taken, remaining bucket, remaining exact count, probability)`` from bucket ``n``."""
    counts = more_than_cap if n == buckets.size - 1 else ((n, 1.0),)
    for m, p_m in counts:
        for k in range(buckets.size):
            p = float(row[k]) * p_m
            if p > 0.0:
                yield k, buckets.bucket(m - k), m - k, p


def _steps(
    spec: ActionSpec,
    left: int,
    right: int,
    row: FloatArray,
    buckets: CountBuckets,
    more_than_cap: tuple[tuple[int, float], ...],
) -> Iterator[tuple[int, int, float]]:
    """``(next state, outcome index, probability)`` of ``spec`` from buckets ``(left, right)``.

    ``row`` is the action's grasp row for its source area's bucket; the state
    is not the empty table (that one is absorbing).  Outcomes of equal next
    state and index may repeat (one per count behind ``>K``).
    """
    size = buckets.size
    src, other = (left, right) if spec.source == "left" else (right, left)
    for k, rest, rest_count, p in _outcomes(src, row, buckets, more_than_cap):
        if spec.kind == "move":
            new_src, new_other, outcome = rest, min(other + k, size - 1), OTHERWISE
        else:
            new_src, new_other = rest, other
            if k == 0:
                outcome = OTHERWISE
            elif k == 1:
                outcome = REMOVE_LAST if rest_count == 0 and other == 0 else REMOVE_ONE
            else:
                outcome = REMOVE_SEVERAL
        new = (new_src, new_other) if spec.source == "left" else (new_other, new_src)
        yield buckets.index(*new), outcome, p


def outcome_rewards(rewards: Rewards) -> tuple[float, float, float, float]:
    """The reward of each of :data:`OUTCOMES`, in its order."""
    return (rewards.otherwise, rewards.remove_one, rewards.remove_last, rewards.remove_several)


def build_clothes_model(stats: Statistics) -> ClothesModel:
    """Build the POMDP of the module docstring from validated statistics."""
    buckets = stats.buckets
    size = buckets.size
    n_a, n_s = len(stats.actions), buckets.n_pairs
    transition = np.zeros((n_a, n_s, n_s))
    reward = np.zeros((n_a, n_s))
    rw = stats.rewards
    values = outcome_rewards(rw)
    grasp = tuple(table.probabilities for table in stats.grasp)
    for a, spec in enumerate(stats.actions):
        for left in range(size):
            for right in range(size):
                s = buckets.index(left, right)
                if s == EMPTY:
                    transition[a, s, s] = 1.0
                    continue
                src = left if spec.source == "left" else right
                by_reward: dict[float, float] = {}
                steps = _steps(spec, left, right, grasp[a][src], buckets, stats.more_than_cap)
                for s2, outcome, p in steps:
                    transition[a, s, s2] += p
                    r = values[outcome]
                    by_reward[r] = by_reward.get(r, 0.0) + p
                # one possible reward (every move) is kept exact, not summed
                possible = list(by_reward)
                reward[a, s] = (
                    possible[0] if len(possible) == 1 else sum(r * p for r, p in by_reward.items())
                )
    left_obs = stats.observe["left"].probabilities
    right_obs = stats.observe["right"].probabilities
    per_state = np.einsum("li,rj->lrij", left_obs, right_obs).reshape(n_s, n_s)
    observation = np.broadcast_to(per_state, (n_a, n_s, n_s)).copy()
    terminal = np.zeros(n_s, dtype=bool)
    terminal[EMPTY] = True
    provenance = f"clothes model {stats.name!r} built from {stats.path}"
    if stats.provenance:
        provenance += "\n" + stats.provenance.strip()
    pomdp = POMDP(
        states=buckets.state_names,
        actions=tuple(spec.name for spec in stats.actions),
        observations=buckets.observation_names,
        transition=transition,
        observation=observation,
        reward=reward,
        discount=stats.discount,
        initial_belief=stats.initial_belief.reshape(n_s).copy(),
        terminal=terminal,
        provenance=provenance,
    )
    check_model(pomdp, source=stats.path)
    return ClothesModel(
        buckets=buckets,
        actions=stats.actions,
        grasp=grasp,
        observe=MappingProxyType({a: t.probabilities for a, t in stats.observe.items()}),
        more_than_cap=stats.more_than_cap,
        rewards=rw,
        pomdp=pomdp,
        statistics=stats,
    )


def load_clothes_model(path: str | os.PathLike[str]) -> ClothesModel:
    """Read a statistics file (YAML or JSON) and build the clothes model.

    Raises:
        PlanningInputError: naming the file, the action/area and the cell.
    """
    return build_clothes_model(read_statistics(path))


def outcome_table(model: ClothesModel) -> FloatArray:
    """``(A, S, S, 4)`` float64: ``[a, s, s2, c]`` = P(next state ``s2`` and outcome
    ``OUTCOMES[c]`` | state ``s``, action ``a``) — the joint distribution behind the
    POMDP's ``transition`` (its sum over ``c``) and ``reward`` (its expectation under
    :func:`outcome_rewards`).  The empty table's rows are zero: it is terminal."""
    buckets = model.buckets
    size = buckets.size
    table = np.zeros((len(model.actions), buckets.n_pairs, buckets.n_pairs, len(OUTCOMES)))
    for a, spec in enumerate(model.actions):
        for left in range(size):
            for right in range(size):
                s = buckets.index(left, right)
                if s == EMPTY:
                    continue
                src = left if spec.source == "left" else right
                row = model.grasp[a][src]
                for s2, outcome, p in _steps(spec, left, right, row, buckets, model.more_than_cap):
                    table[a, s, s2, outcome] += p
    return table
