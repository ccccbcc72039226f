"""``clothsep solve``, ``simulate-model`` and ``analyze`` end to end (short time limits)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from behaviors.cli import main
from planning.policy import load_policy
from planning.sarsop_policy import read_sarsop_policy
from tests.planning.test_solver import TIGER, tiger

PAPER = str(Path(__file__).resolve().parents[2] / "models" / "paper.yaml")


@pytest.fixture()
def tiger_file(tmp_path: Path) -> Path:
    path = tmp_path / "tiger.pomdp"
    path.write_text(TIGER)
    return path


def test_solve_writes_a_policy_and_prints_json(
    tiger_file: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "tiger.json"
    # Tiger reaches the precision in well under a second; the budget only bounds a busy machine
    assert main(["solve", str(tiger_file), "--timeout", "300", "-o", str(out), "--json"]) == 0
    figures = json.loads(capsys.readouterr().out)
    assert abs(figures["lower"] - 19.37) <= 0.01 and abs(figures["upper"] - 19.37) <= 0.01
    assert figures["vectors"] == len(load_policy(out, tiger()).alphas)
    assert set(figures) >= {"lower", "upper", "seconds", "vectors", "budget", "compaction"}
    phases = figures["phases"]
    assert set(phases) == {"setup", "search", "compaction", "writing"}
    budgeted = phases["search"] + phases["compaction"] + phases["writing"]
    assert figures["budgeted_seconds"] == pytest.approx(budgeted)
    assert figures["compaction"]["complete"] is True  # Tiger converges early: time is left


def test_a_tiny_budget_still_writes_a_valid_policy(
    tiger_file: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "tiger.json"
    args = ["solve", str(tiger_file), "--timeout", "0.05", "--precision", "1e-9", "-o", str(out)]
    assert main([*args, "--json", "--quiet"]) == 0
    figures = json.loads(capsys.readouterr().out)
    policy = load_policy(out, tiger())
    value = policy.value(tiger().initial_belief)
    assert figures["lower"] - 1e-9 <= value <= figures["upper"] + 1e-9
    assert figures["budgeted_seconds"] < 5.0  # loose on purpose: the fake-clock tests are exact


def test_solve_sarsop_format_round_trips(tiger_file: Path, tmp_path: Path) -> None:
    out = tmp_path / "tiger.policy"
    assert (
        main(
            [
                "solve",
                str(tiger_file),
                "--timeout",
                "5",
                "-o",
                str(out),
                "--format",
                "sarsop",
                "--quiet",
            ]
        )
        == 0
    )
    assert len(read_sarsop_policy(out, tiger()).alphas) >= 1


def test_simulate_model_on_the_paper_model_prints_table_iii(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "paper.json"
    assert main(["solve", PAPER, "--timeout", "3", "-o", str(out), "--quiet"]) == 0
    capsys.readouterr()
    args = ["simulate-model", PAPER, str(out), "--episodes", "50", "--seed", "2", "--json"]
    assert main([*args, "--garments", "5"]) == 0
    figures = json.loads(capsys.readouterr().out)
    for key in (
        "goal_reached_percent",
        "average_actions",
        "actions_used_percent",
        "first_removal_step_mean",
        "discounted_return_mean",
    ):
        assert key in figures
    assert figures["garments"] == 5
    assert main(["simulate-model", PAPER, "mdp", "--episodes", "20", "--seed", "2"]) == 0
    assert "goal_reached_percent" in capsys.readouterr().out


def test_analyze_prints_a_report_and_writes_a_png(
    tiger_file: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    policy = tmp_path / "tiger.json"
    assert main(["solve", str(tiger_file), "--timeout", "300", "-o", str(policy), "--quiet"]) == 0
    capsys.readouterr()
    png = tmp_path / "values.png"
    code = main(["analyze", str(policy), "--model", str(tiger_file), "-o", str(png), "--json"])
    assert code == 0
    report = json.loads(capsys.readouterr().out)
    assert [r["name"] for r in report["actions"]] == ["listen", "open-left", "open-right"]
    assert all(r["ever_optimal"] for r in report["actions"])
    assert png.stat().st_size > 1000


def test_bad_input_is_one_line_and_exit_2(
    tiger_file: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    policy = tmp_path / "tiger.json"
    assert main(["solve", str(tiger_file), "--timeout", "2", "-o", str(policy), "--quiet"]) == 0
    capsys.readouterr()
    # A policy solved for Tiger refused for the paper model.
    assert main(["simulate-model", PAPER, str(policy), "--episodes", "5"]) == 2
    err = capsys.readouterr().err
    assert "model_digest" in err and err.count("\n") == 1
    assert main(["solve", str(tiger_file), "--timeout", "-1", "-o", str(policy)]) == 2
    assert "--timeout" in capsys.readouterr().err
    assert (
        main(
            [
                "analyze",
                str(tmp_path / "missing.json"),
                "--model",
                str(tiger_file),
                "-o",
                str(tmp_path / "x.png"),
            ]
        )
        == 2
    )


def test_simulate_model_takes_piles_beyond_the_count_cap(
    capsys: pytest.CaptureFixture[str],
) -> None:
    k8 = Path(PAPER).with_name("twin-k8-learned")
    args = ["simulate-model", f"{k8}.yaml", f"{k8}.policy"]
    assert main([*args, "--garments", "8", "--episodes", "20", "--seed", "1", "--json"]) == 0
    figures = json.loads(capsys.readouterr().out)
    assert figures["garments"] == 8
    goal_fraction = figures["goal_reached_percent"] / 100
    assert goal_fraction > 0.5  # the K = 8 policy separates most 8-garment piles of its model
    # eight garments cannot be removed one at a time in fewer than eight actions
    assert figures["average_actions"] >= 8 * goal_fraction


def test_simulate_model_refuses_an_empty_pile(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["simulate-model", PAPER, "mdp", "--garments", "0"]) == 2
    assert "--garments: expected at least 1, found 0" in capsys.readouterr().err
