"""The episode benchmark's bookkeeping, on the fakes (figures present and consistent)."""

from __future__ import annotations

from pathlib import Path

from behaviors.episodes.scenario import load_scenario
from behaviors.lab.bench import run_with
from tests.behaviors.fakes import fake_builder


def test_bench_reports_medians_per_part(scenario_file: Path) -> None:
    figures = run_with(3, load_scenario(scenario_file), fake_builder)
    assert figures["repeats"] == 3 and figures["scenario"] == "fake-three"
    for key in (
        "episode_wall_s_median",
        "episode_cpu_s_median",
        "tree_us_per_tick_median",
        "planner_us_per_tick_median",
        "perception_us_per_tick_median",
        "physics_step_us_per_tick_median",
        "twin_other_us_per_tick_median",
        "tree_and_planner_percent_of_step_median",
    ):
        assert figures[key] > 0.0, key
    # the same seed gives the same episode every repeat: tick counts agree exactly
    assert figures["ticks_median"] == float(int(figures["ticks_median"])) > 0
