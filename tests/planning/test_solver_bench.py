"""``clothsep bench solver``: its parts and budgets (the figures themselves take minutes)."""

from __future__ import annotations

import pytest

from behaviors.cli import main
from planning.solver_bench import cap8_model, run


def test_cap8_model_is_the_100_state_clothes_model() -> None:
    model = cap8_model()
    assert (model.n_states, model.n_actions, model.n_observations) == (100, 22, 100)
    assert model.states[-1] == "Lgt8-Rgt8"


@pytest.mark.parametrize(
    ("argv", "fragment"),
    [
        (["--only", "paper,bogus"], "--only: expected some of paper, tiger, hallway, cap8"),
        (["--only", "cap8", "--budgets", "10,-1"], "--budgets: expected positive seconds"),
        (["--only", "cap8", "--budgets", "ten"], "found 'ten'"),
    ],
)
def test_bad_parts_and_budgets_are_one_line_exit_2(
    argv: list[str], fragment: str, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["bench", "solver", *argv]) == 2
    err = capsys.readouterr().err
    assert fragment in err and len(err.strip().splitlines()) == 1


def test_budgets_belong_to_the_solver_bench(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["bench", "planning", "--budgets", "10"]) == 2
    assert "bench planning: --budgets: only for bench solver" in capsys.readouterr().err


def test_tiger_part_alone_reports_only_tiger() -> None:
    figures = run(1, only=["tiger"])
    assert set(figures) == {"repeats", "tiger_solve_s", "tiger_lower", "tiger_upper"}
    assert figures["tiger_lower"] <= figures["tiger_upper"]
