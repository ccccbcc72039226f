"""The difficulty sweep: its file, each point's scenarios, its summary and figure."""

from __future__ import annotations

import dataclasses
import json
import shutil
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import pytest
import yaml

from behaviors.cli import main
from behaviors.episodes.scenario import PROJECT_ROOT, load_scenario
from behaviors.lab import sweep
from behaviors.lab.estimate import Estimate

BUNDLED = PROJECT_ROOT / "scenarios" / "sweeps" / "fingertip-depth.yaml"


def _copy_sweep(tmp_path: Path, **changes: object) -> Path:
    """The bundled sweep file, with ``changes``, in ``tmp_path`` (its paths made absolute)."""
    data = yaml.safe_load(BUNDLED.read_text(encoding="utf-8"))
    data["scenario"] = str(PROJECT_ROOT / "scenarios" / "laundry-3-total.yaml")
    data["calibration"]["base"] = str(PROJECT_ROOT / "models" / "twin.yaml")
    data.update(changes)
    path = tmp_path / "sweep.yaml"
    path.write_text(yaml.safe_dump(data), encoding="utf-8")
    return path


def test_the_bundled_sweep_reads_and_each_points_scenarios_load(tmp_path: Path) -> None:
    spec = sweep.load_sweep(BUNDLED)
    assert spec.knob == ("shallow_below_m", "remove_below_m") and len(spec.values) >= 5
    assert spec.planners == ("pomdp", "mdp", "greedy", "oracle") and spec.episodes >= 30
    index = 3
    written = sweep.write_point_scenarios(spec, tmp_path, index)
    folder = sweep.point_dir(tmp_path, index)
    # the point's model and policy, as calibrate and solve would leave them
    shutil.copy(PROJECT_ROOT / "models" / "twin.yaml", folder / "model.yaml")
    shutil.copy(PROJECT_ROOT / "models" / "twin.policy", folder / "model.policy")
    base = load_scenario(spec.scenario)
    for planner, path in written.items():
        scenario = load_scenario(path)
        assert scenario.planner == planner and scenario.world == base.world
        assert scenario.name == f"fingertip-depth-{index}-{planner}"
        assert dict(scenario.grasps) == {k: spec.values[index] for k in spec.knob}
        assert scenario.occlusion == base.occlusion and scenario.step_budget == base.step_budget
        assert scenario.model.resolve() == (folder / "model.yaml").resolve()
        assert scenario.policy.resolve() == (folder / "model.policy").resolve()


@pytest.mark.parametrize(
    ("changes", "message"),
    [
        ({"knob": ["finger_length_m"]}, "knob: expected a list of grasp settings"),
        ({"values": [0.01]}, "values: expected a list of at least two numbers"),
        ({"values": [0.0, 0.9]}, "values: 0.9: grasps.shallow_below_m: expected a number in"),
        ({"planners": ["pomdp", "pomdp"]}, "planners: expected distinct planners"),
        ({"planners": ["pomcp"]}, "planners: expected distinct planners"),
        ({"episodes": 0}, "episodes: expected episodes per point and planner (>= 1)"),
        ({"calibration": {"trials": 10, "seed": 1}}, "calibration.base: expected a value"),
        ({"solve_timeout_s": 0}, "solve_timeout_s: expected > 0"),
        ({"scenario": "nowhere.yaml"}, "nowhere.yaml: no such scenario file"),
        (
            {"calibration": {"trials": 10, "seed": 1, "base": "none.yaml"}},
            "calibration.base: expected a statistics file, found no",
        ),
    ],
)
def test_a_bad_sweep_file_gets_one_line_naming_the_field(
    changes: dict[str, object], message: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = _copy_sweep(tmp_path, **changes)
    assert main(["sweep", str(path), "--out", str(tmp_path / "out"), "--summary-only"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and message in err[0], err


def _fake_batch(folder: Path, seeds: range, separated: set[int]) -> None:
    """A FAKE experiment's summary: episode rows as ``experiment`` writes them, no physics."""
    folder.mkdir(parents=True)
    rows = [{"jobs": len(seeds), "type": "header"}] + [
        {"type": "episode", "seed": s, "separated": s in separated, "garments_lost": 0}
        for s in seeds
    ]
    (folder / "episodes.jsonl").write_text("".join(json.dumps(r) + "\n" for r in rows))


def test_the_summary_counts_each_finished_batch_and_report_draws_it(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = _copy_sweep(tmp_path, episodes=4)
    out = tmp_path / "out"
    seeds = range(5001, 5005)
    _fake_batch(sweep.point_dir(out, 0) / "pomdp", seeds, {5001, 5002, 5003})
    _fake_batch(sweep.point_dir(out, 0) / "mdp", seeds, {5001})
    _fake_batch(sweep.point_dir(out, 2) / "pomdp", seeds, set())
    assert main(["sweep", str(path), "--out", str(out), "--summary-only"]) == 0
    header, rows = sweep.read_summary(out / "sweep.jsonl")
    assert header["sweep"] == "fingertip-depth"
    assert header["knob"] == list(sweep.load_sweep(path).knob)
    got = {(r["point"], r["planner"]): (r["separated"], r["episodes"]) for r in rows}
    assert got == {(0, "pomdp"): (3, 4), (0, "mdp"): (1, 4), (2, "pomdp"): (0, 4)}
    first = next(r for r in rows if (r["point"], r["planner"]) == (0, "pomdp"))
    low, high = first["interval_percent"]
    assert low < 75.0 < high and first["seeds"] == [5001, 5004]

    capsys.readouterr()
    assert main(["report", str(out / "sweep.jsonl"), "-o", str(tmp_path / "report")]) == 0
    png = tmp_path / "report" / "fingertip-depth.png"
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    table = (tmp_path / "report" / "fingertip-depth.md").read_text()
    assert "| 0 | 3 of 4 (30–95 %) | 1 of 4 (5–70 %) | not run |" in table
    assert "| 0.006 | not run |" in table and "| 0.012 | 0 of 4 (0–49 %)" in table


def test_report_refuses_a_sweep_summary_mixed_with_experiments(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    summary = tmp_path / "sweep.jsonl"
    sweep.write_summary(summary, {"type": sweep.HEADER_TYPE, "sweep": "s"}, [])
    assert main(["report", str(summary), str(tmp_path), "-o", str(tmp_path / "r")]) == 2
    assert "expected sweep summaries or experiments, not both" in capsys.readouterr().err


def test_a_point_runs_calibrate_solve_and_each_planner_and_solves_only_once(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from behaviors.commands import sweep as command

    ran: list[list[str]] = []

    def fake_command(module: str, argv: list[str]) -> None:  # FAKE: records, runs nothing
        ran.append(argv)
        if argv[0] == "calibrate":
            Path(argv[argv.index("--out") + 1]).write_text("{}")
        if argv[0] == "solve":
            Path(argv[argv.index("-o") + 1]).write_text("{}")

    monkeypatch.setattr(command, "_command", fake_command)
    path = _copy_sweep(tmp_path, episodes=2)
    out = tmp_path / "out"
    for _ in range(2):  # the second run finds the policy and does not solve again
        assert main(["sweep", str(path), "--out", str(out), "--points", "1", "--workers", "1"]) == 0
    words = [argv[0] for argv in ran]
    once = ["calibrate", "calibrate"]  # the kinds the knob leaves alone, then the point's
    assert words == [*once, "solve", *["experiment"] * 4, *once, *["experiment"] * 4]
    shared, calibrate = ran[0], ran[1]
    grasps = calibrate[calibrate.index("--grasps") + 1]
    assert grasps == "remove_below_m=0.006,shallow_below_m=0.006"
    assert calibrate[calibrate.index("--world") + 1] == "laundry" and "--resume" in calibrate
    # the knob (shallow and remove fingertips) shapes the shallow kinds and the remove only
    point_kinds = calibrate[calibrate.index("--kinds") + 1 : calibrate.index("--add")]
    assert len(point_kinds) == 5 and "remove" in point_kinds
    assert all("shallow" in k for k in point_kinds if k != "remove")
    assert calibrate[calibrate.index("--add") + 1] == str(out / sweep.SHARED_LOG)
    kinds_shared = shared[shared.index("--kinds") + 1 : shared.index("--trials")]
    assert len(kinds_shared) == 6 and all("deep" in k for k in kinds_shared)
    assert "--grasps" not in shared and shared[shared.index("--log") + 1].endswith(sweep.SHARED_LOG)
    folder = sweep.point_dir(out, 1)
    experiments = [argv for argv in ran if argv[0] == "experiment"][:4]
    assert [a[1] for a in experiments] == [str(folder / f"{p}.yaml") for p in sweep.PLANNERS]
    assert all(a[a.index("--first-seed") + 1] == "5001" and "--resume" in a for a in experiments)


def test_a_point_whose_calibration_wrote_no_model_stops_with_one_line(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    from behaviors.commands import sweep as command

    monkeypatch.setattr(command, "_command", lambda module, argv: None)  # FAKE: writes nothing
    path = _copy_sweep(tmp_path)
    assert main(["sweep", str(path), "--out", str(tmp_path / "out"), "--points", "0"]) == 2
    assert "sweep: point 0: calibrate wrote no model" in capsys.readouterr().err


def test_bad_points_are_named(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = _copy_sweep(tmp_path)
    assert main(["sweep", str(path), "--out", str(tmp_path), "--points", "7"]) == 2
    assert "sweep: --points: expected point numbers 0..4, found '7'" in capsys.readouterr().err


def test_the_estimate_probes_the_calibration_once_and_takes_episodes_from_recorded_walls(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    from behaviors.lab import estimate

    probed: list[int] = []

    def fake_probe(specs: Sequence[Any], done: int, workers: int, probes: int) -> Estimate:
        # FAKE: times no trial; 12 s per trial
        probed.append(len(specs))
        return estimate.estimate_from(
            "calibration", len(specs), done, [12.0], workers, "fake", "trials"
        )

    monkeypatch.setattr(estimate, "estimate_trials", fake_probe)
    no_oracle = tmp_path / "walls"  # the committed walls but the oracle rows'
    no_oracle.mkdir()
    for walls in estimate.COMMITTED_WALLS.glob("*.jsonl"):
        if "oracle" not in walls.name:
            shutil.copy(walls, no_oracle / walls.name)
    monkeypatch.setattr(estimate, "COMMITTED_WALLS", no_oracle)
    path = _copy_sweep(tmp_path)
    out = tmp_path / "out"
    _fake_batch(sweep.point_dir(out, 1) / "mdp", range(5001, 5031), set())  # point 1's MDP done
    argv = ["sweep", str(path), "--out", str(out), "--estimate", "--json", "--points", "0,1"]
    assert main([*argv, "--workers", "2"]) == 0
    figures = json.loads(capsys.readouterr().out)
    names = [s["scenario"] for s in figures["scenarios"]]
    # the shared kinds once, and the points' plan, the same at every point, once
    assert len(probed) == 2 and probed[0] == 6 * 4 * 10 and probed[1] == 5 * 4 * 10
    assert names == [
        "shared calibration",
        "point 0 calibration",
        "point 0 solve",
        "point 0 pomdp",
        "point 0 mdp",
        "point 0 greedy",
        "point 1 calibration",
        "point 1 solve",
        "point 1 pomdp",
        "point 1 greedy",
    ]
    calibration = figures["scenarios"][6]
    assert calibration["trials_to_run"] == probed[1] and calibration["wall_s"] == probed[1] * 12 / 2
    solve = figures["scenarios"][2]  # its time budget, one process whatever the workers
    assert solve["solves_to_run"] == 1 and solve["wall_s"] == sweep.load_sweep(path).solve_timeout_s
    pomdp = figures["scenarios"][3]
    assert pomdp["episodes_to_run"] == 30 and "laundry-3-total-seeds" in pomdp["source"]
    # no oracle row of the base scenario with recorded wall times: said, not guessed
    assert figures["not_estimated"] == [
        "point 0 oracle (30 episodes)",
        "point 1 oracle (30 episodes)",
    ]


def test_the_estimate_times_the_oracle_from_its_committed_row(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    from behaviors.lab import estimate

    def fake_probe(specs: Sequence[Any], done: int, workers: int, probes: int) -> Estimate:
        # FAKE: times no trial; 12 s per trial
        return estimate.estimate_from(
            "calibration", len(specs), done, [12.0], workers, "fake", "trials"
        )

    monkeypatch.setattr(estimate, "estimate_trials", fake_probe)
    path = _copy_sweep(tmp_path)
    argv = ["sweep", str(path), "--out", str(tmp_path / "out"), "--estimate", "--json"]
    assert main([*argv, "--points", "0", "--workers", "2"]) == 0
    figures = json.loads(capsys.readouterr().out)
    oracle = figures["scenarios"][-1]
    assert oracle["scenario"] == "point 0 oracle" and oracle["episodes_to_run"] == 30
    assert "laundry-3-total-oracle-seeds" in oracle["source"]
    assert figures["not_estimated"] == []


def test_a_knob_of_the_deep_grasps_or_the_cloth_shapes_every_kind(tmp_path: Path) -> None:
    spec = sweep.load_sweep(_copy_sweep(tmp_path))
    changed, unchanged = sweep.kinds_split(spec)
    assert len(changed) == 5 and len(unchanged) == 6
    for knob in (("deep_clearance_m",), ("cloth_friction",), ("shallow_below_m", "pad_reach_m")):
        changed, unchanged = sweep.kinds_split(dataclasses.replace(spec, knob=knob))
        assert len(changed) == 11 and unchanged == ()
    only_remove = dataclasses.replace(spec, knob=("remove_below_m",))
    assert sweep.kinds_split(only_remove)[0] == ("remove",)
