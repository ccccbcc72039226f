"""Alpha-vector policies: the file format, the model check, SARSOP's XML."""

from __future__ import annotations

import json
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from planning.clothes import ClothesModel, load_clothes_model
from planning.errors import PlanningInputError
from planning.policy import AlphaVectorPolicy, load_policy, save_policy
from planning.policy_files import read_policy
from planning.sarsop_policy import read_sarsop_policy, write_sarsop_policy
from planning.solver import SolverSettings, solve
from planning.solver.baselines import qmdp_policy
from tests.planning.test_solver import TIGER_VALUE, random_model, tiger

PAPER = Path(__file__).resolve().parents[2] / "models" / "paper.yaml"


def _tiger_policy() -> AlphaVectorPolicy:
    model = tiger()
    result = solve(model, SolverSettings(precision=1e-2, timeout=10.0))
    return AlphaVectorPolicy.for_model(
        model, result.alphas, result.actions, lower=result.lower, upper=result.upper
    )


def test_action_and_value_follow_the_best_vector() -> None:
    policy = _tiger_policy()
    b0 = np.array([0.5, 0.5])
    assert policy.value(b0) == pytest.approx(TIGER_VALUE, abs=0.01)
    assert policy.action(b0) == 0  # listen when unsure
    assert policy.action(np.array([0.02, 0.98])) == 1  # tiger right: open left
    assert policy.action(np.array([0.98, 0.02])) == 2
    beliefs = np.array([[0.5, 0.5], [0.02, 0.98], [0.98, 0.02]])
    assert policy.actions(beliefs).tolist() == [0, 1, 2]
    values = policy.action_values(beliefs)
    assert values.shape == (3, 3)
    assert np.allclose(values.max(axis=1), [policy.value(b) for b in beliefs])


def test_save_and_load_round_trip(tmp_path: Path) -> None:
    policy = _tiger_policy()
    path = tmp_path / "tiger.policy.json"
    save_policy(policy, path)
    loaded = load_policy(path, tiger())
    assert np.array_equal(loaded.alphas, policy.alphas)
    assert np.array_equal(loaded.vector_actions, policy.vector_actions)
    assert loaded.action_names == policy.action_names
    assert loaded.lower == policy.lower and loaded.upper == policy.upper
    assert json.loads(path.read_text())["format"] == "clothsep-policy/1"
    assert not list(tmp_path.glob(".*.tmp"))


def test_load_refuses_a_policy_for_another_model(tmp_path: Path) -> None:
    path = tmp_path / "tiger.json"
    save_policy(_tiger_policy(), path)
    other = random_model(np.random.default_rng(0), 2, 3, 2, 0.95)
    with pytest.raises(PlanningInputError, match="model_digest"):
        load_policy(path, other)


@pytest.mark.parametrize(
    ("edit", "field"),
    [
        (lambda d: d.update(format="x"), "format"),
        (lambda d: d["vectors"][0].update(action=7), r"vectors\[0\]\.action"),
        (lambda d: d["vectors"][0].update(values=[1.0]), r"vectors\[0\]\.values"),
        (lambda d: d.update(vectors=[]), "vectors"),
        (lambda d: d.update(model_digest="abc"), "model_digest"),
    ],
)
def test_load_names_the_bad_field(
    tmp_path: Path, edit: Callable[[dict[str, Any]], None], field: str
) -> None:
    path = tmp_path / "p.json"
    save_policy(_tiger_policy(), path)
    document = json.loads(path.read_text())
    edit(document)
    path.write_text(json.dumps(document))
    with pytest.raises(PlanningInputError, match=f"{path}: {field}"):
        load_policy(path)


def test_load_rejects_non_json(tmp_path: Path) -> None:
    path = tmp_path / "p.json"
    path.write_text("vectors: [1, 2]")
    with pytest.raises(PlanningInputError, match="JSON"):
        load_policy(path)


def test_sarsop_xml_round_trip(tmp_path: Path) -> None:
    policy = _tiger_policy()
    path = tmp_path / "tiger.policy"
    write_sarsop_policy(policy, path, model_name="Tiger.pomdp")
    text = path.read_text()
    assert '<Policy version="0.1" type="value" model="Tiger.pomdp">' in text
    assert f'numVectors="{len(policy.alphas)}"' in text
    loaded = read_sarsop_policy(path, tiger())
    assert np.allclose(loaded.alphas, policy.alphas)
    assert np.array_equal(loaded.vector_actions, policy.vector_actions)
    assert loaded.model_digest == tiger().digest()


SARSOP_TIGER = """<?xml version="1.0" encoding="ISO-8859-1"?>
<Policy version="0.1" type="value" model="tiger.pomdp" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance">
<AlphaVector vectorLength="2" numObsValue="1" numVectors="3">
<Vector action="0" obsValue="0">-81.5975 3.01448 </Vector>
<Vector action="1" obsValue="0">3.01448 -81.5975 </Vector>
<SparseVector action="2" obsValue="0"><Entry>1 19.0</Entry></SparseVector>
</AlphaVector> </Policy>
"""


def test_reads_pomdpsol_output_including_sparse_vectors(tmp_path: Path) -> None:
    path = tmp_path / "out.policy"
    path.write_text(SARSOP_TIGER)
    policy = read_sarsop_policy(path, tiger())
    assert policy.alphas.tolist() == [[-81.5975, 3.01448], [3.01448, -81.5975], [0.0, 19.0]]
    assert policy.vector_actions.tolist() == [0, 1, 2]


def test_sarsop_reader_checks_the_vector_length(tmp_path: Path) -> None:
    path = tmp_path / "out.policy"
    path.write_text(SARSOP_TIGER.replace('vectorLength="2"', 'vectorLength="3"'))
    with pytest.raises(PlanningInputError, match="vectorLength"):
        read_sarsop_policy(path, tiger())
    path.write_text(SARSOP_TIGER.replace('action="1"', 'action="9"'))
    with pytest.raises(PlanningInputError, match="action"):
        read_sarsop_policy(path, tiger())


def test_read_policy_reads_sarsop_xml_given_the_model(tmp_path: Path) -> None:
    path = tmp_path / "out.policy"
    path.write_text(SARSOP_TIGER)
    assert read_policy(path, tiger()).vector_actions.tolist() == [0, 1, 2]
    with pytest.raises(PlanningInputError, match="needs its model"):
        read_policy(path)
    with pytest.raises(PlanningInputError, match="a SARSOP XML policy, not clothsep-policy/1"):
        load_policy(path, tiger())


def test_cap_eight_policy_round_trips_and_is_refused_by_the_paper_model(
    k8: ClothesModel, tmp_path: Path
) -> None:
    policy = qmdp_policy(k8.pomdp)
    path = tmp_path / "k8.policy"
    save_policy(policy, path)
    again = load_policy(path, k8.pomdp)
    assert again.state_names[-1] == "Lgt8-Rgt8" and again.alphas.shape == (22, 100)
    b = k8.pomdp.initial_belief
    assert again.action(b) == policy.action(b) and again.value(b) == policy.value(b)
    with pytest.raises(PlanningInputError, match="model_digest"):
        load_policy(path, load_clothes_model(PAPER).pomdp)
