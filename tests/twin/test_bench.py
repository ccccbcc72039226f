"""``bench twin``'s arithmetic on fake piles (the physics' own figures are benchmarks)."""

from __future__ import annotations

import pytest

from twin import bench


def test_the_worlds_alternate_pile_by_pile_and_the_action_ratios_are_paired(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    calls: list[tuple[str, int, int]] = []
    # fake piles: an action costs 2 s in the clean world; in the laundry world 3 s on
    # seed 0 and 1 s on seed 1; a frame costs 100 ms everywhere
    cost = {("clean", 0): 2.0, ("clean", 1): 2.0, ("laundry", 0): 3.0, ("laundry", 1): 1.0}

    def fake_pile(world: str, n: int, seed: int) -> dict[str, float]:
        calls.append((world, n, seed))
        action = cost[world, seed]
        return {
            f"gll{n}_cpu_s": action - 0.1,
            f"action{n}_cpu_s": action,
            "frame_640x480_cpu_ms": 100.0,
        }

    monkeypatch.setattr(bench, "_one_pile", fake_pile)
    monkeypatch.setattr(bench, "_soft_worlds", lambda: {"fake_soft_world": 1})
    figures = bench.run(2)
    assert calls == [
        (world, n, seed) for n in (3, 5) for seed in (0, 1) for world in ("clean", "laundry")
    ]
    assert figures["laundry_action_cpu_ratio_median"] == pytest.approx(1.0)  # 1.5 and 0.5
    assert figures["laundry_action_cpu_ratio_least"] == pytest.approx(0.5)
    assert figures["laundry_action_cpu_ratio_greatest"] == pytest.approx(1.5)
    assert figures["laundry_action_slower_pairs"] == "2 of 4"
    assert figures["action3_cpu_s_median"] == pytest.approx(2.0)
    assert figures["laundry_action3_cpu_s_median"] == pytest.approx(2.0)
    assert figures["laundry_frame_640x480_cpu_ms_ratio"] == pytest.approx(1.0)
    assert "action_cpu_s_median" not in figures
    assert figures["fake_soft_world"] == 1
