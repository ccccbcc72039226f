"""``clothsep bench gym``: steps per second of ``clothsep/ClothesModel-v0``, one core.

Figures (medians over ``repeats`` runs, on :data:`planning.envs.tables.DEFAULT_MODEL`):

- ``single_steps_per_s_median``: the environment as ``gymnasium.make`` gives
  it (its order-enforcing and passive-checker wrappers), random actions drawn
  beforehand, ``reset`` whenever an episode ends (its time counted);
- ``single_unwrapped_steps_per_s_median``: the same without the wrappers;
- ``vector_steps_per_s_median``: environment steps per second of
  ``gymnasium.make_vec`` with :data:`VECTOR_ENVS` episodes (the native
  numpy vector environment; next-step autoreset).

Target: 100,000 steps/s for the single environment.
"""

from __future__ import annotations

import statistics
import time
from typing import Any

import gymnasium
import numpy as np

from planning.envs import MODEL_ENV_ID
from planning.envs.tables import DEFAULT_MODEL

SINGLE_STEPS = 50_000
VECTOR_ENVS = 1024
VECTOR_STEPS = 100


def _single(env: gymnasium.Env[Any, Any], actions: list[int]) -> float:
    env.reset(seed=0)
    start = time.perf_counter()
    for a in actions:
        _, _, terminated, truncated, _ = env.step(a)
        if terminated or truncated:
            env.reset()
    return len(actions) / (time.perf_counter() - start)


def _vector(envs: gymnasium.vector.VectorEnv[Any, Any, Any], actions: np.ndarray) -> float:
    envs.reset(seed=0)
    start = time.perf_counter()
    for batch in actions:
        envs.step(batch)
    return actions.size / (time.perf_counter() - start)


def run(repeats: int) -> dict[str, Any]:
    """Measure the figures of the module docstring; each a median over ``repeats`` runs."""
    runs = max(1, repeats)
    env = gymnasium.make(MODEL_ENV_ID)
    n_actions = int(env.action_space.n)  # type: ignore[attr-defined]
    rng = np.random.default_rng(0)
    single = rng.integers(n_actions, size=SINGLE_STEPS).tolist()
    batches = rng.integers(n_actions, size=(VECTOR_STEPS, VECTOR_ENVS))
    envs = gymnasium.make_vec(MODEL_ENV_ID, num_envs=VECTOR_ENVS)
    wrapped, raw, vector = [], [], []
    for _ in range(runs):  # interleaved, so that a busy spell of the machine hits all three
        wrapped.append(_single(env, single))
        raw.append(_single(env.unwrapped, single))
        vector.append(_vector(envs, batches))
    env.close()
    envs.close()
    return {
        "repeats": runs,
        "model": DEFAULT_MODEL.name,
        "single_steps_per_run": SINGLE_STEPS,
        "vector_envs": VECTOR_ENVS,
        "vector_steps_per_run": VECTOR_STEPS * VECTOR_ENVS,
        "single_steps_per_s_median": statistics.median(wrapped),
        "single_unwrapped_steps_per_s_median": statistics.median(raw),
        "vector_steps_per_s_median": statistics.median(vector),
    }
