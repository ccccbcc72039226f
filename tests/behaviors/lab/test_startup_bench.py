"""The start-up benchmark runs the real command lines and reports consistent figures."""

from __future__ import annotations

import subprocess

from behaviors.lab import startup_bench


def test_every_timed_command_succeeds_on_its_own() -> None:
    for name, command in startup_bench.commands().items():
        done = subprocess.run(command, capture_output=True, text=True)
        assert done.returncode == 0, (name, done.stderr)
    check = startup_bench.commands()["model_check"]
    out = subprocess.run(check, capture_output=True, text=True, check=True).stdout
    assert "valid statistics model" in out


def test_figures_are_ordered_and_judged_against_the_target() -> None:
    figures = startup_bench.run(repeats=2)
    assert figures["repeats"] == 2
    for name in ("python", "python_numpy", "help", "model_check"):
        low, mid, high = (figures[f"{name}_{kind}_s"] for kind in ("min", "median", "max"))
        assert 0.0 < low <= mid <= high, name
    for name in ("help", "model_check"):
        expected = figures[f"{name}_median_s"] <= startup_bench.TARGET_S
        assert figures[f"{name}_within_target"] is expected
