"""POMCP and POUCT (pomdp-py) planning online on a POMDP: a tree search per decision.

:class:`OnlinePlanner` has the executive's planner verbs: ``initial_belief()``
(which starts a new episode: a fresh pomdp-py agent, no tree), ``update(b, a,
o) -> (b', note)`` and ``action(b) -> int``.  Between two decisions the
search tree is kept: pomdp-py prunes it to the branch of the action taken
and the observation made.

- **POMCP** believes its particles: ``particles`` states drawn from ``b0``
  at the start, then the states its simulations reached through the branch
  taken, topped up by pomdp-py's particle reinvigoration.  The belief it
  reports is their histogram ``(S,)``; the ``belief`` argument of
  :meth:`OnlinePlanner.action` is not read.  When no simulation reached the
  branch (*particle deprivation*: the observation was never simulated), it
  redraws its particles from the Bayes update of the belief it reported
  (``planning.belief.update_with_floor``) and starts a new tree; the note
  says so.
- **POUCT** searches from the Bayes belief it is given
  (``update_with_floor``, like the offline planner's): each simulation draws
  its root state from it.

Randomness: one ``numpy.random.Generator`` (the episode's planner stream).
From it come the seed of the planner's own ``random.Random``, whose uniforms
every model draw takes (:mod:`planning.online.generative`), and, at every
call into pomdp-py, a seed for Python's global ``random``, which pomdp-py
draws from and which is restored afterwards
(:func:`planning.online.seeding.global_random_from`).  With a simulation
budget the same stream gives the same actions; a time budget does not.
pomdp-py's one print (how many particles it reinvigorated) is kept off
standard output.
"""

from __future__ import annotations

import contextlib
import io
import random

import numpy as np
import pomdp_py

from planning.belief import update_with_floor
from planning.model import POMDP, FloatArray
from planning.online.generative import ModelObjects, TableBelief
from planning.online.seeding import global_random_from
from planning.online.settings import OnlineAlgorithm, SearchSettings
from planning.solver.baselines import mdp_baseline


def _state_actions(pomdp: POMDP, settings: SearchSettings) -> list[int] | None:
    """The MDP policy's action per state for ``rollout: mdp``; None for uniform rollouts."""
    if settings.rollout == "uniform":
        return None
    q = mdp_baseline(pomdp).q  # (A, S)
    return [int(a) for a in q.argmax(axis=0)]


class OnlinePlanner:
    """pomdp-py's POMCP or POUCT on ``pomdp`` (see the module docstring).

    Args:
        pomdp: the model (any finite POMDP of :mod:`planning.model`).
        algorithm: ``"pomcp"`` or ``"pouct"``.
        settings: the per-decision budget and search settings.
        rng: the planner's only source of randomness.
        floor: the recovery floor of ``update_with_floor``.

    Attributes:
        last_simulations: simulations the last decision ran (-1 before any).
        last_seconds: its wall-clock seconds (-1.0 before any).
    """

    def __init__(
        self,
        pomdp: POMDP,
        algorithm: OnlineAlgorithm,
        settings: SearchSettings,
        rng: np.random.Generator,
        floor: float = 1e-3,
    ) -> None:
        if algorithm not in ("pomcp", "pouct"):
            raise ValueError(f"algorithm: expected pomcp or pouct, found {algorithm!r}")
        self.pomdp = pomdp
        self.name: str = algorithm
        self.settings = settings
        self.rng = rng
        self.floor = floor
        uniform = random.Random(int(rng.integers(0, 2**63))).random
        self.objects = ModelObjects(pomdp, uniform, _state_actions(pomdp, settings))
        self.exploration = (
            float(pomdp.reward.max() - pomdp.reward.min())
            if settings.exploration is None
            else settings.exploration
        )
        self.last_simulations = -1
        self.last_seconds = -1.0
        self._start()

    def _start(self) -> None:
        """A new pomdp-py planner and agent (no history, no tree) at ``b0``."""
        search = pomdp_py.POMCP if self.name == "pomcp" else pomdp_py.POUCT
        s = self.settings
        self.search = search(
            max_depth=s.max_depth,
            planning_time=s.seconds if s.seconds > 0 else -1.0,
            num_sims=s.simulations if s.simulations > 0 else -1,
            discount_factor=self.pomdp.discount,
            exploration_const=self.exploration,
            rollout_policy=self.objects.rollout,
            show_progress=False,
        )
        b0 = np.array(self.pomdp.initial_belief, dtype=np.float64)
        self.agent = self.objects.agent(self._distribution(b0))

    def _distribution(self, belief: FloatArray) -> pomdp_py.GenerativeDistribution:
        """POMCP: ``particles`` states drawn from ``belief``; POUCT: ``belief`` itself."""
        if self.name == "pouct":
            return TableBelief(belief, self.objects.states, self.objects.uniform)
        drawn = self.rng.choice(len(belief), size=self.settings.particles, p=belief)
        return pomdp_py.Particles([self.objects.states[int(i)] for i in drawn])

    def initial_belief(self) -> FloatArray:
        """A new episode: the model's ``b0``, a fresh agent and no tree."""
        self._start()
        return np.array(self.pomdp.initial_belief, dtype=np.float64)

    def believed(self) -> FloatArray:
        """The agent's belief now, ``(S,)``: POMCP's particle histogram, POUCT's belief."""
        belief = self.agent.belief
        if isinstance(belief, TableBelief):
            return np.array(belief.belief, dtype=np.float64)
        counts = np.bincount(
            [s.index for s in belief.particles], minlength=self.pomdp.n_states
        ).astype(np.float64)
        result: FloatArray = counts / counts.sum()
        return result

    def update(
        self, belief: FloatArray, action: int | None, observation: int
    ) -> tuple[FloatArray, str]:
        """The belief after ``action`` and ``observation`` and a note (``""`` when plain).

        Before the first action (``action`` None) the prior is kept.
        """
        if action is None:
            return self.believed(), ""
        a, o = self.objects.actions[action], self.objects.observations[observation]
        self.agent.update_history(a, o)
        if self.name == "pouct":
            posterior, recovered = update_with_floor(
                self.pomdp, belief, action, observation, floor=self.floor
            )
            with global_random_from(self.rng):
                self.search.update(self.agent, a, o)
            self.agent.set_belief(self._distribution(posterior))
            return posterior, self._floor_note(recovered)
        tree = getattr(self.agent, "tree", None)
        branch = tree[a] if tree is not None else None
        child = branch[o] if branch is not None else None
        if child is None or len(child.belief) == 0:
            posterior, recovered = update_with_floor(
                self.pomdp, belief, action, observation, floor=self.floor
            )
            self.agent.set_belief(self._distribution(posterior))
            self.agent.tree = None
            note = "particle deprivation: particles redrawn from the Bayes update"
            if recovered:
                note += "; " + self._floor_note(recovered)
            return self.believed(), note
        with global_random_from(self.rng), contextlib.redirect_stdout(io.StringIO()):
            self.search.update(self.agent, a, o)
        return self.believed(), ""

    def _floor_note(self, recovered: bool) -> str:
        return f"zero-likelihood observation: floor {self.floor:g} recovery" if recovered else ""

    def action(self, belief: FloatArray) -> int:
        """The action the search finds best at the current belief (POUCT: at ``belief``)."""
        if self.name == "pouct":
            self.agent.set_belief(self._distribution(np.asarray(belief, dtype=np.float64)))
        with global_random_from(self.rng):
            chosen = self.search.plan(self.agent)
        self.last_simulations = int(self.search.last_num_sims)
        self.last_seconds = float(self.search.last_planning_time)
        return int(chosen.index)
