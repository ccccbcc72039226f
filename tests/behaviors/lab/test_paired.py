"""``clothsep compare``: two batches paired on their seeds (the sign test itself: test_stats.py)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from behaviors.cli import main
from behaviors.lab.paired import compare, render_text


def _row(scenario: str, seed: int, separated: bool, actions: int, total: int = 8) -> dict:
    return {
        "type": "episode", "scenario": scenario, "seed": seed, "separated": separated,
        "actions": actions, "garments_total": total, "outcome": "goal" if separated else "failed",
    }  # fmt: skip


def _write(path: Path, rows: list[dict]) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    header = {"type": "header", "jobs": len(rows)}
    path.write_text("".join(json.dumps(r) + "\n" for r in [header, *rows]), encoding="utf-8")
    return path


def test_compare_pairs_the_shared_seeds_and_counts_who_separated_which_pile() -> None:
    k3 = [(1, True), (2, False), (3, False), (4, True), (5, False)]
    k8 = [(2, True, 14), (3, True, 16), (4, True, 12), (5, False, 10), (6, True, 9)]
    a = [_row("k3", s, sep, 10) for s, sep in k3]
    b = [_row("k8", s, sep, actions) for s, sep, actions in k8]
    c = compare(a, b)
    assert (c.a, c.b, c.seeds) == ("k3", "k8", (2, 3, 4, 5))
    assert (c.both, c.only_a, c.only_b, c.neither) == (1, 0, 2, 1)
    assert (c.a_separated, c.b_separated) == (1, 3)
    assert c.p_value == 0.5
    assert c.actions_difference == 3.0  # (4 + 6 + 2 + 0) / 4
    low, high = c.actions_interval
    assert low < 3.0 < high
    assert (c.only_in_a, c.only_in_b) == ((1,), (6,))
    text = render_text(c)
    assert "paired on the 4 seeds both ran (2-5)" in text
    assert "both 1, only A 0, only B 2, neither 1" in text
    assert "p = 0.5 (two-sided): not a difference at the 5 % level" in text
    assert "left out, only A ran: 1" in text and "left out, only B ran: 6" in text


def test_a_one_sided_split_on_enough_piles_is_called_a_difference() -> None:
    a = [_row("k3", s, s > 7, 10) for s in range(10)]
    b = [_row("k8", s, True, 10) for s in range(10)]
    c = compare(a, b)
    assert (c.only_a, c.only_b) == (0, 8) and c.p_value == 2 / 256
    assert "k8 separates more at the 5 % level" in render_text(c)


@pytest.mark.parametrize(
    ("a", "b", "message"),
    [
        ([_row("k3", 1, True, 3), _row("other", 2, True, 3)], [_row("k8", 1, True, 3)],
         "A: scenario: expected one, found k3, other"),
        ([_row("k3", 1, True, 3)], [_row("k8", 2, True, 3)],
         "A and B: seeds: expected some in common, found none (A ran 1, B ran 2)"),
        ([_row("k3", 1, True, 3, total=3)], [_row("k8", 1, True, 3, total=8)],
         "seed 1: garments_total: expected the same pile on both sides, found 3 and 8"),
        ([{**_row("k3", 1, True, 3), "pile": "aa"}], [{**_row("k8", 1, True, 3), "pile": "bb"}],
         "seed 1: pile: expected the same pile on both sides, found aa and bb"),
        ([_row("k3", 1, True, 3), _row("k3", 1, False, 3)], [_row("k8", 1, True, 3)],
         "A: seed 1: expected once, found twice"),
        ([{**_row("k3", 1, True, 3), "separated": "yes"}], [_row("k8", 1, True, 3)],
         "A: episode 1: separated: expected true or false, found 'yes'"),
        ([_row("k3", 1, True, 3)], [{**_row("k8", 1, True, 3), "actions": None}],
         "B: episode 1: actions: expected an integer, found None"),
    ],
)  # fmt: skip
def test_batches_that_cannot_be_paired_are_refused_naming_the_field(
    a: list[dict], b: list[dict], message: str
) -> None:
    with pytest.raises(ValueError) as caught:
        compare(a, b)
    assert message in str(caught.value)


def test_rows_from_before_the_pile_recipe_pair_by_garment_count() -> None:
    old = [_row("k3", s, True, 10) for s in (1, 2)]
    new = [{**_row("k8", s, s == 1, 12), "pile": f"recipe-{s}"} for s in (1, 2)]
    c = compare(old, new)
    assert (c.both, c.only_a) == (1, 1)
    same = [{**row, "scenario": "k3"} for row in new]
    assert compare(same, new).both == 1


def test_the_command_reads_folders_or_summary_files_and_prints_text_or_json(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    k3 = [_row("k3", s, s % 2 == 0, 10) for s in range(6)]
    a = _write(tmp_path / "k3" / "episodes.jsonl", k3)
    b = _write(tmp_path / "k8.jsonl", [_row("k8", s, True, 12) for s in range(6)])
    assert main(["compare", str(a.parent), str(b)]) == 0
    out = capsys.readouterr().out
    assert "A k3  separated 3 of 6" in out and "B k8  separated 6 of 6" in out
    assert "actions per episode, B minus A: +2.0" in out
    assert main(["compare", str(a), str(b), "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["only_b"] == 3 and data["p_value"] == 0.25 and data["seeds"] == list(range(6))


def test_bad_input_gets_one_line_naming_the_file(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    a = _write(tmp_path / "a.jsonl", [_row("k3", 1, True, 3)])
    b = _write(tmp_path / "b.jsonl", [{**_row("k8", 1, True, 3), "seed": "one"}])
    assert main(["compare", str(a), str(b)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1
    assert f"{b}: episode 1: seed: expected an integer, found 'one'" in err[0]
    assert main(["compare", str(a), str(tmp_path / "missing")]) == 2
    assert "episodes.jsonl: no such file" in capsys.readouterr().err
