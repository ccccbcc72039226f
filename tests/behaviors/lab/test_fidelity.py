"""bench fidelity: the tables' arithmetic, the paper's values, resuming, one real trial."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from behaviors.errors import ExecutiveInputError
from behaviors.lab import fidelity
from behaviors.lab.fidelity_tables import Cell, table_rows


def test_rows_count_rate_interval_and_distance() -> None:
    paper = {2: [20.0, 50.0, 30.0, 0.0, 0.0]}
    samples = [(2, 0)] * 2 + [(2, 1)] * 5 + [(2, 2)] * 3 + [(1, 1)] * 4
    (row,) = table_rows(samples, paper)
    assert row.trials == 10 and [c.count for c in row.cells] == [2, 5, 3, 0, 0]
    assert row.distance == pytest.approx(0.0)
    assert row.matches
    assert row.cells[1].low_percent == pytest.approx(23.7, abs=0.1)  # Wilson 5 of 10
    (skewed,) = table_rows([(2, 2)] * 10, paper)
    assert skewed.distance == pytest.approx(0.7)
    assert not skewed.cells[1].matches  # 0 of 10 (0-27.8 %) against the paper's 50 %
    assert skewed.cells[2].matches is False  # 100 % against 30 %, interval 72-100 %


def test_a_cell_matches_inside_its_interval_or_within_ten_points() -> None:
    assert Cell(3, 10.0, 3.5, 25.6, 20.0).matches  # inside
    assert Cell(30, 85.0, 80.0, 89.0, 76.0).matches  # outside, 9 points away
    assert not Cell(30, 90.0, 86.0, 93.0, 79.0).matches


def test_the_paper_tables_are_the_papers() -> None:
    table_i, table_ii = fidelity.paper_tables()
    assert table_i[3] == pytest.approx([30.0, 30.0, 30.0, 10.0, 0.0])
    assert table_ii[1] == pytest.approx([0.0, 79.0, 9.0, 6.0, 6.0])
    assert table_ii[4] == pytest.approx([0.0, 3.5, 7.5, 30.5, 58.5])


def test_the_plan_has_every_row_and_seeds_that_do_not_depend_on_the_world() -> None:
    specs = fidelity.plan(4, 1, "laundry", {})
    rows = {(s.kind, s.present) for s in specs}
    assert rows == {("action-9", p) for p in (1, 2, 3, 4, 5)} | {("remove", 1), ("remove", 2)} | {
        ("look", p) for p in (3, 4, 5)
    }
    assert {s.occlusion for s in specs if s.kind == "look"} == {"partial"}
    clean = fidelity.plan(4, 1, "clean", {})
    assert [s.seed for s in specs] == [s.seed for s in clean]
    assert {s.occlusion for s in specs if s.present >= 2} == {"partial", "total"}


def test_a_results_file_of_another_batch_is_refused(tmp_path: Path) -> None:
    out = tmp_path / "f.jsonl"
    out.write_text(json.dumps(fidelity.header(5, 1, "clean", {})) + "\n")
    with pytest.raises(ExecutiveInputError, match=r"f.jsonl: header: expected"):
        fidelity.run_trials([], out, fidelity.header(5, 2, "clean", {}), workers=1)


def test_a_results_file_of_the_same_batch_on_a_changed_world_is_refused(tmp_path: Path) -> None:
    out = tmp_path / "f.jsonl"
    before = fidelity.header(5, 1, "laundry", {})
    before["settings"]["grasps"]["shallow_min_pinch_m2"] = 0.0045  # the world of an older commit
    out.write_text(json.dumps(before) + "\n")
    with pytest.raises(ExecutiveInputError, match=r"f.jsonl: header: expected"):
        fidelity.run_trials([], out, fidelity.header(5, 1, "laundry", {}), workers=1)
    same = tmp_path / "g.jsonl"
    same.write_text(json.dumps(fidelity.header(5, 1, "laundry", {})) + "\n")
    assert fidelity.run_trials([], same, fidelity.header(5, 1, "laundry", {}), workers=1) == []


def test_one_real_trial_counts_in_both_modes_and_takes_a_lone_garment(tmp_path: Path) -> None:
    spec = fidelity.plan(1, 3, "laundry", {})[0]
    assert (spec.kind, spec.present) == ("action-9", 1)
    head = fidelity.header(1, 3, "laundry", {})
    out = tmp_path / "trials.jsonl"
    (record,) = fidelity.run_trials([spec], out, head, workers=1)
    assert set(record.seen) == {"colour-histogram", "project"}
    assert record.seen["project"][0] == 0  # nothing on the left before the grasp
    assert record.taken in (0, 1)
    lines = out.read_text().splitlines()
    assert json.loads(lines[0]) == head and json.loads(lines[1])["index"] == 0
    again = fidelity.run_trials([spec], out, head, workers=1)  # resumed: nothing to run
    assert again == [record]


def test_a_discarded_trial_is_replaced_by_a_spare_of_its_row() -> None:
    specs = fidelity.plan(2, 7, "laundry", {})
    planned = len(specs)

    def result(spec: fidelity.FidelitySpec, discarded: bool) -> fidelity.FidelityResult:
        note = "discarded: pile: PileFault" if discarded else ""
        return fidelity.FidelityResult(
            spec.index, spec.kind, spec.present, spec.occlusion, spec.seed, {},
            None if discarded else 1, note, 0.0,
        )  # fmt: skip

    # trial 3 (row 2 of action 9, its second trial) discarded; its first spare too
    runs: list[list[int]] = []

    def run(extra: list[fidelity.FidelitySpec]) -> list[fidelity.FidelityResult]:
        runs.append([s.index for s in extra])
        return [result(s, len(runs) == 1) for s in extra]

    first = [result(s, s.index == 3) for s in specs]
    out = fidelity.with_spares(specs, first, 2, 7, run)
    row = 3 // 2
    spare0 = planned + row * fidelity.SPARES_PER_ROW
    assert runs == [[spare0], [spare0 + 1]]
    replaced = [r for r in out if r.index >= planned]
    assert [(r.kind, r.present, r.occlusion) for r in replaced] == [
        (specs[3].kind, specs[3].present, specs[3].occlusion)
    ] * 2
    # a spare's seed continues the batch's own sequence: the same on every run
    assert replaced[0].seed == fidelity._trial_seed(7, spare0) != specs[3].seed
    assert fidelity._trial_seed(7, 0) == specs[0].seed
    assert sum(r.taken is not None for r in out if r.kind == specs[3].kind and r.present == 2) == 2
