"""``clothsep model check|export`` through the real command line."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from behaviors.cli import main
from planning.cassandra import read_pomdp
from planning.clothes import load_clothes_model

PAPER = Path(__file__).resolve().parents[2] / "models" / "paper.yaml"


def test_check_prints_summary(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["model", "check", str(PAPER)]) == 0
    out = capsys.readouterr().out
    assert "valid statistics model" in out
    assert "states        25" in out and "actions       22" in out
    assert "L0-R1 0.25" in out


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
