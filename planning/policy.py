"""Alpha-vector policies and their file format.

A policy is a set of alpha vectors ``Γ`` (N, S), each tagged with an action:
``action(b) = actions[argmax_i Γ[i] · b]`` and ``value(b) = max_i Γ[i] · b``.

File format ``clothsep-policy/1`` (JSON, UTF-8)::

    {
      "format": "clothsep-policy/1",
      "model_digest": "<POMDP.digest() of the model it was solved for>",
      "states": ["...", ...],            # S names, the order of every vector
      "actions": ["...", ...],           # A names; vectors refer to them by index
      "vectors": [{"action": 0, "values": [v_0, ..., v_{S-1}]}, ...],
      "lower": -1.0, "upper": 0.5,       # bounds at b0 when solved (optional)
      "solve_seconds": 60.0,             # optional
      "provenance": "free text"          # optional
    }

``load_policy(path, model)`` refuses a file whose digest differs from
``model.digest()`` (a policy is never used with the wrong model).
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from planning.errors import PlanningInputError
from planning.files import write_text_atomic
from planning.model import POMDP, FloatArray

FORMAT = "clothsep-policy/1"


@dataclass(frozen=True, eq=False)
class AlphaVectorPolicy:
    """A policy given by alpha vectors.

    Attributes:
        alphas: ``(N, S)`` float64, value units (discounted return).
        vector_actions: ``(N,)`` int64, index into ``action_names`` of each vector.
        action_names: the model's action names, length A.
        state_names: the model's state names, length S.
        model_digest: ``POMDP.digest()`` of the model solved.
        lower: lower bound at b0 when solved (NaN if unknown).
        upper: upper bound at b0 when solved (NaN if unknown).
        solve_seconds: time spent solving (NaN if unknown).
        provenance: free text.
    """

    alphas: FloatArray
    vector_actions: NDArray[np.int64]
    action_names: tuple[str, ...]
    state_names: tuple[str, ...]
    model_digest: str
    lower: float = math.nan
    upper: float = math.nan
    solve_seconds: float = math.nan
    provenance: str = ""
    _alphas_c: FloatArray = field(init=False, repr=False)
    _alphas_32: NDArray[np.float32] = field(init=False, repr=False)

    def __post_init__(self) -> None:
        n, n_s = self.alphas.shape
        if n == 0:
            raise ValueError("AlphaVectorPolicy needs at least one vector")
        if n_s != len(self.state_names) or self.vector_actions.shape != (n,):
            raise ValueError("AlphaVectorPolicy: alphas, vector_actions and names disagree")
        object.__setattr__(self, "_alphas_c", np.ascontiguousarray(self.alphas, dtype=np.float64))
        object.__setattr__(self, "_alphas_32", self._alphas_c.astype(np.float32))
        self.alphas.setflags(write=False)
        self.vector_actions.setflags(write=False)

    @classmethod
    def for_model(
        cls,
        model: POMDP,
        alphas: FloatArray,
        vector_actions: NDArray[np.int64],
        **metadata: Any,
    ) -> AlphaVectorPolicy:
        """A policy for ``model`` (names and digest taken from it)."""
        return cls(
            alphas=np.array(alphas, dtype=np.float64),
            vector_actions=np.array(vector_actions, dtype=np.int64),
            action_names=model.actions,
            state_names=model.states,
            model_digest=model.digest(),
            **metadata,
        )

    def action(self, belief: FloatArray) -> int:
        """Index of the action to take at ``belief`` (S,): that of the best vector.

        The vectors are compared in float32 (half the memory traffic of a
        lookup); vectors within float32 rounding of each other (~1e-6 of the
        value) are ties either way.
        """
        best = (self._alphas_32 @ belief.astype(np.float32)).argmax()
        return int(self.vector_actions[best])

    def actions(self, beliefs: FloatArray) -> NDArray[np.int64]:
        """``(E,)`` action indices for beliefs ``(E, S)``."""
        best = np.argmax(beliefs @ self._alphas_c.T, axis=1)
        result: NDArray[np.int64] = self.vector_actions[best]
        return result

    def value(self, belief: FloatArray) -> float:
        """The policy's value bound at ``belief`` (S,): ``max_i Γ[i] · b``."""
        return float(np.max(self._alphas_c @ belief))

    def action_values(self, beliefs: FloatArray) -> FloatArray:
        """Best vector value per action at each belief, ``(m, A)``; −inf: no vector."""
        beliefs = np.atleast_2d(beliefs)
        values = beliefs @ self._alphas_c.T  # (m, N)
        result = np.full((beliefs.shape[0], len(self.action_names)), -np.inf)
        for a in np.unique(self.vector_actions):
            result[:, a] = values[:, self.vector_actions == a].max(axis=1)
        return result

    def check_model(self, model: POMDP, source: str = "policy") -> None:
        """Raise PlanningInputError unless this policy was solved for ``model``."""
        digest = model.digest()
        if digest != self.model_digest:
            raise PlanningInputError(
                f"{source}: model_digest: expected {digest[:16]}… (the model given), "
                f"found {self.model_digest[:16]}… (solved for a different model)"
            )


def save_policy(policy: AlphaVectorPolicy, path: str | Path) -> None:
    """Write ``policy`` to ``path`` in the ``clothsep-policy/1`` format, atomically."""
    document: dict[str, Any] = {
        "format": FORMAT,
        "model_digest": policy.model_digest,
        "states": list(policy.state_names),
        "actions": list(policy.action_names),
        "vectors": [
            {"action": int(a), "values": [float(v) for v in row]}
            for a, row in zip(policy.vector_actions, policy.alphas, strict=True)
        ],
        "provenance": policy.provenance,
    }
    for key in ("lower", "upper", "solve_seconds"):
        value = float(getattr(policy, key))
        if math.isfinite(value):
            document[key] = value
    write_text_atomic(path, json.dumps(document, indent=1) + "\n", make_parents=True)


def load_policy(path: str | Path, model: POMDP | None = None) -> AlphaVectorPolicy:
    """Read a ``clothsep-policy/1`` file; with ``model``, refuse one solved for another model.

    Either format, ours or SARSOP's XML: :func:`planning.policy_files.read_policy`.
    """
    source = str(path)
    try:
        text = Path(path).read_text(encoding="utf-8")
        if text.lstrip().startswith("<"):
            raise PlanningInputError(
                f"{source}: a SARSOP XML policy, not {FORMAT} (planning.policy_files reads both)"
            )
        document = json.loads(text)
    except OSError as error:
        raise PlanningInputError(
            f"{source}: cannot read the policy file: {error.strerror}"
        ) from None
    except (json.JSONDecodeError, UnicodeDecodeError) as error:
        raise PlanningInputError(f"{source}: expected a JSON policy file, found {error}") from None
    if not isinstance(document, dict):
        raise PlanningInputError(
            f"{source}: expected a JSON object, found {type(document).__name__}"
        )
    if document.get("format") != FORMAT:
        raise PlanningInputError(
            f"{source}: format: expected {FORMAT!r}, found {document.get('format')!r}"
        )
    states = _names(document, "states", source)
    actions = _names(document, "actions", source)
    digest = document.get("model_digest")
    if not isinstance(digest, str) or len(digest) != 64:
        raise PlanningInputError(
            f"{source}: model_digest: expected 64 hex digits, found {digest!r}"
        )
    vectors = document.get("vectors")
    if not isinstance(vectors, list) or not vectors:
        raise PlanningInputError(
            f"{source}: vectors: expected a non-empty list, found {vectors!r:.40}"
        )
    rows: list[list[float]] = []
    acts: list[int] = []
    for i, vector in enumerate(vectors):
        where = f"{source}: vectors[{i}]"
        if not isinstance(vector, dict):
            raise PlanningInputError(f"{where}: expected an object, found {vector!r:.40}")
        action = vector.get("action")
        if (
            not isinstance(action, int)
            or isinstance(action, bool)
            or not 0 <= action < len(actions)
        ):
            raise PlanningInputError(
                f"{where}.action: expected an index in 0..{len(actions) - 1}, found {action!r}"
            )
        values = vector.get("values")
        if (
            not isinstance(values, list)
            or len(values) != len(states)
            or not all(isinstance(v, int | float) and math.isfinite(v) for v in values)
        ):
            raise PlanningInputError(
                f"{where}.values: expected {len(states)} finite numbers, found {values!r:.60}"
            )
        rows.append([float(v) for v in values])
        acts.append(action)
    policy = AlphaVectorPolicy(
        alphas=np.array(rows),
        vector_actions=np.array(acts, dtype=np.int64),
        action_names=actions,
        state_names=states,
        model_digest=digest,
        lower=_number(document, "lower", source),
        upper=_number(document, "upper", source),
        solve_seconds=_number(document, "solve_seconds", source),
        provenance=str(document.get("provenance", "")),
    )
    if model is not None:
        policy.check_model(model, source)
    return policy


def _names(document: dict[str, Any], key: str, source: str) -> tuple[str, ...]:
    names = document.get(key)
    if not isinstance(names, list) or not names or not all(isinstance(n, str) for n in names):
        raise PlanningInputError(
            f"{source}: {key}: expected a non-empty list of names, found {names!r:.40}"
        )
    return tuple(names)


def _number(document: dict[str, Any], key: str, source: str) -> float:
    value = document.get(key, math.nan)
    if not isinstance(value, int | float) or isinstance(value, bool):
        raise PlanningInputError(f"{source}: {key}: expected a number, found {value!r}")
    return float(value)
