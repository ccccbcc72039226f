"""Action-value dominance (paper section V-A, Fig. 5).

The value of action ``a`` at belief ``b`` is the one-step look-ahead on the
policy's vectors, ``Q(b, a) = b·R_a + γ Σ_o max_i Γ[i] · x_ao`` with ``x_ao``
the unnormalised successor; the policy itself takes ``argmax_a``.  Over a set
of beliefs reachable from b0, an action is *ever optimal* if it is the argmax
somewhere, and *dominated* by ``a'`` if ``Q(b, a') ≥ Q(b, a)`` at every belief.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np

from planning.model import POMDP, FloatArray
from planning.policy import AlphaVectorPolicy
from planning.simulate import bayes_update


@dataclass(frozen=True)
class ActionReport:
    """What the analysis says about one action.

    Attributes:
        action: index.
        name: the action's name.
        optimal_share: share of the beliefs where it is the best action, in [0, 1].
        dominator: the other action at least as good at the largest share of
            beliefs (ties broken by the smallest margin).
        dominator_share: that share, in [0, 1]; 1 means it dominates everywhere.
        margin: ``min_b Q(b, dominator) − Q(b, action)`` (value units; ≥ 0 iff
            the dominator is at least as good everywhere).
    """

    action: int
    name: str
    optimal_share: float
    dominator: int
    dominator_share: float
    margin: float

    @property
    def ever_optimal(self) -> bool:
        """Whether the action is the best one at some belief."""
        return self.optimal_share > 0.0

    @property
    def dominated_by(self) -> int | None:
        """The action that is at least as good at every belief, if there is one."""
        return self.dominator if self.margin >= 0.0 else None


def q_values(model: POMDP, policy: AlphaVectorPolicy, beliefs: FloatArray) -> FloatArray:
    """``Q(b, a)`` for beliefs ``(m, S)``; shape ``(m, A)`` (computed in chunks of beliefs)."""
    alphas = policy.alphas
    obs_t = model.observation.transpose(0, 2, 1)[None]  # (1, A, O, S)
    n_a, n_o = model.n_actions, model.n_observations
    step = max(1, (1 << 22) // (n_a * n_o * len(alphas)))
    future = np.empty((len(beliefs), n_a))
    for start in range(0, len(beliefs), step):
        chunk = beliefs[start : start + step]
        predicted = np.einsum("ms,ast->mat", chunk, model.transition)  # (m, A, S)
        successors = predicted[:, :, None, :] * obs_t  # (m, A, O, S)
        future[start : start + step] = (successors @ alphas.T).max(axis=3).sum(axis=2)
    result: FloatArray = beliefs @ model.reward.T + model.discount * future
    return result


def reachable_beliefs(
    model: POMDP,
    policy: AlphaVectorPolicy,
    rng: np.random.Generator,
    episodes: int = 200,
    steps: int = 30,
    explore: float = 0.3,
) -> FloatArray:
    """Beliefs met from b0 following the policy, taking a random action with prob. ``explore``.

    Returns ``(m, S)``, b0 first, without duplicates, non-terminal beliefs only.
    """
    n_s = model.n_states
    beliefs = np.tile(model.initial_belief, (episodes, 1))
    states = _draw(rng, beliefs)
    seen = [model.initial_belief[None, :]]
    alive = np.ones(episodes, dtype=bool)
    for _ in range(steps):
        live = np.flatnonzero(alive & ~model.terminal[states])
        if not len(live):
            break
        actions = policy.actions(beliefs[live])
        random = rng.random(len(live)) < explore
        actions = np.where(random, rng.integers(0, model.n_actions, len(live)), actions)
        nxt = _draw(rng, model.transition[actions, states[live]])
        obs = _draw(rng, model.observation[actions, nxt])
        beliefs[live] = bayes_update(model, beliefs[live], actions, obs)
        states[live] = nxt
        alive[live] = beliefs[live][:, ~model.terminal].sum(axis=1) > 1e-9
        seen.append(beliefs[live][alive[live]])
    stacked = np.vstack(seen).reshape(-1, n_s)
    _, first = np.unique(np.round(stacked, 9), axis=0, return_index=True)
    result: FloatArray = stacked[np.sort(first)]
    return result


def analyze(model: POMDP, policy: AlphaVectorPolicy, beliefs: FloatArray) -> list[ActionReport]:
    """One report per action over ``beliefs`` ``(m, S)``."""
    q = q_values(model, policy, beliefs)
    best = q.argmax(axis=1)
    reports = []
    for a in range(model.n_actions):
        diff = q - q[:, [a]]  # (m, A): Q(b, a') - Q(b, a)
        share = (diff >= 0.0).mean(axis=0)
        margin = diff.min(axis=0)
        share[a] = margin[a] = -np.inf
        order = np.lexsort((-margin, -share))
        dominator = int(order[0])
        reports.append(
            ActionReport(
                action=a,
                name=model.actions[a],
                optimal_share=float((best == a).mean()),
                dominator=dominator,
                dominator_share=float(share[dominator]),
                margin=float(margin[dominator]),
            )
        )
    return reports


def belief_sweep(
    model: POMDP,
    policy: AlphaVectorPolicy,
    rng: np.random.Generator,
    episodes: int = 3,
    points: int = 20,
    max_steps: int = 30,
) -> tuple[FloatArray, list[int]]:
    """Beliefs of ``episodes`` simulated episodes from b0, linearly interpolated.

    ``points`` beliefs are placed on each segment between consecutive beliefs
    of an episode (its last, terminal belief excluded).  Returns the beliefs
    ``(m, S)`` and the index where each episode starts.
    """
    rows: list[FloatArray] = []
    starts: list[int] = []
    t = np.linspace(0.0, 1.0, points, endpoint=False)[:, None]
    for _ in range(episodes):
        belief = model.initial_belief
        state = int(_draw(rng, belief[None, :])[0])
        path = [belief]
        for _ in range(max_steps):
            a = policy.action(belief)
            state = int(_draw(rng, model.transition[a, state][None, :])[0])
            o = _draw(rng, model.observation[a, state][None, :])
            belief = bayes_update(model, belief[None, :], np.array([a]), o)[0]
            if model.terminal[state] or belief[~model.terminal].sum() < 1e-9:
                break
            path.append(belief)
        starts.append(sum(len(r) for r in rows))
        for p, q in itertools.pairwise(path):
            rows.append((1 - t) * p + t * q)
        rows.append(path[-1][None, :])
    return np.vstack(rows), starts


def plot_action_values(
    model: POMDP,
    policy: AlphaVectorPolicy,
    reports: list[ActionReport],
    path: str,
    rng: np.random.Generator,
) -> None:
    """PNG of ``Q(b, a)`` for every action along :func:`belief_sweep`."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    points = 20
    sweep, starts = belief_sweep(model, policy, rng, points=points)
    q = q_values(model, policy, sweep)
    x = np.arange(len(q)) / points
    figure, axes = plt.subplots(figsize=(13, 6.5))
    colors = [plt.get_cmap("tab20")(i) for i in range(20)]
    colors += [plt.get_cmap("Dark2")(i) for i in range(8)]
    for report in reports:
        a = report.action
        never = not report.ever_optimal
        label = f"{a}: {report.name}" + (" (never best)" if never else "")
        style, width = (":", 1.0) if never else ("-", 1.6)
        axes.plot(x, q[:, a], style, lw=width, color=colors[a % len(colors)], label=label)
    best = q.max(axis=1)
    axes.plot(x, best, color="black", lw=3, alpha=0.3, label="policy value (max over actions)")
    for i, start in enumerate(starts):
        axes.axvline(start / points, color="grey", lw=0.8, ls="--")
        axes.text(
            start / points,
            1.0,
            f" episode {i + 1}",
            transform=axes.get_xaxis_transform(),
            va="top",
            fontsize=8,
            color="grey",
        )
    spread = max(float(np.ptp(best)), 1.0)
    axes.set_ylim(float(best.min()) - 1.0 * spread, float(best.max()) + 0.15 * spread)
    axes.set_xlabel(
        "belief sweep: steps of simulated episodes from b0 (interpolated between steps)"
    )
    axes.set_ylabel("action value Q(b, a)  (expected discounted return)")
    axes.set_title("Action values along a belief sweep (dotted: never best over reachable beliefs)")
    axes.grid(alpha=0.3)
    axes.legend(loc="center left", bbox_to_anchor=(1.01, 0.5), fontsize=8, frameon=False)
    figure.tight_layout()
    figure.savefig(path, dpi=110)
    plt.close(figure)


def analyze_and_plot(
    model: POMDP, policy: AlphaVectorPolicy, path: str, seed: int
) -> tuple[FloatArray, list[ActionReport]]:
    """Fig. 5 in one call: beliefs reachable from b0 (sampled with ``seed``), one
    report per action over them, and their action values drawn to ``path``;
    ``(beliefs, reports)``."""
    rng = np.random.default_rng(seed)
    beliefs = reachable_beliefs(model, policy, rng)
    reports = analyze(model, policy, beliefs)
    plot_action_values(model, policy, reports, path, rng)
    return beliefs, reports


def _draw(rng: np.random.Generator, probabilities: FloatArray) -> np.ndarray:
    cumulative = probabilities.cumsum(axis=1)
    u = rng.random(len(probabilities)) * cumulative[:, -1]
    return np.minimum((cumulative < u[:, None]).sum(axis=1), probabilities.shape[1] - 1)
