"""Table III from episode summaries; the experiment command's bad arguments."""

from __future__ import annotations

from pathlib import Path

import pytest

from behaviors.cli import main
from behaviors.lab.experiments import render_table, table_iii


def _row(
    scenario: str,
    outcome: str,
    actions: int,
    distinct: int,
    first: int | None,
    removed: int,
    separated: bool,
) -> dict[str, object]:
    return {
        "scenario": scenario,
        "outcome": outcome,
        "actions": actions,
        "distinct_actions": distinct,
        "first_removal_action": first,
        "garments_removed": removed,
        "garments_total": 3,
        "separated": separated,
        "model_actions": 22,
        "discounted_return": float(removed),
    }


def test_table_iii_per_scenario() -> None:
    rows = [
        _row("a", "goal", 4, 2, 2, 3, True),
        _row("b", "truncated", 40, 6, None, 0, False),
        _row("a", "failed", 2, 2, 1, 2, False),
        _row("a", "goal", 6, 3, 3, 2, False),  # the planner's goal, one garment lost
    ]
    rows[0]["paper_row"] = rows[2]["paper_row"] = rows[3]["paper_row"] = "pomdp-3-partial"
    rows[0].update(moves=3, moves_taking_several=1)
    rows[3].update(moves=4, moves_taking_several=2)
    a, b = table_iii(rows)
    assert (a.scenario, a.episodes, b.scenario, b.episodes) == ("a", 3, "b", 1)
    assert a.goal_percent == pytest.approx(100 / 3)
    assert a.actions_mean == pytest.approx(4.0) and a.diversity_mean == pytest.approx(7 / 3)
    assert a.first_removal_mean == pytest.approx(2.0) and b.first_removal_mean is None
    assert a.outcomes == {"goal": 2, "truncated": 0, "aborted": 0, "failed": 1}
    assert a.removed_mean == pytest.approx(7 / 3)
    assert a.diversity_percent == pytest.approx(100 * (7 / 3) / 22)
    assert a.return_mean == pytest.approx(7 / 3)
    assert a.actions_interval[0] < 4.0 < a.actions_interval[1]
    assert a.goal_with_garments_left == 1  # the planner's goal with a garment out of the basket
    text = render_table([a, b]).splitlines()
    assert text[0].split()[:3] == ["scenario", "n", "goal"]
    cells = text[1].split()
    assert cells[:3] == ["a", "3", "33"] and cells[3] == "6-79"  # Wilson interval of 1 in 3
    assert cells[5] == "-1.0-9.0"  # mean 4, sd 2, n 3: 4 +- t(0.975, 2) 4.303 * 2 / sqrt(3)
    assert cells[-3:] == ["2/0/0/1", "1", "3/7"]  # 3 of 7 moves took two or more
    assert (a.moves, a.moves_taking_several) == (7, 3)
    assert text[2].split()[:5] == ["paper:", "pomdp-3-partial", "90", "12.10", "36%"]
    # distinct actions 2, 2, 3: 7/3 +- 4.303 * 0.577 / sqrt(3); first removals 1, 2, 3: 2 +- 2.48
    assert cells[6:11] == ["2.3", "0.9-3.8", "11%", "2.0", "-0.5-4.5"]
    assert a.first_removal_episodes == 3 and b.first_removal_episodes == 0
    assert b.first_removal_interval is None
    assert text[3].split()[7:11] == ["-", "27%", "-", "-"]  # one episode, no removal in b
    assert a.lost == 0 and a.stray == 0 and a.goal_interval[0] < 33 < a.goal_interval[1]


def test_oracle_rows_are_labelled_diagnostic_and_count_lost_garments() -> None:
    row = {**_row("o", "goal", 5, 2, 2, 2, False), "planner": "oracle", "garments_lost": 1}
    (table,) = table_iii([row, {**row, "garments_lost": 0, "garments_stray": 1}])
    assert table.scenario == "o (diagnostic)"
    assert (table.lost, table.stray) == (1, 1)


@pytest.mark.parametrize("planner", ["random", "greedy"])
def test_the_other_diagnostic_planners_rows_are_labelled_too(planner: str) -> None:
    row = {**_row("d", "failed", 1, 1, 1, 2, False), "planner": planner}
    (table,) = table_iii([row])
    assert table.scenario == "d (diagnostic)"
    (plain,) = table_iii([{**row, "planner": "mdp"}])
    assert plain.scenario == "d"


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["--episodes", "0"], "experiment: --episodes: expected >= 1, found 0"),
        (["--workers", "0"], "experiment: --workers: expected >= 1, found 0"),
        (["--walls", "w.jsonl"], "experiment: --walls, --probes: expected --estimate as well"),
        (
            ["--estimate", "--cluster", "auto"],
            "experiment: --estimate: expected the local pool, not --cluster (the estimate "
            "is for this machine's workers)",
        ),
        (["--estimate", "--probes", "0"], "experiment: --probes: expected >= 1, found 0"),
    ],
)
def test_bad_experiment_arguments_get_one_line(
    argv: list[str], message: str, capsys: pytest.CaptureFixture[str], scenario_file: Path
) -> None:
    assert main(["experiment", str(scenario_file), *argv]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err == [f"clothsep: error: {message}"]


def test_a_bad_scenario_stops_the_batch_before_it_starts(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: x\n")
    assert main(["experiment", str(bad), "--out", str(tmp_path / "out")]) == 2
    assert str(bad) in capsys.readouterr().err
    assert not (tmp_path / "out").exists()
