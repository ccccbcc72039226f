"""bench planners: every planner on the same seeds, the figures consistent and reproducible."""

from __future__ import annotations

import pytest

from behaviors.errors import ExecutiveInputError
from behaviors.lab.planner_bench import render_text, run


def _without_times(figures: dict[str, object]) -> dict[str, object]:
    planners = figures["planners"]
    assert isinstance(planners, dict)
    return {
        name: {k: v for k, v in row.items() if not k.startswith("decision_time")}
        for name, row in planners.items()
    }


def test_the_planners_play_paired_episodes_and_the_figures_add_up() -> None:
    figures = run(episodes=3, simulations=15)
    assert list(figures["planners"]) == ["offline", "pomcp", "pouct"]
    for row in figures["planners"].values():
        ended = (
            row["separated"] + row["failed"] + row["stopped_with_garments_left"] + row["truncated"]
        )
        assert row["episodes"] == 3 and ended == 3
        low, high = row["discounted_return_ci95"]
        assert low <= row["discounted_return_mean"] <= high
        assert row["decision_steps"] >= 3
    assert set(figures["paired"]) == {"offline_minus_pomcp", "offline_minus_pouct"}
    assert figures["search"]["simulations"] == 15
    assert "offline_minus_pomcp: return" in render_text(figures)
    again = run(episodes=3, simulations=15)
    assert _without_times(again) == _without_times(figures)  # the same seeds, the same episodes


def test_only_some_planners_and_bad_names() -> None:
    figures = run(episodes=2, only=["offline"])
    assert list(figures["planners"]) == ["offline"] and figures["paired"] == {}
    with pytest.raises(ExecutiveInputError, match="--only: expected some of offline, pomcp, pouct"):
        run(episodes=2, only=["sarsop"])
