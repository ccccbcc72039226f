"""``improve``: experiment → learn → solve → experiment, round after round, resumable.

Folder layout under ``out`` (one folder per round)::

    round-0/            episode logs and episodes.jsonl of the scenario as given
    round-1/model.yaml  learned from every log of round 0 on the scenario's own model
    round-1/model.policy  solved for it
    round-1/scenario.yaml the scenario with that model and policy (name ``NAME-round1``)
    round-1/...         its episode logs and episodes.jsonl
    round-2/model.yaml  learned from every log of rounds 0 and 1 on the scenario's own model
    ...

Round ``r`` runs seeds ``first_seed + r·episodes`` … ``+ episodes − 1``: every
round is measured on piles no model was learned from.  Learning always starts
from the scenario's own model with all earlier rounds' logs (the same logs
give the same file, so a resumed round learns the same model); a round's
policy is kept when its model file is unchanged and the policy is there
(a solve is time-bounded, so re-solving would give another policy), and the
experiment keeps every episode whose complete log is already in the round's
folder (:mod:`behaviors.lab.resume`).  A round whose policy must be solved
again (it is missing, or the round's model changed) while its folder holds
episode logs is refused: those episodes ran another policy.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from behaviors.episodes.scenario import load_scenario
from behaviors.errors import ExecutiveInputError
from behaviors.lab.learner import LearnResult, check_learnable, learn
from perception.files import write_text_atomic

#: ``experiment(scenario file, seeds, folder) -> rows``: runs (or resumes) one round's episodes.
Experiment = Callable[[Path, Sequence[int], Path], list[dict[str, Any]]]
#: ``solve(model file, policy file)``: writes a policy for the model.
Solve = Callable[[Path, Path], None]


@dataclass(frozen=True)
class Round:
    """One round of ``improve``.

    Attributes:
        index: 0 for the scenario as given.
        scenario: the scenario file the round ran.
        rows: its episodes' batch rows (``behaviors.lab.experiments.episode_row``).
        learned: what was learned for it (``None`` for round 0).
        solved: its policy was solved in this run (``False``: kept, or round 0).
    """

    index: int
    scenario: Path
    rows: tuple[dict[str, Any], ...]
    learned: LearnResult | None
    solved: bool


def round_dir(out: Path, index: int) -> Path:
    """The folder of round ``index``."""
    return out / f"round-{index}"


def round_seeds(first_seed: int, episodes: int, index: int) -> list[int]:
    """The seeds of round ``index``: fresh piles every round."""
    start = first_seed + index * episodes
    return list(range(start, start + episodes))


def _round_scenario(scenario: Path, folder: Path, index: int) -> Path:
    """Write the round's scenario: the given one with the round's model, policy and name."""
    data = yaml.safe_load(scenario.read_text(encoding="utf-8"))
    name = load_scenario(scenario).name
    data.update(name=f"{name}-round{index}", model="model.yaml", policy="model.policy")
    path = folder / "scenario.yaml"
    text = yaml.safe_dump(data, sort_keys=False)
    if not path.is_file() or path.read_text(encoding="utf-8") != text:
        write_text_atomic(path, text)
    load_scenario(path)  # checks it
    return path


def _model_and_policy(
    scenario: Path, out: Path, index: int, solve: Solve, prior_weight: int | None = None
) -> tuple[LearnResult, bool]:
    """Learn the round's model from all earlier rounds' logs; solve it unless kept."""
    folder = round_dir(out, index)
    folder.mkdir(parents=True, exist_ok=True)
    model, policy = folder / "model.yaml", folder / "model.policy"
    before = model.read_bytes() if model.is_file() else None
    base = load_scenario(scenario).model
    learned = learn([round_dir(out, i) for i in range(index)], base, model, prior_weight)
    if before == model.read_bytes() and policy.is_file():
        return learned, False
    stale = sorted(folder.glob("*.jsonl"))
    if stale:
        raise ExecutiveInputError(
            f"{folder}: episode logs: {len(stale)} were run with a policy that is gone or "
            "belongs to another model (the round's model changed); move them away to re-run "
            "the round"
        )
    policy.unlink(missing_ok=True)  # a policy of another model must not survive
    solve(model, policy)
    return learned, True


def improve(
    scenario: Path,
    *,
    rounds: int,
    episodes: int,
    out: Path,
    first_seed: int,
    experiment: Experiment,
    solve: Solve,
    on_round: Callable[[Round], None] | None = None,
    prior_weight: int | None = None,
) -> list[Round]:
    """Run rounds 0 … ``rounds`` (see the module docstring); ``on_round`` sees each as it ends.

    ``prior_weight``: learning from a base model whose tables are percentages or
    probabilities (the paper's) counts each of their rows as this many trials
    (``clothsep learn --prior-weight``); a base in counts needs none.

    Raises:
        ExecutiveInputError: bad arguments or scenario (before anything runs).
    """
    if rounds < 0:
        raise ExecutiveInputError(f"improve: --rounds: expected >= 0, found {rounds}")
    if episodes < 1:
        raise ExecutiveInputError(f"improve: --episodes: expected >= 1, found {episodes}")
    base = load_scenario(scenario).model  # a bad scenario fails here, first
    if rounds > 0:
        check_learnable(base, prior_weight)  # ... and a base learning would refuse
    done: list[Round] = []
    for index in range(rounds + 1):
        folder = round_dir(out, index)
        folder.mkdir(parents=True, exist_ok=True)
        learned, solved, ran = None, False, scenario
        if index > 0:
            learned, solved = _model_and_policy(scenario, out, index, solve, prior_weight)
            ran = _round_scenario(scenario, folder, index)
        rows = experiment(ran, round_seeds(first_seed, episodes, index), folder)
        result = Round(index, ran, tuple(rows), learned, solved)
        done.append(result)
        if on_round is not None:
            on_round(result)
    return done
