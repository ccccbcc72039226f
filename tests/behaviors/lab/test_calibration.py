"""Calibration: the trial plan, the count tables, the statistics file, one real trial."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from behaviors.cli import main
from behaviors.episodes.scenario import Garment
from behaviors.lab.batch import run_batch
from behaviors.lab.calibration import (
    REMOVE_KIND,
    TrialResult,
    grasp_kinds,
    plan_trials,
    run_trial,
    trial_pile,
)
from behaviors.lab.calibration_tables import count, statistics_document, write_statistics
from planning.clothes import load_clothes_model
from planning.clothes_actions import PAPER_ACTIONS

POOL = tuple(
    Garment(0.3, 0.26, colour)
    for colour in ((200, 40, 40), (40, 170, 60), (40, 70, 200), (220, 200, 40), (170, 50, 170))
)
PAPER_YAML = Path(__file__).resolve().parents[3] / "models" / "paper.yaml"


def test_the_paper_actions_have_ten_move_grasps_and_the_remove_grasp() -> None:
    kinds = grasp_kinds(PAPER_ACTIONS)
    assert len(kinds) == 11 and kinds[-1].name == REMOVE_KIND and kinds[-1].remove
    assert "wrinkle shallow/config-3" in [k.name for k in kinds]


def test_trial_plan_covers_every_cell_and_is_seeded() -> None:
    kinds = grasp_kinds(PAPER_ACTIONS)[:2]
    specs = plan_trials(kinds, 4, POOL, seed=5, depth_noise_m=0.002)
    assert len(specs) == 2 * 4 * 4 and [s.index for s in specs] == list(range(32))
    first = specs[:16]
    assert [s.present for s in first] == [1] * 4 + [2] * 4 + [3] * 4 + [4, 5, 4, 5]
    assert {s.occlusion for s in first[4:8]} == {"partial", "total"}
    assert all(s.occlusion == "partial" for s in first[:4])
    assert [s.handled for s in first[4:8]] == [False, True, False, True]
    assert {(s.handled, s.occlusion) for s in first[4:8]} == {
        (False, "partial"),
        (True, "partial"),
        (False, "total"),
        (True, "total"),
    }
    assert not any(s.handled for s in plan_trials(kinds, 4, POOL, 5, 0.002, handled=False))
    assert all(len(s.garments) == s.present for s in specs)
    assert len({s.seed for s in specs}) == len(specs)
    assert plan_trials(kinds, 4, POOL, seed=5, depth_noise_m=0.002) == specs
    assert plan_trials(kinds, 4, POOL, seed=6, depth_noise_m=0.002) != specs
    with pytest.raises(ValueError, match="at least 4 garments"):
        plan_trials(kinds, 1, POOL[:3], seed=5, depth_noise_m=0.0)


def test_a_plan_of_some_rows_holds_the_same_trials_as_the_whole_plan() -> None:
    kinds = grasp_kinds(PAPER_ACTIONS)[:2]
    whole = plan_trials(kinds, 4, POOL, seed=5, depth_noise_m=0.002)
    part = plan_trials(kinds, 4, POOL, seed=5, depth_noise_m=0.002, rows=[2, 4])
    assert [s.index for s in part] == list(range(16))
    assert [s.present for s in part[:8]] == [2] * 4 + [4, 5, 4, 5]
    same = [s for s in whole if s.present in (2, 4, 5)]
    strip = [(s.kind, s.present, s.seed, s.garments, s.occlusion, s.handled) for s in same]
    assert [(s.kind, s.present, s.seed, s.garments, s.occlusion, s.handled) for s in part] == strip
    with pytest.raises(ValueError, match=r"rows are present buckets 1\.\.4"):
        plan_trials(kinds, 1, POOL, seed=5, depth_noise_m=0.0, rows=[5])


def test_rows_are_read_as_the_base_count_caps_buckets() -> None:
    from behaviors.commands.calibrate import parse_rows
    from behaviors.errors import ExecutiveInputError

    assert parse_rows(["8", "6", "gt8", ">8", "7"], 8) == [6, 7, 8, 9]
    for bad in ("0", "9", "gt3", "six"):
        with pytest.raises(ExecutiveInputError, match=r"--rows: expected present rows 1\.\.8"):
            parse_rows([bad], 8)


def test_rows_no_trial_measured_are_named() -> None:
    from behaviors.commands.calibrate import _missing_rows

    name = grasp_kinds(PAPER_ACTIONS)[0].name
    results = [_result(i, name, present, 1, 1) for i, present in enumerate((1, 2, 3))]
    assert _missing_rows(count(results, [name]), 3) == [f"{name} >3"]
    results.append(_result(3, name, 5, 1, 1))
    assert _missing_rows(count(results, [name]), 3) == []


def _result(i: int, kind: str, present: int, taken: int | None, seen: int) -> TrialResult:
    return TrialResult(i, kind, present, "partial", i, 0, seen, taken, "")


def test_counts_become_a_statistics_file_the_planning_package_accepts(tmp_path: Path) -> None:
    kinds = [k.name for k in grasp_kinds(PAPER_ACTIONS)]
    results = [
        _result(0, REMOVE_KIND, 1, 1, 1),
        _result(1, REMOVE_KIND, 1, 1, 1),
        _result(2, REMOVE_KIND, 3, 1, 2),
        _result(3, REMOVE_KIND, 5, 2, 3),
        _result(4, kinds[0], 2, None, -1),  # discarded: not counted anywhere
    ]
    handled = TrialResult(
        5, kinds[1], 2, "total", 5, 2, 1, 1, "", area="left", present_other=1, handled=True
    )
    assert handled.observation_samples() == ((2, 2), (1, 1))
    assert count([handled], kinds).observe[2].tolist() == [0, 0, 1, 0, 0]
    assert count([handled], kinds).observe[1].tolist() == [0, 1, 0, 0, 0]
    tables = count(results, kinds)
    assert tables.used == 4 and tables.discarded == 1
    assert tables.grasp[REMOVE_KIND][1].tolist() == [0, 2, 0, 0, 0]
    assert tables.grasp[REMOVE_KIND][4].tolist() == [0, 0, 1, 0, 0]  # 5 present -> >3 row
    assert tables.observe[0].tolist() == [4, 0, 0, 0, 0]  # the empty left area, every trial
    assert tables.observe[3].tolist() == [0, 0, 1, 0, 0]
    assert int(tables.grasp[kinds[0]].sum()) == 0
    base = yaml.safe_load(PAPER_YAML.read_text())
    doc = statistics_document(tables, PAPER_ACTIONS, base, name="t", provenance="test")
    out = tmp_path / "twin.yaml"
    write_statistics(out, doc, "a test\nsecond line")
    text = out.read_text()
    assert text.startswith("# a test\n# second line\n")
    model = load_clothes_model(out)
    remove_right = [a.name for a in model.actions].index("remove R")
    # smoothed counts (alpha 1 over the possible cells k <= n): row 1 = (2+1)/(2+2)
    assert model.grasp[remove_right][1, 1] == pytest.approx(3 / 4)
    assert model.grasp[remove_right][0, 0] == pytest.approx(1.0)
    assert model.grasp[remove_right][4, 2] == pytest.approx(2 / 6)
    assert np.allclose(model.grasp[0].sum(axis=1), 1.0)


def test_an_occlusion_matched_observation_table_counts_only_that_modes_piles() -> None:
    kinds = [k.name for k in grasp_kinds(PAPER_ACTIONS)]
    lone = TrialResult(0, REMOVE_KIND, 1, "partial", 0, 0, 1, 1, "")
    overlapping = TrialResult(1, REMOVE_KIND, 2, "partial", 1, 0, 2, 2, "")
    hidden = TrialResult(2, REMOVE_KIND, 2, "total", 2, 0, 1, 1, "")
    trials = [lone, overlapping, hidden]
    every = count(trials, kinds)
    assert every.observe[2].tolist() == [0, 1, 1, 0, 0]
    partial = count(trials, kinds, occlusion="partial")
    assert partial.observe[2].tolist() == [0, 0, 1, 0, 0]
    total = count(trials, kinds, occlusion="total")
    assert total.observe[2].tolist() == [0, 1, 0, 0, 0]
    # a lone garment cannot be hidden: its samples count in either mode's table
    assert partial.observe[1].tolist() == total.observe[1].tolist() == [0, 1, 0, 0, 0]
    assert total.observe[0].tolist() == [2, 0, 0, 0, 0]  # the empty other areas it kept
    # the grasp tables count every trial whatever the filter
    assert total.grasp[REMOVE_KIND].tolist() == every.grasp[REMOVE_KIND].tolist()
    assert total.used == every.used == 3


def test_grasp_tables_of_one_kind_of_pile_count_only_its_trials() -> None:
    kinds = [k.name for k in grasp_kinds(PAPER_ACTIONS)]
    fresh = TrialResult(0, REMOVE_KIND, 2, "partial", 0, 0, 2, 2, "")
    handled = TrialResult(1, REMOVE_KIND, 2, "partial", 1, 2, 0, 1, "", area="left", handled=True)
    every = count([fresh, handled], kinds)
    assert every.grasp[REMOVE_KIND][2].tolist() == [0, 1, 1, 0, 0]
    made = count([fresh, handled], kinds, piles="handled")
    assert made.grasp[REMOVE_KIND][2].tolist() == [0, 1, 0, 0, 0] and made.used == 1
    first = count([fresh, handled], kinds, piles="fresh")
    assert first.grasp[REMOVE_KIND][2].tolist() == [0, 0, 1, 0, 0] and first.used == 1
    # the observation table counts both kinds of pile whatever the filter
    assert made.observe.tolist() == first.observe.tolist() == every.observe.tolist()


def test_a_world_plan_leaves_the_piles_to_the_world_and_alternates_the_more_than_k_rows() -> None:
    kinds = grasp_kinds(PAPER_ACTIONS)[:1]
    specs = plan_trials(kinds, 4, (), seed=5, depth_noise_m=0.002, world="laundry")
    assert all(s.world == "laundry" and s.garments == () for s in specs)
    assert [s.present for s in specs] == [1] * 4 + [2] * 4 + [3] * 4 + [4, 5, 4, 5]
    assert {s.occlusion for s in specs[4:8]} == {"partial", "total"}
    # the trials' seeds are those of the clean plan of the same seed: the world only
    # draws the garments differently
    clean = plan_trials(kinds, 4, POOL, seed=5, depth_noise_m=0.002)
    assert [s.seed for s in specs] == [s.seed for s in clean]


def test_a_world_plan_with_grasp_overrides_keeps_its_piles_and_changes_only_the_grasps() -> None:
    kinds = grasp_kinds(PAPER_ACTIONS)[:1]
    plain = plan_trials(kinds, 2, (), seed=5, depth_noise_m=0.002, world="laundry")
    deeper = plan_trials(
        kinds, 2, (), seed=5, depth_noise_m=0.002, world="laundry", grasps={"remove_below_m": 0.02}
    )
    assert [s.seed for s in deeper] == [s.seed for s in plain]
    assert {s.grasps for s in deeper} == {(("remove_below_m", 0.02),)}
    spec = deeper[3]
    config, _ = trial_pile(spec, "test")
    before, _ = trial_pile(plain[3], "test")
    assert config.grasps.remove_below_m == 0.02 and before.grasps.remove_below_m != 0.02
    assert config.grasps.shallow_below_m == before.grasps.shallow_below_m
    assert config.garments == before.garments
    # the clean twin takes no overrides: a plan without a world carries none
    clean = plan_trials(kinds, 1, POOL, 5, 0.002, grasps={"remove_below_m": 0.02})
    assert {s.grasps for s in clean} == {()}


def test_a_world_trials_counts_by_each_perception_mode_give_their_own_observation_table() -> None:
    kinds = [k.name for k in grasp_kinds(PAPER_ACTIONS)]
    trial = TrialResult(
        0, REMOVE_KIND, 2, "partial", 1, 0, 2, 1, "", seen_modes={"colour-histogram": [1, 3]}
    )
    assert trial.observation_samples() == ((2, 2), (0, 0))
    assert trial.observation_samples("colour-histogram") == ((2, 3), (0, 1))
    assert count([trial], kinds).observe[2].tolist() == [0, 0, 1, 0, 0]
    histogram = count([trial], kinds, mode="colour-histogram")
    assert histogram.observe[2].tolist() == [0, 0, 0, 1, 0]
    assert histogram.observe[0].tolist() == [0, 1, 0, 0, 0]
    assert (
        histogram.grasp[REMOVE_KIND].tolist() == count([trial], kinds).grasp[REMOVE_KIND].tolist()
    )
    with pytest.raises(KeyError):
        count([_result(1, REMOVE_KIND, 1, 1, 1)], kinds, mode="colour-histogram")


def test_one_real_trial_in_a_fresh_process() -> None:
    kinds = {k.name: k for k in grasp_kinds(PAPER_ACTIONS)}
    spec = plan_trials([kinds[REMOVE_KIND]], 1, POOL, seed=3, depth_noise_m=0.002)[0]
    assert spec.present == 1
    (result,) = run_batch(run_trial, [spec], workers=1)
    assert result.kind == REMOVE_KIND and result.present == 1
    assert result.taken in (0, 1), result
    assert result.seen_left == 0 and result.seen_right == 1, result


def test_one_real_trial_of_the_hard_world_counts_its_frame_in_both_modes(tmp_path: Path) -> None:
    from dataclasses import replace

    from behaviors.lab.calibration import frame_file, recount
    from perception.errors import PerceptionInputError
    from perception.frame import load_frame
    from perception.perceive import perceive

    kinds = {k.name: k for k in grasp_kinds(PAPER_ACTIONS)}
    spec = plan_trials([kinds[REMOVE_KIND]], 1, (), seed=3, depth_noise_m=0.002, world="laundry")[0]
    (result,) = run_batch(run_trial, [replace(spec, frames=str(tmp_path))], workers=1)
    assert result.taken in (0, 1), result
    assert set(result.seen_modes) == {"project", "colour-histogram"}, result
    assert result.seen_modes["project"] == [result.seen_left, result.seen_right] == [0, 1]
    # the kept frame is the one counted: counted again, it gives the trial's counts
    kept = perceive(load_frame(frame_file(tmp_path, spec.index)))
    assert [kept.left.raw_count, kept.right.raw_count] == result.seen_modes["project"]
    assert recount(result, tmp_path) == result
    # a trial whose frame was not kept keeps its grasp outcome and gives no observation
    unseen = recount(result, tmp_path / "elsewhere")
    assert unseen.taken == result.taken and unseen.seen_left == unseen.seen_right == -1
    assert count([unseen], [REMOVE_KIND]).observe.sum() == 0
    assert count([unseen], [REMOVE_KIND]).grasp[REMOVE_KIND].sum() == 1
    frame_file(tmp_path, spec.index).write_text("not a frame")
    with pytest.raises(PerceptionInputError):
        recount(result, tmp_path)


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["--trials", "0"], "calibrate: --trials: expected >= 1, found 0"),
        (["--kinds", "sideways"], "calibrate: --kinds: expected some of"),
        (["--rows", "4"], "calibrate: --rows: expected present rows 1..3 or gt3"),
        (["--histogram-out", "h.yaml"], "calibrate: --histogram-out: expected --world as well"),
        (["--world", "laundry", "--recount"], "calibrate: --recount: expected --world, --frames"),
        (["--recounted-log", "r.jsonl"], "calibrate: --recounted-log: expected --recount as well"),
        (["--probes", "2"], "calibrate: --probes, --json: expected --estimate as well"),
        (["--grasps", "remove_below_m=0.02"], "calibrate: --grasps: expected --world as well"),
        (
            ["--world", "laundry", "--grasps", "reach=0.02"],
            "calibrate: --grasps: grasps.reach: expected one of",
        ),
        (["--estimate", "--cluster", "auto"], "calibrate: --estimate: expected trials on the"),
        (["--estimate", "--probes", "0"], "calibrate: --probes: expected >= 1, found 0"),
    ],
)
def test_bad_calibrate_arguments_get_one_line(
    argv: list[str], message: str, capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    assert main(["calibrate", "--log", str(tmp_path / "c.jsonl"), *argv]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("clothsep: error: ") and message in err[0]


def test_an_earlier_trial_log_reads_back_and_a_bad_one_gets_one_line(tmp_path: Path) -> None:
    import json

    from behaviors.commands.calibrate import LOG_FORMAT, read_trial_log
    from behaviors.errors import ExecutiveInputError

    trial = TrialResult(3, REMOVE_KIND, 2, "total", 9, 2, 0, 1, "", "left", 0, True)
    log = tmp_path / "calibration-seed9.jsonl"
    log.write_text(
        json.dumps({"type": "header", "format": LOG_FORMAT})
        + "\n"
        + json.dumps({"type": "trial", **trial.to_dict()})
        + "\n"
        + json.dumps({"type": "summary", "used": 1, "discarded": 0})
        + "\n"
    )
    assert read_trial_log(log) == [trial]
    bad = tmp_path / "bad.jsonl"
    bad.write_text(json.dumps({"type": "header", "format": "other"}) + "\n")
    with pytest.raises(ExecutiveInputError, match=r"bad\.jsonl: format: expected"):
        read_trial_log(bad)


def test_a_recounted_trial_log_reads_back_with_its_unseen_trials(tmp_path: Path) -> None:
    import json

    from behaviors.commands.calibrate import LOG_FORMAT, _write_trial_log, read_trial_log

    seen = TrialResult(0, REMOVE_KIND, 2, "partial", 5, 1, 1, 1, "", "left", 0, False)
    unseen = TrialResult(1, REMOVE_KIND, 1, "total", 5, -1, -1, 1, "", "left", 0, False)
    failed = TrialResult(2, REMOVE_KIND, 1, "total", 5, 0, 0, None, "grasp missed")
    log = tmp_path / "recounted.jsonl"
    _write_trial_log(log, {"type": "header", "format": LOG_FORMAT}, [seen, unseen, failed])
    assert read_trial_log(log) == [seen, unseen, failed]
    summary = json.loads(log.read_text().splitlines()[-1])
    assert summary == {"type": "summary", "used": 2, "discarded": 1}
    tables = count(read_trial_log(log), [REMOVE_KIND])
    assert tables.grasp[REMOVE_KIND].sum() == 2 and tables.observe.sum() == 2


def test_a_resumed_calibration_keeps_whole_trials_and_refuses_another_ones_log(
    tmp_path: Path,
) -> None:
    import json

    from behaviors.commands.calibrate import LOG_FORMAT, _resumable
    from behaviors.errors import ExecutiveInputError

    header = {"type": "header", "format": LOG_FORMAT, "seed": 4, "trials_per_cell": 2}
    trials = [
        TrialResult(i, REMOVE_KIND, 1, "partial", 4, 1, 1, 1, "", "left", 0, False)
        for i in range(3)
    ]
    log = tmp_path / "calibration-seed4.jsonl"
    lines = [json.dumps(header)] + [json.dumps({"type": "trial", **t.to_dict()}) for t in trials]
    log.write_text("\n".join(lines) + '\n{"type": "tri')  # killed while writing trial 3
    assert _resumable(log, header) == trials
    assert log.read_text().endswith("\n") and log.read_text().count("\n") == 4  # torn line gone
    with pytest.raises(ExecutiveInputError, match="header: expected this calibration's"):
        _resumable(log, {**header, "seed": 5})


def _made_up_log(path: Path, kinds: list[str], rows: tuple[int, ...]) -> Path:
    """A FAKE trial log (made up, no physics): one trial per kind and present row, each
    taking one garment and seeing every garment present."""
    import json

    from behaviors.commands.calibrate import LOG_FORMAT

    lines = [json.dumps({"type": "header", "format": LOG_FORMAT})]
    for kind in kinds:
        for present in rows:
            trial = TrialResult(len(lines) - 1, kind, present, "partial", 1, 0, present, 1, "")
            lines.append(json.dumps({"type": "trial", **trial.to_dict()}))
    path.write_text("\n".join(lines) + "\n")
    return path


@pytest.mark.physics
def test_some_kinds_measured_and_the_rest_added_write_a_model(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    others = [k.name for k in grasp_kinds(PAPER_ACTIONS) if k.name != REMOVE_KIND]
    added = _made_up_log(tmp_path / "others.jsonl", others, (1, 2, 3, 4))
    out, log = tmp_path / "model.yaml", tmp_path / "calibration.jsonl"
    argv = ["calibrate", "--trials", "1", "--kinds", REMOVE_KIND, "--workers", "1"]
    argv += ["--base", str(PAPER_YAML), "--log", str(log), "--out", str(out), "--quiet"]
    # the remove's rows 2..>3 are in no log: no model
    assert main([*argv, "--rows", "1", "--add", str(added)]) == 0
    assert "no statistics file written" in capsys.readouterr().out and not out.exists()
    assert main([*argv, "--rows", "1", "--resume"]) == 0  # the ten other kinds in no log
    assert "it needs every kind; --add the logs of highest deep/config-1" in (
        capsys.readouterr().out
    )
    removes = _made_up_log(tmp_path / "removes.jsonl", [REMOVE_KIND], (2, 3, 4))
    assert main([*argv, "--rows", "1", "--resume", "--add", str(added), str(removes)]) == 0
    assert "trials used" in capsys.readouterr().out
    model = load_clothes_model(out)  # every kind: the one measured here and the added ten
    assert model.actions == load_clothes_model(PAPER_YAML).actions
    # the same trials, the observation table from one occlusion mode's piles: a model too
    matched = [*argv, "--rows", "1", "--resume", "--add", str(added), str(removes)]
    assert main([*matched, "--observe-occlusion", "total", "--grasp-piles", "fresh"]) == 0
    written = yaml.safe_load(out.read_text())
    assert written["provenance"].endswith(
        "the observation table from total-occlusion piles only, the grasp tables from "
        "fresh piles only; actions and settings from paper.yaml."
    )
    assert written["name"] == "twin-seed1-total-fresh"
    assert "# - the observation table counts only the total-occlusion piles and\n" in (
        out.read_text()
    )
    assert load_clothes_model(out).actions == model.actions
    # a log of no kind of the base's gets one line, not a traceback
    foreign = _made_up_log(tmp_path / "foreign.jsonl", ["sideways"], (1,))
    assert main([*argv, "--rows", "1", "--resume", "--add", str(foreign)]) == 2
    assert "calibrate: --add: expected trials of paper.yaml's grasp kinds" in (
        capsys.readouterr().err
    )
