"""``clothsep bench gym``: the environments' steps per second, as figures."""

from __future__ import annotations

import pytest

from behaviors.cli import BENCH_MODULES, main
from planning.envs import bench


def test_bench_gym_prints_its_figures(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    assert BENCH_MODULES["gym"] == "planning.envs.bench"
    monkeypatch.setattr(bench, "SINGLE_STEPS", 2000)
    monkeypatch.setattr(bench, "VECTOR_STEPS", 5)
    assert main(["bench", "gym", "--repeats", "2", "--json"]) == 0
    out = capsys.readouterr().out
    for key in (
        "single_steps_per_s_median",
        "single_unwrapped_steps_per_s_median",
        "vector_steps_per_s_median",
    ):
        assert f'"{key}"' in out
    figures = bench.run(repeats=1)
    assert figures["repeats"] == 1 and figures["vector_steps_per_run"] == 5 * bench.VECTOR_ENVS
    assert figures["single_steps_per_s_median"] > 0 and figures["vector_steps_per_s_median"] > 0
