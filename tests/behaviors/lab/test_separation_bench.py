"""``clothsep bench separation`` as printed: the twin's counts with the lab's intervals."""

from __future__ import annotations

import json
from pathlib import Path

from behaviors.lab.separation_bench import rate_text, with_intervals
from twin.separation import TrialResult, summarise

BENCH = Path(__file__).resolve().parents[3] / "results" / "bench"


def _trial(kind: str, seed: int, success: bool) -> TrialResult:
    return TrialResult(kind, seed, success, "detail", 2, 0, 0.0, 1.0, stray=0, lost=0)


def test_each_rate_is_printed_with_its_count_and_interval_in_place() -> None:
    results = [_trial("remove_lone", s, s != 3) for s in range(4)]
    results += [_trial("deep_3", 9, False)]
    counts = summarise(results)
    figures = with_intervals(counts)
    assert figures["remove_lone"] == "3/4 = 75% [30%, 95%]"
    assert figures["deep_3"] == "0/1 = 0% [0%, 79%]"
    assert list(figures) == list(counts)  # the same figures, in the same order
    assert {k: v for k, v in figures.items() if k not in ("remove_lone", "deep_3")} == {
        k: v for k, v in counts.items() if k not in ("remove_lone", "deep_3")
    }


def test_the_committed_benches_rates_print_as_they_did() -> None:
    """Every rate of results/bench/separation-*.json, from its counts, reads as printed."""
    seen = 0
    for path in sorted(BENCH.glob("separation-*.json")):
        for key, printed in json.loads(path.read_text(encoding="utf-8")).items():
            if key.endswith("_means") or not isinstance(printed, str) or " = " not in printed:
                continue
            successes, trials = (int(x) for x in printed.split(" = ")[0].split("/"))
            assert rate_text(successes, trials) == printed, (path.name, key)
            seen += 1
    assert seen >= 16
