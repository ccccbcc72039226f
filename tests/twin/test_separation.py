"""The separation bench's summary from hand-made trial results (no physics)."""

from __future__ import annotations

from twin.separation import KINDS, TrialResult, summarise


def _trial(kind: str, seed: int, success: bool, faults: int = 0, depth: float = 0.0) -> TrialResult:
    return TrialResult(kind, seed, success, "detail", 2, faults, depth, 1.0)


def test_summary_gives_each_rate_with_its_count_and_interval() -> None:
    results = [_trial("remove_lone", s, s != 3) for s in range(4)]
    results += [_trial("deep_3", 9, False, faults=1, depth=0.012)]
    figures = summarise(results)
    assert figures["remove_lone"] == "3/4 = 75% [30%, 95%]"
    assert figures["deep_3"] == "0/1 = 0% [0%, 79%]"
    assert figures["move_lone"].startswith("0/0")
    assert figures["faults"] == "1 in 10 actions"
    assert figures["faults_per_1000_actions"] == 100.0
    assert figures["max_penetration_m"] == 0.012
    assert figures["failures"] == ["remove_lone seed 3: detail", "deep_3 seed 9: detail"]
    assert all(f"{kind}_means" in figures for kind in KINDS)
