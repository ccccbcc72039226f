"""Planner adapters: the POMDP alpha-vector policy and the paper's MDP baseline.

Both use the same model (states ``(n_left, n_right)``, the same actions);
they differ in how they treat perception:

- :class:`PomdpPlanner` keeps a belief, updated by Bayes' rule
  (``planning.belief.update_with_floor``: an observation the model deems
  impossible is handled by the planning package's documented floor recovery,
  and the step's ``belief_note`` says so), and asks an alpha-vector policy.
- :class:`DeadlinePlanner` is the POMDP planner that counts its actions: in
  the episode's last few it takes the action most likely, by rollouts on the
  model, to separate every garment before the step budget runs out.
- :class:`MdpPlanner` takes each perception as the truth (the paper's
  baseline, section IV-A): the belief is one-hot on the observed state and
  the action is the MDP policy's action for that state.

- :class:`RandomPlanner` is a *diagnostic* too: it keeps the POMDP
  planner's belief (so an episode still ends when the table is believed
  empty) but picks each action uniformly at random from the model's actions
  (seeded: the episode's planner stream).  Random episodes exercise every
  motion on every kind of pile: they are how physics faults are counted.
- :class:`OraclePlanner` is a *diagnostic*, not a planner of the paper: it
  reads the twin's ground truth (the one planner allowed to), believes the
  true state, removes from an area that holds exactly one garment and
  otherwise moves from the fuller area with the move most likely, by the
  model's grasp tables, to take exactly one garment.  What it reaches is the
  physics ceiling of the twin: what any planner could reach there.
- :class:`GreedyPlanner` is a *diagnostic* too, the planner that never
  doubts (DESIGN.md's sanity check: it must fail often): like the MDP
  baseline it takes each perception as the truth (one-hot on the state the
  observation's buckets name: seen ``(l, r)`` → state ``(l, r)``, so seeing
  nothing anywhere is the empty table and the episode ends), and it removes
  from an area as soon as it sees cloth there — the right area when both
  show cloth (the pile starts there) — and never moves.

The first perception of an episode comes before any action; the POMDP
planner keeps its prior ``b0`` then (the paper's Fig. 6 starts from ``b0``),
the MDP planner takes it as the state.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Protocol

import numpy as np
from numpy.typing import NDArray

from behaviors.executive.ports import BeliefStep, FloatArray, GroundTruth
from behaviors.executive.task import TaskAction
from planning.belief import update_with_floor
from planning.buckets import CountBuckets
from planning.clothes import ClothesModel
from planning.deadline import BatchPolicy, DeadlineChoice, RolloutTables, best_within
from planning.model import POMDP
from planning.simulate import observed_states


class PolicyLike(Protocol):
    """Anything with ``action(belief) -> int`` (``planning.policy.AlphaVectorPolicy``)."""

    def action(self, belief: FloatArray) -> int:
        """Index of the action for ``belief``."""
        ...


def bayes_step(
    pomdp: POMDP, belief: FloatArray, action: int | None, observation: int, floor: float
) -> BeliefStep:
    """The ``(S,)`` belief after ``action`` and ``observation`` by Bayes' rule with the
    floor recovery (its note says when it was used); before the first action
    (``action`` None) the prior is kept."""
    if action is None:
        return BeliefStep(np.array(belief, dtype=np.float64))
    posterior, recovered = update_with_floor(pomdp, belief, action, observation, floor=floor)
    note = f"zero-likelihood observation: floor {floor:g} recovery" if recovered else ""
    return BeliefStep(posterior, note)


class PomdpPlanner:
    """Belief update on the POMDP, action from an alpha-vector policy.

    Args:
        pomdp: the model (its observation indices must be the executive's,
            ``(K + 2) * left_bucket + right_bucket``; see ``behaviors.adapters``).
        policy: the solved policy.
        floor: the recovery floor passed to ``update_with_floor``.
    """

    name = "pomdp"

    def __init__(self, pomdp: POMDP, policy: PolicyLike, floor: float = 1e-3) -> None:
        self.pomdp = pomdp
        self.policy = policy
        self.floor = floor

    def initial_belief(self) -> FloatArray:
        """The model's ``b0``."""
        return np.array(self.pomdp.initial_belief, dtype=np.float64)

    def update(self, belief: FloatArray, action: int | None, observation: int) -> BeliefStep:
        """Bayes' rule; before the first action the prior is kept."""
        return bayes_step(self.pomdp, belief, action, observation, self.floor)

    def action(self, belief: FloatArray) -> int:
        """The policy's action."""
        return int(self.policy.action(belief))


class DeadlinePlanner(PomdpPlanner):
    """The POMDP planner that counts the actions it has left.

    It takes the policy's action until ``actions_left`` actions remain of the
    episode's ``step_budget``; from then on the action most likely, by rollouts on
    the model (:func:`planning.deadline.best_within`), to separate every garment
    before the budget runs out.  The actions taken are counted by :meth:`update`
    (one per action the executive reports).  Before the last ``actions_left``
    actions it draws nothing from ``rng``, so an episode that ends earlier is the
    POMDP planner's own, step for step.

    Args:
        clothes: the clothes model (its POMDP is the planner's).
        policy: the solved policy.
        step_budget: the episode's actions before truncation.
        goal_threshold: the P(table empty) that ends an episode as goal.
        actions_left: from how many actions left on the rollouts decide.
        rollouts: rollouts per action compared.
        rng: the rollouts' draws (the episode's planner stream).
    """

    name = "pomdp"
    policy: BatchPolicy

    def __init__(
        self,
        clothes: ClothesModel,
        policy: BatchPolicy,
        step_budget: int,
        goal_threshold: float,
        actions_left: int,
        rollouts: int,
        rng: np.random.Generator,
    ) -> None:
        super().__init__(clothes.pomdp, policy)
        self.tables = RolloutTables.of(clothes)
        self.step_budget = step_budget
        self.goal_threshold = goal_threshold
        self.actions_left = actions_left
        self.rollouts = rollouts
        self.rng = rng
        self.taken = 0
        #: the last decision made on the rollouts (None before the last actions)
        self.last_choice: DeadlineChoice | None = None

    def update(self, belief: FloatArray, action: int | None, observation: int) -> BeliefStep:
        """Bayes' rule (the POMDP planner's), counting ``action`` as taken."""
        if action is not None:
            self.taken += 1
        return super().update(belief, action, observation)

    def action(self, belief: FloatArray) -> int:
        """The policy's action, or in the last ``actions_left`` actions the one most
        likely to separate every garment in time."""
        left = self.step_budget - self.taken
        if left > self.actions_left or left < 1:
            return super().action(belief)
        self.last_choice = best_within(
            self.tables,
            self.policy,
            np.asarray(belief, dtype=np.float64),
            left,
            self.rollouts,
            self.goal_threshold,
            self.rng,
        )
        return self.last_choice.action


class MdpPlanner:
    """The fully observable baseline: perception taken as the state.

    Args:
        pomdp: the model (for ``b0`` and the observation → state naming).
        q: ``(A, S)`` Q-values of the underlying MDP
            (``planning.solver.baselines.mdp_baseline(model).q``).
    """

    name = "mdp"

    def __init__(self, pomdp: POMDP, q: FloatArray) -> None:
        if q.shape != (pomdp.n_actions, pomdp.n_states):
            raise ValueError(
                f"q has shape {q.shape}, expected ({pomdp.n_actions}, {pomdp.n_states})"
            )
        self.pomdp = pomdp
        self.state_actions: NDArray[np.int64] = np.asarray(q.argmax(axis=0), dtype=np.int64)
        self.named = observed_states(pomdp)  # (A, O): the state each observation names

    def initial_belief(self) -> FloatArray:
        """The model's ``b0`` (replaced by the first perception)."""
        return np.array(self.pomdp.initial_belief, dtype=np.float64)

    def update(self, belief: FloatArray, action: int | None, observation: int) -> BeliefStep:
        """One-hot on the state the observation names (``planning.simulate.observed_states``)."""
        state = int(self.named[0 if action is None else action, observation])
        out = np.zeros(self.pomdp.n_states, dtype=np.float64)
        out[state] = 1.0
        return BeliefStep(out)

    def action(self, belief: FloatArray) -> int:
        """The MDP policy's action in the (believed) state."""
        return int(self.state_actions[int(np.argmax(belief))])


#: The oracle's name wherever it appears (logs, tables): it is a diagnostic.
ORACLE_NAME = "oracle (diagnostic: reads ground truth)"


RANDOM_NAME = "random (diagnostic: uniform over the model's actions)"


class RandomPlanner(PomdpPlanner):
    """The POMDP planner's belief update; each action uniform over the model's actions.

    Args:
        pomdp: the model.
        rng: the episode's planner stream (the only randomness the planner has).
    """

    name = RANDOM_NAME

    def __init__(self, pomdp: POMDP, rng: np.random.Generator) -> None:
        super().__init__(pomdp, policy=_NoPolicy())
        self.rng = rng

    def action(self, belief: FloatArray) -> int:
        """A uniformly random action index."""
        return int(self.rng.integers(self.pomdp.n_actions))


class _NoPolicy:
    def action(self, belief: FloatArray) -> int:
        raise AssertionError("the random planner consults no policy")


class OraclePlanner:
    """The diagnostic planner that reads ground truth (see the module docstring).

    Args:
        pomdp: the model (``(K + 2)²`` states ``(K + 2) * bucket(n_left) +
            bucket(n_right)``; K follows from the number of states).
        actions: the model's actions as the executive executes them.
        grasp: per action, ``(K + 2, K + 2)`` P(k taken | n present) (the model's tables).
        truth: returns the twin's ground truth now.
    """

    name = ORACLE_NAME

    def __init__(
        self,
        pomdp: POMDP,
        actions: Sequence[TaskAction],
        grasp: Sequence[FloatArray],
        truth: Callable[[], GroundTruth],
    ) -> None:
        self.pomdp = pomdp
        self.buckets = CountBuckets.for_states(pomdp.n_states)
        self.actions = tuple(actions)
        self.grasp = tuple(np.asarray(g, dtype=np.float64) for g in grasp)
        self.truth = truth

    def _state(self) -> tuple[int, int]:
        truth = self.truth()
        return truth.left, truth.right

    def initial_belief(self) -> FloatArray:
        """One-hot on the true state."""
        return self._one_hot()

    def _one_hot(self) -> FloatArray:
        left, right = self._state()
        out = np.zeros(self.pomdp.n_states, dtype=np.float64)
        out[self.buckets.index(self.buckets.bucket(left), self.buckets.bucket(right))] = 1.0
        return out

    def update(self, belief: FloatArray, action: int | None, observation: int) -> BeliefStep:
        """One-hot on the true state (the observation is ignored)."""
        return BeliefStep(self._one_hot(), "oracle: the true state")

    def action(self, belief: FloatArray) -> int:
        """Remove a lone garment, else move from the fuller area, most likely taking one."""
        left, right = self._state()
        for area, count in (("left", left), ("right", right)):
            if count == 1:
                return self._remove_from(area)
        source = "left" if left > right else "right"
        n = self.buckets.bucket(max(left, right))
        moves = [i for i, a in enumerate(self.actions) if a.kind == "move" and a.source == source]
        if not moves:
            raise ValueError(f"the model has no move from the {source} area")
        return max(moves, key=lambda i: (float(self.grasp[i][n, 1]), -i))

    def _remove_from(self, area: str) -> int:
        for i, a in enumerate(self.actions):
            if a.kind == "remove" and a.source == area:
                return i
        raise ValueError(f"the model has no remove from the {area} area")


#: The greedy planner's name wherever it appears (logs, tables): it is a diagnostic.
GREEDY_NAME = "greedy (diagnostic: removes whatever it sees)"


class GreedyPlanner:
    """Perception taken as the truth; remove wherever cloth is seen (right first), never move.

    Args:
        pomdp: the model (``(K + 2)²`` states and observations, both indexed
            ``(K + 2) * left_bucket + right_bucket``; K follows from the states).
        actions: the model's actions as the executive executes them (one
            ``remove`` from each area is needed).

    Raises:
        ValueError: the model lacks a remove from an area, or its observations
            are not its states' ``(left, right)`` grid.
    """

    name = GREEDY_NAME

    def __init__(self, pomdp: POMDP, actions: Sequence[TaskAction]) -> None:
        self.pomdp = pomdp
        self.buckets = CountBuckets.for_states(pomdp.n_states)
        if pomdp.n_observations != pomdp.n_states:
            raise ValueError(
                f"the greedy planner needs one observation per state, found "
                f"{pomdp.n_observations} observations for {pomdp.n_states} states"
            )
        self.removes: dict[str, int] = {}
        for area in ("right", "left"):
            found = [i for i, a in enumerate(actions) if a.kind == "remove" and a.source == area]
            if not found:
                raise ValueError(f"the model has no remove from the {area} area")
            self.removes[area] = found[0]

    def initial_belief(self) -> FloatArray:
        """The model's ``b0`` (replaced by the first perception)."""
        return np.array(self.pomdp.initial_belief, dtype=np.float64)

    def update(self, belief: FloatArray, action: int | None, observation: int) -> BeliefStep:
        """One-hot on the state of the buckets seen (also before the first action)."""
        left, right = self.buckets.pair(observation)
        out = np.zeros(self.pomdp.n_states, dtype=np.float64)
        out[self.buckets.index(left, right)] = 1.0
        return BeliefStep(out)

    def action(self, belief: FloatArray) -> int:
        """Remove from the right area if cloth is believed there, else from the left.

        On the empty table (where the episode has already ended as *goal*) it
        removes from the right area too: it never returns a move.
        """
        left, right = self.buckets.pair(int(np.argmax(belief)))
        return self.removes["left" if left >= 1 and right == 0 else "right"]
