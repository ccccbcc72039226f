"""``clothsep learn``: the report on stdout, and one line, exit 2, nothing written on bad input."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from behaviors.cli import main
from tests.behaviors.lab.learning_logs import episode, zero_base

ROOT = Path(__file__).resolve().parents[3]
MOVE = "move R->L highest shallow/config-3"


def _log(path: Path, action: str = MOVE) -> Path:
    return episode(
        path,
        [
            (MOVE, (0, 3), ["left", "right", "right"]),
            (action, (1, 2), ["left", "left", "right"]),
            ("", (2, 1), ["left", "left", "right"]),
        ],
    )


def test_learn_reports_what_it_added_and_set_apart(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    log = _log(tmp_path / "a.jsonl")
    out = tmp_path / "learned.yaml"
    assert (
        main(["learn", str(log), "--base", str(ROOT / "models" / "twin.yaml"), "-o", str(out)]) == 0
    )
    text = capsys.readouterr().out
    assert "logs read: 1 (1 episode, 0 calibration)" in text
    assert "grasp samples: 1 added, 2 set apart" in text
    assert "first step: no start truth in the log (an older log)  1" in text
    assert f"grasp[{MOVE}]: +1" in text
    assert "observation samples (one per area): 4 added, 2 set apart" in text
    assert f"wrote {out}" in text
    assert main(["model", "check", str(out)]) == 0


def _fails(args: list[str], capsys: pytest.CaptureFixture[str]) -> str:
    assert main(["learn", *args]) == 2
    captured = capsys.readouterr()
    lines = captured.err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("clothsep: error: ")
    assert "Traceback" not in captured.err
    return lines[0]


@pytest.mark.parametrize(
    ("case", "expected"),
    [
        ("missing log", "missing.jsonl: no such log or folder"),
        ("not a log", "notes.txt: format: expected a log"),
        ("torn log", "torn.jsonl: line 5: not a JSON object"),
        ("step without truth", "notruth.jsonl: line 2: truth: missing"),
        ("unknown action", "other.jsonl: line 3: action_name: 'move sideways'"),
        ("missing base", "nobase.yaml: expected a readable text file"),
        ("base not statistics", "notes.txt: top level: expected a mapping"),
        ("base of probabilities", "paper.yaml: grasp[move R->L highest deep/config-1].units"),
        ("empty folder", "empty: expected at least one episode or calibration log"),
    ],
)
def test_bad_input_is_one_line_naming_the_file_and_field(
    case: str, expected: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    good = _log(tmp_path / "good.jsonl")
    notes = tmp_path / "notes.txt"
    notes.write_text("not a log\n")
    base = zero_base(tmp_path / "zero.yaml")
    torn = tmp_path / "torn.jsonl"
    torn.write_text(good.read_text()[:-20])
    notruth = tmp_path / "notruth.jsonl"
    lines = [json.loads(line) for line in good.read_text().splitlines()]
    del lines[1]["truth"]
    notruth.write_text("".join(json.dumps(obj) + "\n" for obj in lines))
    (tmp_path / "empty").mkdir()
    logs, base_arg = {
        "missing log": ([tmp_path / "missing.jsonl"], base),
        "not a log": ([notes], base),
        "torn log": ([torn], base),
        "step without truth": ([notruth], base),
        "unknown action": ([_log(tmp_path / "other.jsonl", "move sideways")], base),
        "missing base": ([good], tmp_path / "nobase.yaml"),
        "base not statistics": ([good], notes),
        "base of probabilities": ([good], ROOT / "models" / "paper.yaml"),
        "empty folder": ([tmp_path / "empty"], base),
    }[case]
    out = tmp_path / "out.yaml"
    line = _fails([*map(str, logs), "--base", str(base_arg), "-o", str(out)], capsys)
    assert expected in line
    assert not out.exists()


def test_a_failed_learn_leaves_an_existing_output_untouched(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "out.yaml"
    out.write_text("earlier\n")
    bad = _log(tmp_path / "bad.jsonl", "move sideways")
    _fails([str(bad), "--base", str(zero_base(tmp_path / "zero.yaml")), "-o", str(out)], capsys)
    assert out.read_text() == "earlier\n"


def test_a_percent_base_learns_with_a_prior_weight_per_row(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    import yaml

    log = _log(tmp_path / "a.jsonl")
    out = tmp_path / "learned.yaml"
    paper = ROOT / "models" / "paper.yaml"
    args = ["learn", str(log), "--base", str(paper), "-o", str(out), "--prior-weight", "20"]
    assert main(args) == 0
    assert f"grasp[{MOVE}]: +1" in capsys.readouterr().out
    learned = yaml.safe_load(out.read_text())
    base = yaml.safe_load(paper.read_text())
    table = learned["grasp"][MOVE]
    assert table["units"] == "counts" and "20 trials per row" in table["notes"]
    prior = [[round(p / 100 * 20) for p in row] for row in base["grasp"][MOVE]["table"]]
    added = [[0] * 5 for _ in range(5)]
    added[2][1] = 1  # the log's second move (its first has no truth before): 1 of 2 taken
    total = [[a + b for a, b in zip(r, s, strict=True)] for r, s in zip(prior, added, strict=True)]
    assert table["table"] == total
    assert main(["model", "check", str(out)]) == 0
    assert main([*args[:-1], "0"]) == 2
    assert "--prior-weight: expected >= 1, found 0" in capsys.readouterr().err
