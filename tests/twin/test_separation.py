"""The separation bench's summary from hand-made trial results (no physics).

The rates as printed, with their intervals, are the lab's
(tests/behaviors/lab/test_separation_bench.py).
"""

from __future__ import annotations

import pytest

from twin.errors import TwinInputError
from twin.separation import TrialResult, run, summarise


def _trial(
    kind: str, seed: int, success: bool, faults: int = 0, depth: float = 0.0, lost: int = 0
) -> TrialResult:
    return TrialResult(
        kind,
        seed,
        success,
        "detail",
        2,
        faults,
        depth,
        1.0,
        stray=1,
        lost=lost,
        lifts=2,
        lifts_carrying_unheld=int(not success),
        table_dips=seed % 2,
        deepest_table_sink_m=0.01 * seed,
    )


def test_summary_gives_each_rate_as_its_counts() -> None:
    results = [_trial("remove_lone", s, s != 3) for s in range(4)]
    results += [_trial("deep_3", 9, False, faults=1, depth=0.012, lost=2)]
    figures = summarise(results)
    assert figures["remove_lone"] == (3, 4)  # successes, trials: the lab adds the interval
    assert figures["deep_3"] == (0, 1)
    assert "move_lone" not in figures  # kinds not run are not shown
    assert figures["faults"] == "1 in 10 actions"
    assert figures["faults_per_1000_actions"] == 100.0
    assert figures["max_penetration_m"] == 0.012
    assert figures["table_dips"] == "3 in 10 actions"  # seeds 1, 3 and 9
    assert figures["deepest_table_sink_m"] == pytest.approx(0.09)
    assert figures["failures"] == ["remove_lone seed 3: detail", "deep_3 seed 9: detail"]
    assert figures["remove_lone_means"].startswith("lone garment removed")
    assert (figures["garments_stray_at_end"], figures["garments_lost_at_end"]) == (5, 2)
    assert figures["lifts_carrying_unheld"] == "2 of 10 lifts"


def test_an_unknown_trial_kind_is_named() -> None:
    with pytest.raises(TwinInputError, match=r"--only: expected kinds among .* found shake_3"):
        run(1, only=["deep_3", "shake_3"])
