"""``clothsep bench counting``: pile plan, figures and report on hand-made results; one
small physics run for the command's structure and determinism."""

from __future__ import annotations

import dataclasses
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from behaviors.cli import main
from behaviors.episodes.scenario import load_scenario
from behaviors.lab import counting
from behaviors.lab.counting import (
    GARMENT_SCENARIO,
    SIXTH_GARMENT,
    VISIBLE_MIN_AREA_M2,
    PileResult,
    PileSpec,
    garment_pool,
    plan_piles,
    pool_for,
    summarise,
)
from behaviors.lab.counting_report import text, write_png
from perception.params import CountParams
from perception.perceive import perceive
from perception.synthetic import (
    PALETTE,
    TABLE,
    HeightField,
    add_layer,
    add_striped_layer,
    rectangle,
)
from planning.buckets import CountBuckets
from tests.perception.scenes import shoot, table


def test_piles_cycle_through_1_to_6_garments_alternating_occlusion() -> None:
    pool = garment_pool(load_scenario(GARMENT_SCENARIO))
    specs = plan_piles(14, 3, pool, 0.002)
    assert [len(s.garments) for s in specs] == [1, 2, 3, 4, 5, 6] * 2 + [1, 2]
    modes = [s.occlusion[0] for s in specs]
    assert "".join(modes) == "ptptpt" + "pptptp" + "pt"
    smallest = min(pool, key=lambda g: g.width_m * g.length_m)
    for spec in specs:
        assert len(set(spec.garments)) == len(spec.garments)  # drawn without repetition
        assert spec.occlusion == "partial" or smallest in spec.garments
    assert plan_piles(14, 3, pool, 0.002) == specs  # seeded by the seed alone
    assert plan_piles(14, 4, pool, 0.002) != specs
    with pytest.raises(ValueError, match="piles must be >= 1"):
        plan_piles(0, 3, pool, 0.002)


def test_piles_of_up_to_ten_cycle_through_1_to_10_from_ten_distinct_garments() -> None:
    pool, scenario = pool_for(10)
    assert scenario.name == "twin-10-partial" and len({g.colour for g in pool}) == 10
    specs = plan_piles(22, 3, pool, 0.002, largest=10)
    assert [len(s.garments) for s in specs] == [*range(1, 11), *range(1, 11), 1, 2]
    assert "".join(s.occlusion[0] for s in specs) == "ptptptptpt" + "pptptptptp" + "pt"
    assert pool_for(6)[0] == garment_pool(load_scenario(GARMENT_SCENARIO))
    assert plan_piles(14, 3, pool_for(6)[0], 0.002) == plan_piles(14, 3, pool_for(6)[0], 0.002, 6)
    with pytest.raises(ValueError, match="needs 10 garments, has 6"):
        plan_piles(3, 3, pool_for(6)[0], 0.002, largest=10)


def test_the_pool_is_the_scenario_five_and_a_sixth_colour_perception_tells_apart() -> None:
    pool = garment_pool(load_scenario(GARMENT_SCENARIO))
    assert len(pool) == 6 and pool[-1] == SIXTH_GARMENT
    assert len({g.colour for g in pool}) == 6
    field = table()  # the six colours as six separate patches in the right area
    bounds = TABLE.right
    for n, garment in enumerate(pool):
        i, j = divmod(n, 3)
        cx = bounds.x_min + (bounds.x_max - bounds.x_min) / 2 * (i + 0.5)
        cy = bounds.y_min + (bounds.y_max - bounds.y_min) / 3 * (j + 0.5)
        shape = rectangle(field, (cx, cy), (0.12, 0.10), 0.3 * n, 0.01)
        field = add_layer(field, shape, garment.colour)
    seen = perceive(shoot(field, np.random.default_rng(0), noisy=True))
    assert (seen.left.raw_count, seen.right.raw_count) == (0, 6)


def test_visible_means_perception_own_floor() -> None:
    assert VISIBLE_MIN_AREA_M2 == CountParams().min_area_m2 == 0.001


def _pile(index: int, occlusion: str, present: int, visible: int, seen: int) -> PileResult:
    return PileResult(
        index, occlusion, 100 + index, present, 0, present, 0, visible, 0, seen, (0.01,) * present
    )


def _results() -> list[PileResult]:
    return [
        _pile(0, "partial", 1, 1, 1),
        _pile(1, "total", 2, 1, 1),
        _pile(2, "partial", 3, 3, 2),
        _pile(3, "total", 5, 4, 3),
        PileResult(4, "total", 7, 6, *(-1,) * 6, (), "pile: PileFault: ...", True),
        PileResult(5, "partial", 8, 2, 0, 1, 0, 1, 0, 1, (0.01, 0.0), "garments in no area: [1]"),
    ]


def test_figures_per_occlusion_group_against_present_and_visible() -> None:
    figures = summarise(_results(), seed=9)
    assert (figures["piles"], figures["seed"], figures["discarded"]) == (6, 9, 1)
    total, partial, both = (figures["groups"][g] for g in ("total", "partial", "all"))
    assert (partial["piles"], partial["samples"]) == (3, 6)
    assert (total["piles"], total["samples"]) == (2, 4)
    assert (both["piles"], both["samples"]) == (5, 10)
    # total: 2 present seen as 1, 5 present (>3) seen as 3; left areas empty, seen 0
    assert total["seen_x_present"][0] == [2, 0, 0, 0, 0]
    assert total["seen_x_present"][2] == [0, 1, 0, 0, 0]
    assert total["seen_x_present"][4] == [0, 0, 0, 1, 0]
    # against visible garments the total pile of two is right (one hidden, one seen)
    assert total["seen_x_visible"][1] == [0, 1, 0, 0, 0]
    assert total["seen_x_visible"][4] == [0, 0, 0, 1, 0]
    rows = {r["label"]: r for r in both["right_vs_present"]}
    assert (rows["1"]["right"], rows["1"]["total"], rows["1"]["paper_percent"]) == (2, 2, 79.0)
    assert (rows["2"]["right"], rows["2"]["total"]) == (0, 1)
    assert rows[">3"]["paper_percent"] == 58.5
    assert all("paper_percent" not in r for r in both["right_vs_visible"])
    assert json.loads(json.dumps(figures))["groups"] == figures["groups"]  # JSON-ready


def test_figures_with_count_cap_eight_have_ten_buckets_and_no_paper_column(
    tmp_path: Path,
) -> None:
    results = [*_results(), _pile(6, "partial", 9, 8, 7), _pile(7, "partial", 10, 10, 10)]
    figures = summarise(results, seed=9, buckets=CountBuckets(8), largest=10)
    assert (figures["count_cap"], figures["largest"]) == (8, 10)
    assert figures["bucket_labels"][-2:] == ["8", ">8"]
    partial = figures["groups"]["partial"]
    assert len(partial["seen_x_present"]) == 10
    assert partial["seen_x_present"][9][9] == 1  # 10 present, seen 10: both ">8"
    assert partial["seen_x_present"][9][7] == 1  # 9 present (">8"), seen 7
    assert partial["seen_x_visible"][8][7] == 1  # 8 visible, seen 7
    assert all("paper_percent" not in r for r in partial["right_vs_present"])
    report = text(figures)
    assert "piles of 1-10 garments; counts bucketed 0..8, >8 (count cap 8)" in report
    assert "paper" not in report
    assert "  present >8" in report
    write_png(figures, tmp_path / "cap8.png")
    assert (tmp_path / "cap8.png").read_bytes()[:4] == b"\x89PNG"


def test_the_report_prints_each_group_the_threshold_and_the_notes(tmp_path: Path) -> None:
    figures = summarise(_results(), seed=9)
    report = text(figures)
    assert "6 piles (seed 9), 1 discarded" in report
    assert "at least 10 cm²" in report and "VISIBLE_MIN_AREA_M2 = 0.001" in report
    for title in ("partial occlusion: 3 piles", "total occlusion: 2 piles", "all piles: 5 piles"):
        assert title in report
    row = "  present 1             0    2    0    0    0   100 %  [ 34, 100]        79.0 %"
    assert row in report
    assert "pile 4 (6 garments, total): pile: PileFault" in report
    assert "pile 5 (2 garments, partial): garments in no area: [1]" in report
    png = tmp_path / "out" / "counting.png"
    write_png(figures, png)
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["--piles", "0"], "bench counting: --piles: expected >= 1, found 0"),
        (["--workers", "0"], "bench counting: --workers: expected >= 1, found 0"),
        (["--seed", "-1"], "bench counting: --seed: expected >= 0, found -1"),
        (["--repeats", "3"], "bench counting: --repeats: only for bench planning"),
        (["--png", "."], "bench counting: --png: expected a file name, found a folder"),
        (["--largest", "11"], "bench counting: --largest: expected 1..10, found 11"),
        (["--cap", "0"], "bench counting: --cap: expected 1..20, found 0"),
    ],
)
def test_bad_options_are_one_line_naming_the_option(
    argv: list[str], message: str, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["bench", "counting", *argv]) == 2
    out, err = capsys.readouterr()
    assert out == "" and err.startswith(f"clothsep: error: {message}")
    assert len(err.strip().splitlines()) == 1


def test_counting_again_from_frames_that_are_not_there_is_one_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["bench", "counting", "--piles", "2", "--from-frames", str(tmp_path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "pile-0000.json: no such file" in err[0]
    (tmp_path / "pile-0000.json").write_text(json.dumps({"seed": 1}))
    assert main(["bench", "counting", "--piles", "2", "--from-frames", str(tmp_path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "pile-0000.json: seed: expected" in err[0] and "found 1" in err[0]
    assert main(["bench", "counting", "--frames", "a", "--from-frames", "b"]) == 2
    assert "--frames: not with --from-frames" in capsys.readouterr().err


def test_the_report_imports_no_bench_and_the_bench_imports_the_report() -> None:
    """No import circle: the report (and the pile size both need) loads without the bench."""
    code = (
        "import sys; import behaviors.lab.counting_report; "
        "print('behaviors.lab.counting' in sys.modules); import behaviors.lab.counting; "
        "print(sys.modules['behaviors.lab.counting'].counting_report is "
        "sys.modules['behaviors.lab.counting_report'])"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert done.stdout.split() == ["False", "True"]


def test_other_benches_refuse_the_counting_options(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["bench", "twin", "--piles", "3"]) == 2
    assert "bench twin: --piles: only for bench counting" in capsys.readouterr().err


@pytest.mark.slow
@pytest.mark.physics
def test_two_piles_twice_give_the_same_figures_and_their_kept_frames_too(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    base = ["bench", "counting", "--piles", "2", "--seed", "5", "--workers", "1", "--json"]
    runs = []
    for extra in (
        [],
        ["--frames", str(tmp_path / "kept")],
        ["--from-frames", str(tmp_path / "kept")],
    ):
        assert main([*base, *extra]) == 0
        runs.append(json.loads(capsys.readouterr().out))  # nothing but the JSON on stdout
    first, second, again = runs
    assert first == second == again  # the last built no pile: it counted the kept frames
    assert sorted(p.name for p in (tmp_path / "kept").iterdir()) == [
        "pile-0000.json", "pile-0000.npz", "pile-0001.json", "pile-0001.npz"
    ]  # fmt: skip
    assert (first["piles"], first["seed"], first["discarded"]) == (2, 5, 0)
    piles = first["pile_results"]
    assert [(p["garments"], p["occlusion"]) for p in piles] == [(1, "partial"), (2, "total")]
    for pile in piles:  # the piles lie on the right area; a total pile hides one garment
        assert (pile["present_left"], pile["present_right"]) == (0, pile["garments"])
        assert pile["visible_right"] <= pile["present_right"]
        assert len(pile["visible_right_m2"]) == pile["garments"]
    assert piles[1]["visible_right"] == 1
    assert first["groups"]["all"]["samples"] == 4
    # A batch cut short resumes: the kept pile is counted again, the missing one built.
    for path in (tmp_path / "kept").glob("pile-0001.*"):
        path.unlink()
    assert main([*base, "--frames", str(tmp_path / "kept")]) == 0
    captured = capsys.readouterr()
    assert json.loads(captured.out) == first
    assert "1 piles kept in" in captured.err
    assert len(list((tmp_path / "kept").iterdir())) == 4
    assert np.asarray(first["groups"]["all"]["seen_x_present"]).sum() == 4


@pytest.mark.physics
def test_a_handled_pile_is_counted_where_the_robot_carried_it(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    kept = tmp_path / "kept"
    base = ["bench", "counting", "--piles", "1", "--seed", "5", "--workers", "1", "--json"]
    assert main([*base, "--handled", "--frames", str(kept)]) == 0
    figures = json.loads(capsys.readouterr().out)
    assert figures["handled"] is True and figures["discarded"] == 0
    for pile in figures["pile_results"]:
        assert pile["handled"] is True
        assert pile["present_left"] >= 1  # deep grasps carried the pile to the left
        assert pile["present_left"] + pile["present_right"] <= pile["garments"]
    # Counting the kept frames again as fresh piles is refused: they are not.
    assert main([*base, "--from-frames", str(kept)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "handled: expected false" in err[0] and "found true" in err[0]
    assert main([*base, "--handled", "--from-frames", str(kept)]) == 0
    assert json.loads(capsys.readouterr().out) == figures


def _both(index: int, present: int, project: int, histogram: int) -> PileResult:
    pile = _pile(index, "partial", present, present, project)
    return dataclasses.replace(pile, histogram_left=0, histogram_right=histogram)


def test_both_modes_figures_are_kept_apart_and_printed_side_by_side(tmp_path: Path) -> None:
    results = [_both(0, 1, 1, 2), _both(1, 2, 2, 1), _both(2, 3, 3, 1)]
    modes = ("project", "colour-histogram")
    figures = summarise(results, seed=9, modes=modes)
    assert figures["perception"] == list(modes)
    assert figures["groups"] == figures["groups_by_mode"]["project"]  # as before the modes
    project = figures["groups_by_mode"]["project"]["all"]["seen_x_present"]
    histogram = figures["groups_by_mode"]["colour-histogram"]["all"]["seen_x_present"]
    assert [project[n][n] for n in (1, 2, 3)] == [1, 1, 1]  # right every time
    assert (histogram[1][2], histogram[2][1], histogram[3][1]) == (1, 1, 1)
    assert summarise(results, seed=9)["perception"] == ["project"]
    alone = summarise(results, seed=9, modes=("colour-histogram",))
    assert alone["groups"] == figures["groups_by_mode"]["colour-histogram"]
    report = text(figures)
    assert (
        "perception: project | colour-histogram (the paper's count), side by side on the same "
        "frames" in report
    )
    heads = [line for line in report.splitlines() if "project's count:" in line]
    assert len(heads) == 6 and all("colour histogram (the paper's count):" in h for h in heads)
    row = next(line for line in report.splitlines() if line.startswith("  present 1 "))
    left, right = row.split("  |")
    assert left.split()[2:8] == ["0", "1", "0", "0", "0", "100"]
    assert right.split()[2:8] == ["0", "0", "1", "0", "0", "0"]
    assert right.rstrip().endswith("79.0 %") and "%  [" in left  # the paper's once, at the end
    assert "perception:" not in text(summarise(results, seed=9))  # one project mode: as before
    write_png(figures, tmp_path / "both.png")
    assert (tmp_path / "both.png").read_bytes()[:4] == b"\x89PNG"


def test_figures_from_before_the_modes_are_the_project_mode() -> None:
    figures = summarise(_results(), seed=9)
    del figures["perception"], figures["groups_by_mode"]
    assert text(figures) == text(summarise(_results(), seed=9))


def _keep_synthetic(folder: Path, spec: PileSpec, field: HeightField) -> None:
    """Keep a synthetic frame and hand-made truths as ``spec``'s kept pile (no physics)."""
    n = len(spec.garments)
    result = PileResult(spec.index, spec.occlusion, spec.seed, n, 0, n, 0, n, -1, -1, (0.01,) * n)
    counting._keep(dataclasses.replace(spec, frames=str(folder)), shoot(field), result)


def test_both_modes_count_the_same_kept_frames(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # Pile 0 (one garment): a striped one (the project counts it once, the histogram
    # once per colour); pile 1 (two): two greens apart.
    pool, scenario = pool_for(6)
    specs = plan_piles(2, 1, pool, scenario.camera_noise.depth_std_m)
    striped = table()
    shape = rectangle(striped, (0.3, 0.0), (0.16, 0.14), 0.3, 0.01)
    striped = add_striped_layer(striped, shape, PALETTE[2], PALETTE[3], 0.04, 0.3)
    greens = table()
    for x in (0.18, 0.42):
        greens = add_layer(greens, rectangle(greens, (x, 0.0), (0.14, 0.12), 0.2, 0.01), PALETTE[1])
    for spec, field in zip(specs, (striped, greens), strict=True):
        _keep_synthetic(tmp_path, spec, field)
    base = ["bench", "counting", "--piles", "2", "--from-frames", str(tmp_path), "--json"]
    assert main(base) == 0
    figures = json.loads(capsys.readouterr().out)
    assert figures["perception"] == ["project", "colour-histogram"]
    seen = [
        (p["seen_right"], p["histogram_right"], p["seen_left"], p["histogram_left"])
        for p in figures["pile_results"]
    ]
    assert seen == [(1, 2, 0, 0), (2, 1, 0, 0)]
    for mode, expected in (
        ("project", [(1, -1), (2, -1)]),
        ("colour-histogram", [(-1, 2), (-1, 1)]),
    ):
        assert main([*base, "--perception", mode]) == 0
        alone = json.loads(capsys.readouterr().out)
        assert alone["perception"] == [mode]
        assert alone["groups"] == figures["groups_by_mode"][mode]
        pairs = [(p["seen_right"], p["histogram_right"]) for p in alone["pile_results"]]
        assert pairs == expected
    assert main(base[:-1]) == 0  # the text report, side by side
    assert "colour histogram (the paper's count):" in capsys.readouterr().out


def test_the_command_line_offers_the_bench_perception_choices() -> None:
    from behaviors.cli import build_parser

    parser = build_parser("bench")
    for choice in counting.PERCEPTION_CHOICES:
        args = parser.parse_args(["bench", "counting", "--perception", choice])
        assert args.perception == choice
    with pytest.raises(SystemExit):
        parser.parse_args(["bench", "counting", "--perception", "paper"])


def test_a_bad_perception_mode_is_refused() -> None:
    from behaviors.errors import ExecutiveInputError
    from behaviors.lab.counting import run

    with pytest.raises(ExecutiveInputError, match="--perception: expected project, colour-"):
        run(piles=1, perception="paper")


def test_laundry_piles_are_drawn_in_the_world_and_seen_by_its_camera() -> None:
    from behaviors.errors import ExecutiveInputError
    from twin.world import WORLDS

    pool, scenario = pool_for(6)
    specs = plan_piles(7, 3, pool, scenario.camera_noise.depth_std_m, world="laundry")
    assert [s.size for s in specs] == [1, 2, 3, 4, 5, 6, 1]
    assert all(s.garments == () and s.world == "laundry" for s in specs)
    assert plan_piles(7, 3, pool, 0.0, world="laundry") == specs  # the seed alone
    assert any(g.pattern is not None for s in specs for g in s.world_garments)
    config, _ = counting._streams(specs[1])
    assert config.camera == WORLDS["laundry"].camera and config.depth_noise_m == 0.0
    assert config.grasps == WORLDS["laundry"].grasps
    assert config.garments == specs[1].world_garments
    clean = plan_piles(7, 3, pool, scenario.camera_noise.depth_std_m)
    assert all(s.world == "" and s.size == len(s.garments) for s in clean)
    with pytest.raises(ExecutiveInputError, match="bench counting: --world: world: expected"):
        counting.run(piles=1, world="muddy")
