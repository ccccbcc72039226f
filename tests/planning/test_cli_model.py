"""``clothsep model check|export`` through the real command line."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from behaviors.cli import main
from planning.cassandra import read_pomdp, write_pomdp
from planning.clothes import ClothesModel, load_clothes_model

PAPER = Path(__file__).resolve().parents[2] / "models" / "paper.yaml"


def test_check_prints_summary(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["model", "check", str(PAPER)]) == 0
    out = capsys.readouterr().out
    assert "valid statistics model" in out
    assert "states        25" in out and "actions       22" in out
    assert "  start belief  4 of 25 non-zero, P(s)\n    L0-R1 0.25\n    L0-R2 0.25\n" in out
    assert f"  digest        {load_clothes_model(PAPER).pomdp.digest()[:16]}" in out
    assert "  transition    1754 of 22 × 25 × 25 non-zero, P(s' | s, a)\n" in out
    assert "    move R->L highest deep/config-1: L0-R1 -> L1-R0 0.9\n" in out
    assert "    move R->L highest deep/config-1: L0-R1 sees seen-L0-R1 0.79\n" in out
    assert "  reward        528 of 22 × 25 non-zero, R(s, a)\n" in out


def _sections(out: str) -> dict[str, list[str]]:
    """Each table's (and the start belief's) entry lines in ``model check`` text."""
    sections: dict[str, list[str]] = {}
    name = ""
    for line in out.splitlines():
        if line.startswith("    "):
            sections[name].append(line.strip())
        else:
            name = line[2:16].strip()
            sections[name] = []
    return sections


def test_check_shows_a_few_entries_of_each_table_and_all_of_them_with_all(
    k8: ClothesModel, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """A 100-state model: five entries of each and how many more; ``--all``: every one."""
    path = tmp_path / "k8.pomdp"
    write_pomdp(k8.pomdp, path)
    assert main(["model", "check", str(path)]) == 0
    short = capsys.readouterr().out
    sections = _sections(short)
    tables = ("start belief", "transition", "observation", "reward")
    model = k8.pomdp
    arrays = (model.initial_belief, model.transition, model.observation, model.reward)
    nonzero = {name: int(np.count_nonzero(a)) for name, a in zip(tables, arrays, strict=True)}
    assert nonzero["start belief"] == 9  # all on the right, 1..>8 garments
    for name in tables:
        assert sections[name][:-1] == sections[name][:5] and len(sections[name]) == 6
        assert sections[name][-1] == f"… {nonzero[name] - 5} more"
    assert sections["start belief"][0] == "L0-R1 0.1111"
    assert "--all prints every entry" in short and len(short.splitlines()) < 40
    assert main(["model", "check", str(path), "--all"]) == 0
    full = capsys.readouterr().out
    sections = _sections(full)
    assert {name: len(sections[name]) for name in tables} == nonzero
    assert "more" not in full and "--all" not in full
    assert full.count("L0-R1 0.1111") == 1


def test_a_model_with_few_entries_is_shown_whole(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = tmp_path / "two.pomdp"
    path.write_text(
        "discount: 0.9\nvalues: reward\nstates: a b\nactions: stay\nobservations: o\n"
        "start: 1.0 0.0\nT: stay : a : a 1.0\nT: stay : b : b 1.0\n"
        "O: stay : * : o 1.0\nR: stay : b : * : * 2.0\n"
    )
    assert main(["model", "check", str(path)]) == 0
    out = capsys.readouterr().out
    assert _sections(out)["start belief"] == ["a 1"]
    assert _sections(out)["transition"] == ["stay: a -> a 1", "stay: b -> b 1"]
    assert _sections(out)["observation"] == ["stay: a sees o 1", "stay: b sees o 1"]
    assert _sections(out)["reward"] == ["stay: b 2"]
    assert "more" not in out and "--all" not in out


def test_check_json(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["model", "check", str(PAPER), "--json"]) == 0
    info = json.loads(capsys.readouterr().out)
    assert (info["states"], info["actions"], info["observations"]) == (25, 22, 25)
    assert info["discount"] == 0.95
    assert info["start_belief"] == {"L0-R1": 0.25, "L0-R2": 0.25, "L0-R3": 0.25, "L0-Rgt3": 0.25}
    assert info["terminal_states"] == ["L0-R0"]
    assert info["action_names"][9] == "move R->L wrinkle shallow/config-3"


def test_export_writes_pomdp_that_checks(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "paper.pomdp"
    assert main(["model", "export", str(PAPER), "-o", str(out)]) == 0
    assert read_pomdp(out).digest() == load_clothes_model(PAPER).pomdp.digest()
    assert main(["model", "check", str(out), "--json"]) == 0
    capsys.readouterr()


@pytest.mark.parametrize(
    ("name", "content", "fragment"),
    [
        ("bad.yaml", "format: clothsep-statistics/1\nactions: paper\n", "bad.yaml: grasp"),
        ("bad.pomdp", "discount: 0.95\nstates: 2\nactions: 1\nobservations: 1\nT: 0 x\n", "line 5"),
    ],
)
def test_bad_file_is_one_line_exit_2(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], name: str, content: str, fragment: str
) -> None:
    path = tmp_path / name
    path.write_text(content)
    out = tmp_path / "out.pomdp"
    assert main(["model", "export", str(path), "-o", str(out)]) == 2
    assert not out.exists()
    assert main(["model", "check", str(path)]) == 2
    err = capsys.readouterr().err
    lines = err.strip().splitlines()
    assert len(lines) == 2 and all(line.startswith("clothsep: error: ") for line in lines)
    assert fragment in lines[0] and "Traceback" not in err


def test_export_to_unwritable_place_is_one_line_exit_2(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "no-such-dir" / "paper.pomdp"
    assert main(["model", "export", str(PAPER), "-o", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.startswith("clothsep: error: ") and "no-such-dir" in err
    assert len(err.strip().splitlines()) == 1


def test_bench_reports_its_figures(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["bench", "planning", "--repeats", "1", "--json"]) == 0
    figures = json.loads(capsys.readouterr().out)
    assert figures["build_paper_model_ms_median"] > 0
    assert figures["belief_update_us_median"] > 0
    assert "import_hallway_ms_median" in figures


def test_check_states_the_count_cap(k8_file: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["model", "check", str(k8_file)]) == 0
    out = capsys.readouterr().out
    assert "states        100" in out and "count cap     8 (buckets 0, 1, 2" in out
    assert main(["model", "check", str(k8_file), "--json"]) == 0
    info = json.loads(capsys.readouterr().out)
    assert info["count_cap"] == 8 and info["more_than_cap"] == {"9": 0.5, "10": 0.5}
    assert main(["model", "check", str(PAPER), "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["count_cap"] == 3


@pytest.mark.parametrize(
    ("edit", "fragment"),
    [
        (("count_cap: 8", "count_cap: 2.5"), "count_cap: expected an integer from 1 to 20"),
        (("count_cap: 8", "count_cap: 9"), "expected 11 rows (garments present 0..9, >9"),
    ],
)
def test_bad_count_cap_is_one_line_exit_2(
    k8_file: Path,
    tmp_path: Path,
    capsys: pytest.CaptureFixture[str],
    edit: tuple[str, str],
    fragment: str,
) -> None:
    path = tmp_path / "bad.yaml"
    path.write_text(k8_file.read_text().replace(*edit))
    assert main(["model", "check", str(path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith(f"clothsep: error: {path}: ") and fragment in err[0]


def test_synthetic_writes_a_file_that_loads_as_the_rules_make_it(
    tmp_path: Path, k8_file: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "base-k8.yaml"
    assert main(["model", "synthetic", "--count-cap", "8", "-o", str(out)]) == 0
    assert "count cap 8, 100 states, 22 grasp tables" in capsys.readouterr().out
    written = load_clothes_model(out)
    assert written.buckets.cap == 8
    assert written.pomdp.digest() == load_clothes_model(k8_file).pomdp.digest()


def test_synthetic_refuses_a_cap_out_of_range(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "base.yaml"
    assert main(["model", "synthetic", "--count-cap", "0", "-o", str(out)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--count-cap: expected 1 to 20, got 0" in err[0]
    assert not out.exists()
