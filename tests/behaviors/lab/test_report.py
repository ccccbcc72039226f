"""``clothsep report`` without the replays: Table III as Markdown, Fig. 4, bad folders."""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

import pytest

from behaviors.cli import main
from behaviors.episodes.episode_log import dumps
from behaviors.episodes.scenario import load_scenario
from behaviors.episodes.session import run_scenario
from behaviors.lab.report import outcome_kind, write_report
from tests.behaviors.conftest import write_scenario
from tests.behaviors.fakes import fake_builder


def _row(seed: int, outcome: str, separated: bool, removed: int) -> dict[str, object]:
    return {
        "type": "episode", "scenario": "twin-3", "planner": "pomdp",
        "paper_row": "pomdp-3-partial", "seed": seed, "log": f"elsewhere/twin-3-seed{seed}.jsonl",
        "outcome": outcome, "actions": 4, "distinct_actions": 2, "first_removal_action": 2,
        "garments_removed": removed, "garments_total": 3, "separated": separated,
        "model_actions": 22, "discounted_return": 1.5, "garments_lost": 0, "garments_stray": 0,
    }  # fmt: skip


#: The twin's model: Fig. 5 is drawn for it and the policy given (the fakes' planner
#: ignores both).
MODELS = Path(__file__).resolve().parents[3] / "models"


def _results(
    tmp_path: Path,
    name: str = "batch",
    scenario: str = "twin-3",
    seeds: tuple[int, ...] = (1, 2, 3),
    planner: str = "pomdp",
    policy: Path = MODELS / "twin.policy",
) -> Path:
    """A batch folder: rows with chosen outcomes, each with an episode log the fakes wrote."""
    results = tmp_path / name
    results.mkdir()
    source = write_scenario(
        tmp_path, name=scenario, planner=planner,
        model=str(MODELS / "twin.yaml"), policy=str(policy),
    )  # fmt: skip
    kinds = [("goal", True, 3), ("goal", False, 2), ("truncated", False, 0)]
    rows = [
        {**_row(seed, *kinds[i % 3]), "scenario": scenario, "log": f"x/{scenario}-seed{seed}.jsonl"}
        for i, seed in enumerate(seeds)
    ]
    lines = [{"type": "header", "jobs": len(rows)}, *rows]
    (results / "episodes.jsonl").write_text("".join(dumps(r) + "\n" for r in lines))
    for seed in seeds:  # the logs lie beside episodes.jsonl, not where the rows say
        with (results / f"{scenario}-seed{seed}.jsonl").open("w", encoding="utf-8") as log:
            run_scenario(replace(load_scenario(source), seed=seed), fake_builder, log=log)
    return results


def test_report_writes_the_table_beside_the_paper_and_fig4(
    tmp_path: Path, coarse_twin_policy: Path
) -> None:
    results = _results(tmp_path, policy=coarse_twin_policy)
    written = write_report(results, tmp_path / "report", workers=1, sheets=False)
    names = [p.name for p in written]
    assert names == [
        "table-iii.md", "fig4-twin-3.png", "fig5-twin-3.png",
        "fig6-twin-3-separated-seed1.png", "fig6-twin-3-goal-with-garments-left-seed2.png",
        "fig6-twin-3-truncated-seed3.png", "index.md",
    ]  # fmt: skip
    for picture in written[1:-1]:
        assert picture.read_bytes()[:4] == b"\x89PNG", picture.name
    table = (tmp_path / "report" / "table-iii.md").read_text().splitlines()
    assert table[2].startswith(
        "| twin-3 | 3 | 33 (6–79) | 4.0 (4.0–4.0) | 2.0 (2.0–2.0), 9 % | 2.0 (2.0–2.0) |"
    )
    assert table[2].endswith("| 1.50 | 2 / 1 / 0 / 0 | 1 | 0 / 0 |")
    assert table[3].startswith("| *paper: POMDP, 3 garments, partial occlusion* | | 90 | 12.1 |")
    assert (tmp_path / "report" / "fig4-twin-3.png").read_bytes()[:4] == b"\x89PNG"
    index = (tmp_path / "report" / "index.md").read_text()
    for picture in written[1:-1]:
        assert f"![{picture.stem}]({picture.name})" in index


def test_several_folders_make_one_table_with_a_row_each(
    tmp_path: Path, coarse_twin_policy: Path
) -> None:
    first = _results(tmp_path, "row-a", "twin-3", (1, 2, 3), policy=coarse_twin_policy)
    second = _results(tmp_path, "row-b", "twin-5", (1, 2), planner="mdp")  # no policy: no Fig. 5
    written = write_report([first, second], tmp_path / "report", workers=1, sheets=False)
    assert [p.name for p in written if not p.name.startswith("fig6")] == [
        "table-iii.md", "fig4-twin-3.png", "fig4-twin-5.png", "fig5-twin-3.png", "index.md"
    ]  # fmt: skip
    table = (tmp_path / "report" / "table-iii.md").read_text()
    assert "| twin-3 | 3 | 33 (6–79) |" in table
    assert "| twin-5 | 2 | 50 (9–91) |" in table
    assert "(5 episodes)" in (tmp_path / "report" / "index.md").read_text()


def test_one_episode_in_two_folders_is_refused_with_one_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    first = _results(tmp_path, "row-a", "twin-3", (1, 2, 3))
    second = _results(tmp_path, "row-b", "twin-3", (3, 4))
    assert main(["report", str(first), str(second), "-o", str(tmp_path / "r")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1
    assert "row-b/episodes.jsonl: scenario twin-3 seed 3: expected once" in err[0]
    assert not (tmp_path / "r").exists()


def test_outcome_kinds_tell_a_planner_goal_with_garments_left_apart() -> None:
    assert outcome_kind(_row(1, "goal", True, 3)) == "separated"
    assert outcome_kind(_row(1, "goal", False, 2)) == "goal-with-garments-left"
    assert outcome_kind(_row(1, "aborted", False, 0)) == "aborted"


def test_a_folder_without_episodes_gets_one_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["report", str(tmp_path), "-o", str(tmp_path / "r")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "episodes.jsonl: no such file" in err[0]
    (tmp_path / "episodes.jsonl").write_text(json.dumps({"type": "header"}) + "\n")
    assert main(["report", str(tmp_path), "-o", str(tmp_path / "r")]) == 2
    assert "episodes: expected at least one, found none" in capsys.readouterr().err


def test_a_summary_file_alone_gives_the_table_and_fig4_and_names_what_needs_logs(
    tmp_path: Path,
) -> None:
    rows = [
        {**_row(seed, "goal", True, 3), "action_counts": {"move R->L": 2, "remove L": 3}}
        for seed in (1, 2)
    ]
    summary = tmp_path / "twin-3-seeds1-2.jsonl"  # as committed: no folder, no logs
    summary.write_text("".join(dumps(r) + "\n" for r in [{"type": "header"}, *rows]))
    written = write_report([summary], tmp_path / "report", workers=1)
    assert [p.name for p in written] == ["table-iii.md", "fig4-twin-3.png", "index.md"]
    index = (tmp_path / "report" / "index.md").read_text()
    assert "| twin-3 | 2 | 100 (34–100) |" in index
    assert "- Fig. 5, Fig. 6 and contact sheets of twin-3: no episode log" in index
