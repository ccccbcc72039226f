"""Seeded simulation of policies on a POMDP itself (the model is the world).

Episodes run in lockstep, vectorised over episodes: states ``(E,)``, the
agent's beliefs ``(E, S)``.  An agent is anything with ``start``, ``act`` and
``observe`` (see :class:`Agent`); :class:`BeliefAgent` runs an alpha-vector
policy on the Bayes belief, :class:`TrustingAgent` is the paper's MDP
comparison (it takes what it sees as the state).  :func:`simulate_clothes`
runs the clothes model's world with exact garment counts instead (3 or 5 on
the right) and reports the paper's Table III columns.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Protocol

import numpy as np
from numpy.typing import NDArray

from planning.clothes import ClothesModel
from planning.model import POMDP, FloatArray
from planning.prediction import predictor

IntArray = NDArray[np.int64]


class BatchPolicy(Protocol):
    """Chooses an action index per belief row."""

    def actions(self, beliefs: FloatArray) -> IntArray:
        """``(E,)`` action indices for beliefs ``(E, S)``."""
        ...


class Agent(Protocol):
    """What a simulated robot does: its internal state is an ``(E, S)`` array."""

    def start(self, episodes: int) -> FloatArray:
        """Internal state at the start of ``episodes`` episodes, ``(E, S)``."""
        ...

    def act(self, internal: FloatArray) -> IntArray:
        """``(E,)`` actions."""
        ...

    def observe(
        self, internal: FloatArray, actions: IntArray, observations: IntArray
    ) -> FloatArray:
        """Internal state after ``actions`` and ``observations`` (both ``(E,)``)."""
        ...


def bayes_update(
    model: POMDP, beliefs: FloatArray, actions: IntArray, observations: IntArray
) -> FloatArray:
    """Batched Bayes update ``(E, S)``; rows whose observation is impossible keep the prediction.

    The prediction is :func:`planning.prediction.predictor`'s, per action
    taken (never the ``(E, S, S)`` gather of every row's transition matrix:
    12 GB for 2000 beliefs on an 870-state model).
    """
    predicted = predictor(model).predict(beliefs, actions)
    joint = predicted * model.observation[actions, :, observations]
    total = joint.sum(axis=1, keepdims=True)
    ok = total[:, 0] > 0.0
    result: FloatArray = np.where(ok[:, None], joint / np.where(total > 0.0, total, 1.0), predicted)
    return result


@dataclass(frozen=True)
class BeliefAgent:
    """Acts on the exact Bayes belief with ``policy``."""

    model: POMDP
    policy: BatchPolicy

    def start(self, episodes: int) -> FloatArray:
        """Every episode starts from b0."""
        return np.tile(self.model.initial_belief, (episodes, 1))

    def act(self, internal: FloatArray) -> IntArray:
        """The policy's action at each belief."""
        return self.policy.actions(internal)

    def observe(
        self, internal: FloatArray, actions: IntArray, observations: IntArray
    ) -> FloatArray:
        """Bayes update."""
        return bayes_update(self.model, internal, actions, observations)


def observed_states(model: POMDP) -> IntArray:
    """``(A, O)``: the state an observation names after each action.

    An observation whose name is a state name names that state; otherwise
    it names the state most likely to produce it (``argmax_s2 O[a, s2, o]``).
    """
    index = {name: i for i, name in enumerate(model.states)}
    likely = model.observation.argmax(axis=1)  # (A, O)
    named = np.array([index.get(name, -1) for name in model.observations], dtype=np.int64)
    result: IntArray = np.where(named[None, :] >= 0, named[None, :], likely).astype(np.int64)
    return result


@dataclass(frozen=True)
class TrustingAgent:
    """The paper's MDP comparison: acts by the MDP policy on the state it sees.

    Its internal state is one-hot on the state the last observation names
    (at the start, b0's most likely state); ``q`` is the MDP's ``(A, S)`` Q-values.
    """

    model: POMDP
    q: FloatArray

    def start(self, episodes: int) -> FloatArray:
        """One-hot on b0's most likely state."""
        internal = np.zeros((episodes, self.model.n_states))
        internal[:, int(np.argmax(self.model.initial_belief))] = 1.0
        return internal

    def act(self, internal: FloatArray) -> IntArray:
        """MDP-optimal action at the believed state."""
        result: IntArray = self.q[:, internal.argmax(axis=1)].argmax(axis=0).astype(np.int64)
        return result

    def observe(
        self, internal: FloatArray, actions: IntArray, observations: IntArray
    ) -> FloatArray:
        """One-hot on the observed state."""
        seen = observed_states(self.model)[actions, observations]
        result = np.zeros_like(internal)
        result[np.arange(len(seen)), seen] = 1.0
        return result


@dataclass(frozen=True, eq=False)
class SimulationResult:
    """Outcome of ``episodes`` seeded episodes.

    Attributes:
        returns: ``(E,)`` discounted return of each episode.
        steps: ``(E,)`` actions taken in each episode.
        seed: the seed used.
        max_steps: the step cap (an episode not terminated by then is cut).
    """

    returns: FloatArray
    steps: IntArray
    seed: int
    max_steps: int

    @property
    def mean(self) -> float:
        """Mean discounted return."""
        return float(self.returns.mean())

    @property
    def ci95(self) -> float:
        """Half-width of the 95 % confidence interval of the mean (normal approximation)."""
        n = len(self.returns)
        return float(1.96 * self.returns.std(ddof=1) / math.sqrt(n)) if n > 1 else math.inf


def default_horizon(model: POMDP, tolerance: float = 1e-3) -> int:
    """Steps after which the discounted remainder is below ``tolerance`` (value units)."""
    span = float(np.max(np.abs(model.reward))) / (1.0 - model.discount)
    if span <= tolerance:
        return 1
    return math.ceil(math.log(tolerance / span) / math.log(model.discount))


def simulate(
    model: POMDP,
    agent: Agent,
    episodes: int,
    seed: int,
    max_steps: int | None = None,
) -> SimulationResult:
    """Run ``episodes`` episodes of ``agent`` on ``model`` from states drawn from b0.

    An episode ends when it reaches a terminal state or after ``max_steps``
    actions (default: :func:`default_horizon`, so the cut costs < 1e-3).
    """
    rng = np.random.default_rng(seed)
    horizon = default_horizon(model) if max_steps is None else max_steps
    states = draw(rng, np.tile(model.initial_belief, (episodes, 1)))
    internal = agent.start(episodes)
    returns = np.zeros(episodes)
    steps = np.zeros(episodes, dtype=np.int64)
    alive = ~model.terminal[states]
    weight = 1.0
    for _ in range(horizon):
        if not alive.any():
            break
        live = np.flatnonzero(alive)
        actions = agent.act(internal[live])
        s = states[live]
        returns[live] += weight * model.reward[actions, s]
        steps[live] += 1
        nxt = draw(rng, model.transition[actions, s])
        obs = draw(rng, model.observation[actions, nxt])
        internal[live] = agent.observe(internal[live], actions, obs)
        states[live] = nxt
        alive[live] = ~model.terminal[nxt]
        weight *= model.discount
    return SimulationResult(returns=returns, steps=steps, seed=seed, max_steps=horizon)


def draw(rng: np.random.Generator, probabilities: FloatArray) -> IntArray:
    """One draw per row of ``probabilities`` (E, K)."""
    cumulative = probabilities.cumsum(axis=1)
    u = rng.random(len(probabilities)) * cumulative[:, -1]
    draws: IntArray = (cumulative < u[:, None]).sum(axis=1).astype(np.int64)
    return np.minimum(draws, probabilities.shape[1] - 1)


# -- the clothes world with exact garment counts (the paper's Table III) -------------
#
# The world holds exact counts ``(n_left, n_right)`` — e.g. 5 garments on the
# right, which the POMDP lumps into ``>K`` (``>3`` for the paper's K = 3).
# Each step the agent chooses an action; the world draws how many garments
# the grasp takes from the action's grasp table (row of the count's bucket,
# never more than are present), moves them to the other area or the basket,
# and draws what is seen in each area from the observation tables.  An
# episode ends with the goal reached when the table is empty (every garment
# removed alone), failed as soon as a remove takes two or more, or cut after
# ``max_steps`` actions.


@dataclass(frozen=True, eq=False)
class ClothesEpisodes:
    """Per-episode outcomes of :func:`simulate_clothes`.

    Attributes:
        goal: ``(E,)`` bool, every garment removed alone.
        failed: ``(E,)`` bool, a remove took two or more.
        actions: ``(E,)`` int, actions taken.
        first_removal: ``(E,)`` int, 1-based step of the first remove that
            took a garment (0 if none).
        returns: ``(E,)`` discounted return with the model's rewards.
        used: ``(A,)`` bool, actions taken at least once over all episodes.
        garments: garments on the right at the start.
        seed: the seed.
    """

    goal: NDArray[np.bool_]
    failed: NDArray[np.bool_]
    actions: NDArray[np.int64]
    first_removal: NDArray[np.int64]
    returns: NDArray[np.float64]
    used: NDArray[np.bool_]
    garments: int
    seed: int

    def table_iii(self) -> dict[str, float]:
        """The paper's Table III columns plus the mean discounted return."""
        removed = self.first_removal[self.first_removal > 0]
        n = len(self.returns)
        return {
            "episodes": float(n),
            "garments": float(self.garments),
            "goal_reached_percent": 100.0 * float(self.goal.mean()),
            "failed_removal_percent": 100.0 * float(self.failed.mean()),
            "average_actions": float(self.actions.mean()),
            "actions_used_percent": 100.0 * float(self.used.mean()),
            "first_removal_step_mean": float(removed.mean()) if len(removed) else float("nan"),
            "discounted_return_mean": float(self.returns.mean()),
            "discounted_return_ci95": float(1.96 * self.returns.std(ddof=1) / np.sqrt(n))
            if n > 1
            else float("nan"),
        }


def simulate_clothes(
    clothes: ClothesModel,
    agent: Agent,
    garments: int,
    episodes: int,
    seed: int,
    max_steps: int = 100,
) -> ClothesEpisodes:
    """Run ``episodes`` episodes starting with ``garments`` garments on the right."""
    rng = np.random.default_rng(seed)
    rewards = clothes.rewards
    gamma = clothes.pomdp.discount
    n_a = len(clothes.actions)
    goal = np.zeros(episodes, dtype=bool)
    failed = np.zeros(episodes, dtype=bool)
    steps = np.zeros(episodes, dtype=np.int64)
    first = np.zeros(episodes, dtype=np.int64)
    returns = np.zeros(episodes)
    used = np.zeros(n_a, dtype=bool)
    for e in range(episodes):
        counts = {"left": 0, "right": garments}
        internal = agent.start(1)
        weight = 1.0
        for step in range(1, max_steps + 1):
            a = int(agent.act(internal)[0])
            used[a] = True
            spec = clothes.actions[a]
            other = "left" if spec.source == "right" else "right"
            taken = clothes.sample_taken(a, counts[spec.source], rng)
            counts[spec.source] -= taken
            reward = rewards.otherwise
            if spec.kind == "move":
                counts[other] += taken
            elif taken == 1:
                empty = counts["left"] + counts["right"] == 0
                reward = rewards.remove_last if empty else rewards.remove_one
                if first[e] == 0:
                    first[e] = step
            elif taken >= 2:
                reward = rewards.remove_several
                failed[e] = True
                if first[e] == 0:
                    first[e] = step
            returns[e] += weight * reward
            weight *= gamma
            steps[e] = step
            if failed[e]:
                break
            if counts["left"] + counts["right"] == 0:
                goal[e] = True
                break
            seen = clothes.buckets.index(
                clothes.sample_seen("left", counts["left"], rng),
                clothes.sample_seen("right", counts["right"], rng),
            )
            internal = agent.observe(
                internal, np.array([a], dtype=np.int64), np.array([seen], dtype=np.int64)
            )
    return ClothesEpisodes(
        goal=goal,
        failed=failed,
        actions=steps,
        first_removal=first,
        returns=returns,
        used=used,
        garments=garments,
        seed=seed,
    )
