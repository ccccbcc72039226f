"""Point-based solving with both bounds: HSVI2 / SARSOP-style trials from b0.

Each trial walks down from the initial belief, taking the action with the
highest upper bound and the observation with the largest weighted excess
uncertainty ``P(o) · (gap(b') − ε γ^-(t+1))``, and stops where the gap is small
enough for its depth; the beliefs on the path are then backed up (both
bounds) from the deepest one back to b0.  ``ε`` is a fraction of the current
gap at b0, so trials go deeper as the bounds close.  Every backup is batched
over all actions and observations at once.  Between trials, a share of the
time goes to batched lower-bound backups ("sweeps") over visited beliefs and
over beliefs met by simulating the current policy with random actions mixed in.
"""

from __future__ import annotations

import math
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from planning.model import POMDP, FloatArray
from planning.prediction import Predictor
from planning.solver.bounds import blind_alphas, fib_alphas
from planning.solver.lower import LowerBound
from planning.solver.prepared import Expansion, Prepared
from planning.solver.sparse import SparseRows
from planning.solver.threads import single_threaded_blas
from planning.solver.upper import UpperBound

#: Successors with a smaller probability than this are not evaluated.
_LIVE = 1e-14

#: Elements of the ``(B, A, O, N)`` values array of one sweep chunk at most
#: (32 MB): sets the chunk's beliefs B, so that a chunk takes a bounded time
#: (~0.1 s on one core) however many vectors N the lower bound holds.
_SWEEP_ELEMENTS = 1 << 22

#: Successor rows of one block of a sparse model's corner backups at most.
_CORNER_ROWS = 4096


@dataclass(frozen=True)
class SolverSettings:
    """How long and how precisely to solve.

    Attributes:
        precision: stop when ``upper − lower`` at b0 is at most this (value units).
        timeout: stop after this many seconds (wall clock) at the latest.
        trial_fraction: ``ε`` of a trial as a fraction of the gap at b0, in (0, 1)
            (see :func:`trial_target`).
        progress_every: seconds between progress lines on stderr; 0 for none.
        max_depth: deepest belief a trial may reach.
        sweep_share: share of the time spent on batched lower-bound sweeps
            over the visited beliefs (between trials).
        sweep_size: beliefs per sweep: half from the trials (the newest, and
            some drawn at random), half met by simulating the current policy.
        explore: share of random actions in those simulations.
        seed: seeds the draw of the beliefs swept.
    """

    precision: float = 1e-3
    timeout: float = 60.0
    trial_fraction: float = 0.9
    progress_every: float = 0.0
    max_depth: int = 300
    sweep_share: float = 0.3
    sweep_size: int = 256
    explore: float = 0.3
    seed: int = 0


@dataclass(frozen=True, eq=False)
class SolveResult:
    """What a solve produced.

    Attributes:
        lower: lower bound at b0 (the policy's guaranteed value).
        upper: upper bound at b0.
        seconds: wall-clock time spent.
        alphas: ``(N, S)`` the lower bound's alpha vectors (the policy).
        actions: ``(N,)`` the action index of each vector.
        trace: ``(time s, lower, upper)`` at b0 after each trial, starting at 0.
        trials: number of trials run.
        backups: number of belief backups.
        converged: True if the precision was reached.
        upper_points: number of sawtooth points in the upper bound.
    """

    lower: float
    upper: float
    seconds: float
    alphas: FloatArray
    actions: NDArray[np.int64]
    trace: tuple[tuple[float, float, float], ...]
    trials: int
    backups: int
    converged: bool
    upper_points: int = 0


@dataclass
class _Node:
    q_lower: FloatArray  # (A,)
    q_upper: FloatArray  # (A,)
    child_lower: FloatArray  # (A, O) unnormalised
    child_upper: FloatArray  # (A, O) unnormalised
    expansion: Expansion  # the successors (A, O, C) on the states they reach
    upper_action: int  # an action of highest upper Q-value, evaluated afresh


class Solver:
    """The anytime solver state: both bounds and the beliefs visited."""

    def __init__(self, model: POMDP, clock: Callable[[], float] = time.perf_counter) -> None:
        self.prep = Prepared.of(model)
        self.predictor = Predictor.for_transition(self.prep.transition)
        self.terminal = np.array(model.terminal)
        self.clock = clock
        n_a = self.prep.shape[0]
        blind = blind_alphas(self.prep)
        self.lower = LowerBound(blind, np.arange(n_a, dtype=np.int64))
        fib = fib_alphas(self.prep, tolerance=1e-6)
        self.upper = UpperBound(fib.max(axis=0), fib, sparse=self.prep.table is not None)
        #: Beliefs visited by trials, by :func:`_key` (no duplicates), oldest first.
        self.beliefs: dict[bytes, FloatArray] = {}
        self.backups = 0
        self._q_cache: dict[bytes, FloatArray] = {}
        self.explored: list[FloatArray] = []
        self._root_key = _key(self.prep.initial_belief)
        self._root_expansion: Expansion | None = None

    # -- one belief ---------------------------------------------------------------

    def _evaluate(self, belief: FloatArray, key: bytes | None = None) -> _Node:
        """Both bounds' Q-values at ``belief``.

        Upper Q-values are computed lazily: a Q-value computed earlier at the
        same belief stays an upper bound (the bound only decreases), so actions
        are evaluated in order of their cached value until the best fresh one
        beats every remaining cached one; the others keep their cached value.
        ``child_upper`` is NaN for actions not evaluated afresh.
        """
        prep = self.prep
        n_a, _, n_o = prep.shape
        if key is not None and key == self._root_key:
            # b0 starts every trial: its successors (and their sparse rows) are kept.
            if self._root_expansion is None:
                self._root_expansion = prep.expand(belief)
            expansion = self._root_expansion
        else:
            expansion = prep.expand(belief)
        succ = expansion.x
        n_c = succ.shape[2]
        prob = succ.sum(axis=2)  # (A, O)
        live = prob > _LIVE
        flat = succ.reshape(n_a * n_o, n_c)
        live_flat = live.reshape(-1)
        child_lower = np.zeros(n_a * n_o)
        if expansion.dense:
            child_lower[live_flat] = self.lower.value(flat[live_flat])
        else:
            child_lower[live_flat] = self.lower.value_sparse(expansion.live_rows(_LIVE))
        cl = child_lower.reshape(n_a, n_o)
        immediate = prep.reward @ belief
        g = prep.discount
        cu = np.full((n_a, n_o), np.nan)
        cached = self._q_cache.get(key) if key is not None else None
        if cached is None:
            order = np.arange(n_a)
            first = n_a
            q_upper = np.full(n_a, np.inf)
        else:
            order = np.argsort(-cached, kind="stable")
            first = 2
            q_upper = cached.copy()
        done = 0
        best = -np.inf
        best_action = int(order[0])
        while done < n_a:
            batch = order[done : done + first] if done == 0 else order[done : done + 1]
            mask = live[batch]
            rows = succ[batch][mask]
            values = np.zeros((len(batch), n_o))
            if len(rows):
                values[mask] = self._upper_values(rows, expansion)
            cu[batch] = np.where(mask, values, 0.0)
            q_upper[batch] = immediate[batch] + g * values.sum(axis=1)
            top = int(np.argmax(q_upper[batch]))
            if float(q_upper[batch][top]) > best:
                best, best_action = float(q_upper[batch][top]), int(batch[top])
            done += len(batch)
            if done < n_a and best >= float(q_upper[order[done]]):
                break
        if key is not None:
            self._q_cache[key] = q_upper
        return _Node(
            q_lower=immediate + g * cl.sum(axis=1),
            q_upper=q_upper,
            child_lower=cl,
            child_upper=cu,
            expansion=expansion,
            upper_action=best_action,
        )

    def _upper_values(self, rows: FloatArray, expansion: Expansion) -> FloatArray:
        """Upper bound at successors ``rows`` ``(L, C)`` of ``expansion`` (each non-zero)."""
        if expansion.dense:
            return self.upper.value(rows)
        return self.upper.value_sparse(SparseRows.of(rows, expansion.columns))

    def _best_vectors(self, rows: FloatArray, expansion: Expansion) -> FloatArray:
        """``(L, N)`` every lower-bound vector's value at ``rows`` ``(L, C)`` (each non-zero)."""
        if expansion.dense:
            dense: FloatArray = rows @ self.lower.alphas.T
            return dense
        return SparseRows.of(rows, expansion.columns).dot(self.lower.alphas).T

    def _alpha(self, action: int, expansion: Expansion) -> FloatArray:
        """The backed-up alpha vector for ``action`` given a belief's successors, ``(S,)``."""
        # Unreachable observations (all-zero rows) take any vector: the first.
        x = expansion.x[action]
        live = np.flatnonzero(x.sum(axis=1) > 0.0)
        best = np.zeros(len(x), dtype=np.int64)
        best[live] = np.argmax(self._best_vectors(x[live], expansion), axis=1)
        return self._alpha_of(action, best)

    def _alpha_of(self, action: int, best: NDArray[np.int64]) -> FloatArray:
        """``R[a] + γ T[a] Σ_o O[a, o] ⊙ Γ[best[o]]``, ``best`` ``(O,)`` indices; ``(S,)``."""
        prep = self.prep
        chosen = self.lower.alphas[best]  # (O, S2)
        future = (prep.obs_t[action] * chosen).sum(axis=0)  # (S2,)
        alpha: FloatArray = prep.reward[action] + prep.discount * prep.expect_one(action, future)
        return alpha

    def backup_lower(self, belief: FloatArray) -> bool:
        """Back up the lower bound alone at ``belief`` ``(S,)``; return True if a vector was added.

        Evaluates only the successors with a non-zero probability, on the
        states they can reach.
        """
        prep = self.prep
        n_a, _, n_o = prep.shape
        expansion = prep.expand(belief)
        x = expansion.x.reshape(n_a * n_o, -1)
        live = np.flatnonzero(x.sum(axis=1) > _LIVE)
        values = self._best_vectors(x[live], expansion)  # (L, N)
        best = np.zeros(n_a * n_o, dtype=np.int64)
        best[live] = values.argmax(axis=1)
        top = np.zeros(n_a * n_o)
        top[live] = values.max(axis=1)
        q = prep.reward @ belief + prep.discount * top.reshape(n_a, n_o).sum(axis=1)
        action = int(np.argmax(q))
        self.backups += 1
        if q[action] <= float(self.lower.value(belief[None, :])[0]) + 1e-12:
            return False
        return self.lower.add(self._alpha_of(action, best.reshape(n_a, n_o)[action]), action)

    def backup(self, belief: FloatArray) -> _Node:
        """Back up both bounds at ``belief``; return the evaluation (before the update)."""
        node = self._evaluate(belief, _key(belief))
        self.backups += 1
        a_low = int(np.argmax(node.q_lower))
        if node.q_lower[a_low] > float(self.lower.value(belief)) + 1e-12:
            self.lower.add(self._alpha(a_low, node.expansion), a_low)
        support = np.flatnonzero(belief)
        if len(support) == 1:
            corners = self.upper.corners.copy()
            corners[support[0]] = min(corners[support[0]], float(node.q_upper.max()))
            self.upper.set_corners(corners)
        else:
            self.upper.add(belief, float(node.q_upper.max()))
        return node

    def sweep_lower(self, beliefs: FloatArray, chunk: int = 32, deadline: float = math.inf) -> int:
        """Back up the lower bound at each row of ``beliefs`` (K, S); return vectors added.

        Works in chunks of at most ``chunk`` beliefs (fewer when the lower
        bound holds many vectors: see :data:`_SWEEP_ELEMENTS`) and stops
        between chunks once the clock passes ``deadline``.
        """
        prep = self.prep
        n_a, _, n_o = prep.shape
        added = 0
        if prep.table is not None:
            # Sparse successors: one belief at a time, on the states it reaches.
            for belief in beliefs:
                if self.clock() > deadline:
                    break
                added += self.backup_lower(belief)
            return added
        start = 0
        while start < len(beliefs):
            if self.clock() > deadline:
                break
            alphas = self.lower.alphas.copy()
            size = max(1, min(chunk, _SWEEP_ELEMENTS // (n_a * n_o * len(alphas))))
            batch = beliefs[start : start + size]  # (B, S)
            start += size
            predicted = np.einsum("bs,ast->bat", batch, prep.transition)
            succ = predicted[:, :, None, :] * prep.obs_t[None]  # (B, A, O, S)
            values = succ @ alphas.T  # (B, A, O, N)
            best = values.argmax(axis=3)  # (B, A, O)
            q = batch @ prep.reward.T + prep.discount * values.max(axis=3).sum(axis=2)  # (B, A)
            action = q.argmax(axis=1)  # (B,)
            current = self.lower.value(batch)
            improving = np.flatnonzero(q[np.arange(len(batch)), action] > current + 1e-12)
            for j in improving:
                a = int(action[j])
                chosen = alphas[best[j, a]]  # (O, S)
                future = (prep.obs_t[a] * chosen).sum(axis=0)
                alpha = prep.reward[a] + prep.discount * (prep.transition[a] @ future)
                added += self.lower.add(alpha, a)
            self.backups += len(batch)
        return added

    def backup_corners(self, deadline: float = math.inf) -> None:
        """Back up the upper bound at every corner (unit belief), until ``deadline``."""
        if self.prep.table is not None:
            self._backup_corners_sparse(deadline)
            return
        n_s = self.prep.shape[1]
        corners = self.upper.corners.copy()
        for s in range(n_s):
            if self.clock() > deadline:
                break
            unit = np.zeros(n_s)
            unit[s] = 1.0
            corners[s] = min(corners[s], float(self._evaluate(unit, _key(unit)).q_upper.max()))
        self.upper.set_corners(corners)

    def _backup_corners_sparse(self, deadline: float) -> None:
        """:meth:`backup_corners` batched over states, on each state's successors.

        The successors of corner ``s`` under ``a`` and ``o`` are the rows
        ``P(s2 | s, a) P(o | s2, a)`` over the table's successors of ``s``;
        a block of states is backed up in one :meth:`UpperBound.value_sparse`.
        """
        prep = self.prep
        table = prep.table
        assert table is not None
        n_a, n_s, n_o = prep.shape
        observation = prep.obs_t.transpose(0, 2, 1)  # (A, S, O)
        actions = np.arange(n_a)[:, None, None]
        corners = self.upper.corners.copy()
        block = max(1, _CORNER_ROWS // (n_a * n_o))
        for start in range(0, n_s, block):
            if self.clock() > deadline:
                break
            index = table.index[:, start : start + block]  # (A, b, m)
            weight = (
                table.probability[:, start : start + block, :, None] * observation[actions, index]
            )  # (A, b, m, O)
            data = weight.transpose(0, 1, 3, 2)  # (A, b, O, m)
            states = np.broadcast_to(index[:, :, None, :], data.shape)
            live = data.sum(axis=3) > _LIVE
            values = np.zeros(live.shape)
            values[live] = self.upper.value_sparse(SparseRows.of_entries(states[live], data[live]))
            q = prep.reward[:, start : start + block] + prep.discount * values.sum(axis=2)
            part = corners[start : start + block]
            np.minimum(part, q.max(axis=0), out=part)
        self.upper.set_corners(corners)

    # -- bounds at b0 ---------------------------------------------------------------

    def bounds(self) -> tuple[float, float]:
        """``(lower, upper)`` at b0."""
        b0 = self.prep.initial_belief[None, :]
        return float(self.lower.value(b0)[0]), float(self.upper.value(b0)[0])

    # -- trials ---------------------------------------------------------------------

    def trial(
        self, epsilon: float, max_depth: int, deadline: float, root: FloatArray | None = None
    ) -> None:
        """One depth-first trial from ``root`` (default b0) with target gap ``epsilon`` there."""
        g = self.prep.discount
        belief = self.prep.initial_belief if root is None else root
        path: list[FloatArray] = []
        threshold = epsilon
        for _ in range(max_depth):
            node = self.backup(belief)
            path.append(belief)
            if self.clock() > deadline:
                break
            action = node.upper_action
            threshold /= g
            prob = node.expansion.x[action].sum(axis=1)
            excess = node.child_upper[action] - node.child_lower[action] - prob * threshold
            o = int(np.argmax(excess))
            if excess[o] <= 0.0:
                break
            belief = node.expansion.belief(action, o, len(belief))
        for b in path:
            self.beliefs.setdefault(_key(b), b)
        for belief in reversed(path[:-1]):
            if self.clock() > deadline:
                break
            self.backup(belief)

    def explore(
        self,
        rng: np.random.Generator,
        episodes: int,
        steps: int,
        randomness: float,
        deadline: float = math.inf,
    ) -> FloatArray:
        """Beliefs met by simulating the lower bound's policy from b0, ``(m, S)``.

        Each step takes a uniformly random action with probability
        ``randomness``; the states, actions and observations are drawn from the
        model.  These beliefs widen the lower-bound sweeps beyond the trials' paths.
        Stops early (fewer steps) once the clock passes ``deadline``.
        """
        prep = self.prep
        n_a, n_s, _ = prep.shape
        beliefs = np.tile(prep.initial_belief, (episodes, 1))
        states = _draw(rng, beliefs)
        found: list[FloatArray] = []
        for _ in range(steps):
            live = np.flatnonzero(~self.terminal[states])
            if not len(live) or self.clock() > deadline:
                break
            b = beliefs[live]
            actions = self.lower.actions[np.argmax(b @ self.lower.alphas.T, axis=1)]
            random = rng.random(len(live)) < randomness
            actions = np.where(random, rng.integers(0, n_a, len(live)), actions)
            nxt = _draw(rng, prep.transition[actions, states[live]])
            obs = _draw(rng, prep.obs_t[actions, :, nxt])
            joint = self.predictor.predict(b, actions) * prep.obs_t[actions, obs]
            joint /= joint.sum(axis=1, keepdims=True)
            beliefs[live] = joint
            states[live] = nxt
            keep = ~self.terminal[nxt] & (joint[:, ~self.terminal].sum(axis=1) > 1e-9)
            found.append(joint[keep])
        if not found:
            return np.empty((0, n_s))
        return np.vstack(found)

    def prune(self) -> None:
        """Keep only alpha vectors best at some visited or explored belief (or b0)."""
        if self.beliefs:
            stacked: FloatArray = np.array(list(self.beliefs.values()))
            keep: list[FloatArray] = [stacked, self.prep.initial_belief[None, :]]
            keep += self.explored[-4:]
            self.lower.prune(np.vstack(keep))


def solve(
    model: POMDP,
    settings: SolverSettings | None = None,
    clock: Callable[[], float] = time.perf_counter,
) -> SolveResult:
    """Solve ``model`` from its initial belief until the precision or the timeout.

    Anytime: the returned bounds are valid whenever it stops.
    """
    with single_threaded_blas():
        return run(Solver(model, clock), settings or SolverSettings())


def run(solver: Solver, settings: SolverSettings) -> SolveResult:
    """Run trials on ``solver`` until the precision or the timeout; return the result.

    ``solver`` keeps both bounds afterwards (``solver.lower``, ``solver.upper``)
    and may be run again to continue.  numpy's BLAS runs on one thread meanwhile.
    """
    with single_threaded_blas():
        return _run(solver, settings)


def _run(solver: Solver, settings: SolverSettings) -> SolveResult:
    clock = solver.clock
    start = clock()
    deadline = start + settings.timeout
    backups_before = solver.backups
    lower, upper = solver.bounds()
    trace = [(0.0, lower, upper)]
    trials = 0
    rng = np.random.default_rng(settings.seed)
    sweep_time = 0.0
    next_progress = start + settings.progress_every
    next_prune = start + 1.0
    next_corners = start + 2.0
    gamma = solver.prep.discount
    span = float(np.ptp(solver.prep.reward)) or 1.0
    depth_cap = int(math.log(settings.precision * (1 - gamma) / span) / math.log(gamma)) + 1
    max_depth = max(1, min(settings.max_depth, depth_cap))
    while upper - lower > settings.precision and clock() < deadline:
        solver.trial(trial_target(settings, upper - lower), max_depth, deadline)
        trials += 1
        now = clock()
        if sweep_time < settings.sweep_share * (now - start) and solver.beliefs:
            half = settings.sweep_size // 2
            pool = solver.explore(
                rng, max(4, half // 16), min(max_depth, 60), settings.explore, deadline
            )
            solver.explored = [*solver.explored[-3:], pool]
            drawn = pool[rng.choice(len(pool), min(half, len(pool)), replace=False)]
            visited = list(solver.beliefs.values())
            batch = _sample(visited, settings.sweep_size - len(drawn), rng)
            budget = max(0.5, 0.05 * (now - start))
            mixed = np.vstack([batch, drawn])[rng.permutation(len(batch) + len(drawn))]
            solver.sweep_lower(mixed, deadline=min(deadline, now + budget))
            sweep_time += clock() - now
            now = clock()
        if now >= next_prune:
            solver.prune()
            next_prune = now + max(1.0, 0.1 * (now - start))
        if now >= next_corners:
            solver.backup_corners(deadline)
            next_corners = now + max(2.0, 0.2 * (now - start))
        lower, upper = solver.bounds()
        trace.append((now - start, lower, upper))
        if settings.progress_every > 0 and now >= next_progress:
            print(
                f"solve: {now - start:7.1f} s  lower {lower:.5f}  upper {upper:.5f}  "
                f"gap {upper - lower:.5f}  vectors {len(solver.lower)}  points {len(solver.upper)}",
                file=sys.stderr,
            )
            next_progress = now + settings.progress_every
    solver.prune()
    lower, upper = solver.bounds()
    seconds = clock() - start
    trace.append((seconds, lower, upper))
    return SolveResult(
        lower=lower,
        upper=upper,
        seconds=seconds,
        alphas=solver.lower.alphas.copy(),
        actions=solver.lower.actions.copy(),
        trace=tuple(trace),
        trials=trials,
        backups=solver.backups - backups_before,
        converged=upper - lower <= settings.precision,
        upper_points=len(solver.upper),
    )


def trial_target(settings: SolverSettings, gap: float) -> float:
    """A trial's target gap ``ε`` at b0 given the current ``gap`` (value units).

    ``trial_fraction · gap``: shallow trials (each stops where the gap is
    within ``ε γ^-t``), which spread the backups over the beliefs near b0 —
    on SARSOP's TagAvoid 0.9 gave gap 4.8 at 10 s of CPU where 0.2 gave 5.6.
    Once the gap nears the precision, the target is at most half the
    precision (but no less than a fifth of the gap), so that the last trials
    close it with a margin rather than just below the precision.
    """
    target = settings.trial_fraction * gap
    if target >= settings.precision:
        return target
    return max(0.2 * gap, min(target, 0.5 * settings.precision))


def _key(belief: FloatArray) -> bytes:
    """Dictionary key of a belief (rounded so that recomputed copies match)."""
    return np.round(belief, 13).tobytes()


def _draw(rng: np.random.Generator, probabilities: FloatArray) -> NDArray[np.int64]:
    """One draw per row of ``probabilities`` (E, K)."""
    cumulative = probabilities.cumsum(axis=1)
    u = rng.random(len(probabilities)) * cumulative[:, -1]
    draws = (cumulative < u[:, None]).sum(axis=1)
    result: NDArray[np.int64] = np.minimum(draws, probabilities.shape[1] - 1).astype(np.int64)
    return result


def _sample(beliefs: list[FloatArray], size: int, rng: np.random.Generator) -> FloatArray:
    """The newest ``size // 2`` beliefs and the rest drawn without replacement; ``(≤size, S)``."""
    if len(beliefs) <= size:
        return np.array(beliefs)
    newest = beliefs[-(size // 2) :]
    older = len(beliefs) - len(newest)
    drawn = rng.choice(older, size=min(older, size - len(newest)), replace=False)
    return np.array(newest + [beliefs[i] for i in drawn])
