"""The lab's statistics (scipy.stats) print every committed figure as before.

The functions the project used before scipy (``twin/intervals.py``'s Wilson
interval with z = 1.96 and Cornish-Fisher Student t, ``behaviors/lab/paired.py``'s
summed binomial sign test) are kept here as reference copies: on every
committed batch the figures as printed (rounded as the commands round them)
come out the same both ways, and the README's printed comparisons read as
they were printed.
"""

from __future__ import annotations

import functools
import itertools
import json
import math
import subprocess
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import pytest

from behaviors.lab import experiments, paired
from behaviors.lab.report import markdown_table
from behaviors.lab.stats import (
    mean_interval,
    sign_test_p,
    t_quantile_975,
    wilson,
    wilson_percent,
)

RESULTS = Path(__file__).resolve().parents[3] / "results"
BATCHES = sorted((RESULTS / "experiments").glob("*.jsonl"))


# --- the reference copies (the project's own statistics before scipy) ---------------------


def old_wilson(successes: int, n: int, z: float = 1.96) -> tuple[float, float]:
    if n == 0:
        return 0.0, 1.0
    p = successes / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return float(max(0.0, centre - half)), float(min(1.0, centre + half))


def old_wilson_percent(successes: int, n: int) -> tuple[float, float]:
    low, high = old_wilson(successes, n)
    return 100.0 * low, 100.0 * high


def old_t_quantile_975(df: int) -> float:
    small = {1: 12.706, 2: 4.303, 3: 3.182, 4: 2.776}
    if df in small:
        return small[df]
    z = 1.959964
    return (
        z
        + (z**3 + z) / (4 * df)
        + (5 * z**5 + 16 * z**3 + 3 * z) / (96 * df**2)
        + (3 * z**7 + 19 * z**5 + 17 * z**3 - 15 * z) / (384 * df**3)
    )


def old_mean_interval(values: Sequence[float]) -> tuple[float, float]:
    n = len(values)
    if n == 0:
        return math.nan, math.nan
    mean = math.fsum(values) / n
    if n < 2:
        return mean, mean
    var = math.fsum((v - mean) ** 2 for v in values) / (n - 1)
    half = old_t_quantile_975(n - 1) * math.sqrt(var / n)
    return mean - half, mean + half


def old_sign_test_p(only_a: int, only_b: int) -> float:
    d = only_a + only_b
    if d == 0:
        return 1.0
    tail = math.fsum(math.comb(d, k) for k in range(min(only_a, only_b) + 1)) / 2.0**d
    return min(1.0, 2.0 * tail)


# --- known values -------------------------------------------------------------------------


def test_wilson_interval_known_values() -> None:
    assert wilson(0, 10) == pytest.approx((0.0, 0.2775), abs=1e-4)
    assert wilson(10, 10) == pytest.approx((0.7225, 1.0), abs=1e-4)
    assert wilson(15, 20) == pytest.approx((0.5313, 0.8881), abs=1e-4)
    assert wilson(0, 0) == (0.0, 1.0)
    with pytest.raises(ValueError, match=r"successes: expected 0\.\.3, found 4"):
        wilson(4, 3)


@pytest.mark.parametrize(
    ("successes", "n", "low", "high"),
    [  # rates the README and results/HISTORY.md print, with their Wilson intervals, %
        (10, 50, 11, 33), (100, 100, 96, 100), (97, 100, 92, 99), (98, 100, 93, 99),
        (47, 50, 84, 98), (30, 50, 46, 72), (43, 50, 74, 93), (14, 30, 30, 64),
        (16, 20, 58, 92), (16, 50, 21, 46), (45, 50, 79, 96), (17, 50, 22, 48),
        (43, 47, 80, 97), (209, 225, 89, 96), (221, 225, 96, 99), (50, 50, 93, 100),
        (48, 50, 87, 99), (49, 50, 90, 100), (44, 50, 76, 94), (20, 25, 61, 91),
        (19, 20, 76, 99), (41, 50, 69, 90), (79, 100, 70, 86), (78, 100, 69, 85),
        (38, 100, 29, 48), (77, 100, 68, 84), (91, 100, 84, 95), (87, 100, 79, 92),
        (86, 100, 78, 91), (81, 100, 72, 87), (39, 100, 30, 49),
        (57, 100, 47, 66), (89, 100, 81, 94), (70, 100, 60, 78),
        (17, 100, 11, 26), (2, 100, 1, 7), (61, 100, 51, 70),
        (28, 100, 20, 37), (66, 100, 56, 75),
    ],
)  # fmt: skip
def test_the_printed_intervals_read_as_printed(successes: int, n: int, low: int, high: int) -> None:
    got = wilson_percent(successes, n)
    assert (f"{got[0]:.0f}", f"{got[1]:.0f}") == (str(low), str(high))


def test_a_two_decimal_interval_reads_as_printed() -> None:
    """results/HISTORY.md: 3 faults in 1061 actions, 0.28 % (Wilson 0.10–0.83 %)."""
    low, high = wilson_percent(3, 1061)
    assert (f"{low:.2f}", f"{high:.2f}") == ("0.10", "0.83")


def test_the_t_quantile_is_the_library_one() -> None:
    assert t_quantile_975(1) == pytest.approx(12.7062, abs=1e-4)
    assert t_quantile_975(49) == pytest.approx(2.0096, abs=1e-4)
    for df in range(1, 200):  # the old table and series were within 0.003
        assert abs(t_quantile_975(df) - old_t_quantile_975(df)) < 0.003
    with pytest.raises(ValueError, match="degrees of freedom must be >= 1"):
        t_quantile_975(0)


def test_a_mean_interval_of_one_value_is_a_point_and_of_none_nan() -> None:
    assert mean_interval([3.0]) == (3.0, 3.0)
    assert all(math.isnan(x) for x in mean_interval([]))
    low, high = mean_interval([1.0, 2.0, 3.0])
    assert (low + high) / 2 == pytest.approx(2.0)
    assert high - 2.0 == pytest.approx(t_quantile_975(2) * math.sqrt(1.0 / 3))


@pytest.mark.parametrize(
    ("only_a", "only_b", "p"),
    [
        (0, 0, 1.0),
        (3, 3, 1.0),
        (0, 5, 2 / 32),  # all five one way: 2 * (1/2)^5
        (1, 4, 2 * 6 / 32),  # P(X <= 1 | Bin(5, 1/2)) = 6/32
        (10, 0, 2 / 1024),
        (2, 9, 2 * (1 + 11 + 55) / 2048),
    ],
)
def test_the_sign_test_is_the_exact_two_sided_binomial_tail(
    only_a: int, only_b: int, p: float
) -> None:
    assert math.isclose(sign_test_p(only_a, only_b), p, rel_tol=1e-12)
    assert sign_test_p(only_b, only_a) == sign_test_p(only_a, only_b)


def test_the_sign_test_agrees_with_the_summed_tail_as_printed() -> None:
    """To 1e-13 (scipy's sum is not bit-exact: 0.11846923828124999 for 4 against 11, the
    exact 0.11846923828125), so to every digit ``clothsep compare`` prints (``.3g``)."""
    for only_a, only_b in itertools.product(range(51), repeat=2):
        new, old = sign_test_p(only_a, only_b), old_sign_test_p(only_a, only_b)
        assert math.isclose(new, old, rel_tol=1e-13), (only_a, only_b)
        assert f"{new:.3g}" == f"{old:.3g}", (only_a, only_b)
    with pytest.raises(ValueError, match="discordant counts must be >= 0"):
        sign_test_p(-1, 2)


def test_scipy_is_imported_when_a_figure_is_computed_not_before() -> None:
    """``clothsep --help`` and the lab's modules do not pay for scipy's import (≈ 0.9 s)."""
    code = (
        "import sys; from behaviors.cli import build_parser; build_parser(); "
        "import behaviors.lab.experiments, behaviors.lab.paired, behaviors.lab.stats as s; "
        "before = 'scipy' in sys.modules; s.wilson(1, 2); print(before, 'scipy' in sys.modules)"
    )
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True
    ).stdout
    assert out.split() == ["False", "True"]


# --- the committed batches, both ways -----------------------------------------------------


@functools.cache
def _episodes(path: Path) -> tuple[dict[str, Any], ...]:
    rows = (json.loads(line) for line in path.read_text(encoding="utf-8").splitlines() if line)
    return tuple(row for row in rows if row.get("type") == "episode")


def _old_statistics(monkeypatch: pytest.MonkeyPatch) -> None:
    """The experiments' and the comparisons' figures computed the old way."""
    for module in (experiments, paired):
        monkeypatch.setattr(module, "wilson_percent", old_wilson_percent)
        monkeypatch.setattr(module, "mean_interval", old_mean_interval)
    monkeypatch.setattr(paired, "sign_test_p", old_sign_test_p)


def test_there_are_committed_batches_to_compare() -> None:
    assert len(BATCHES) >= 20


@pytest.mark.parametrize("batch", BATCHES, ids=[b.name for b in BATCHES])
def test_each_batchs_table_iii_prints_as_before(
    batch: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Goal rate interval (Wilson, whole %) and the means' intervals (Student t, .1f),
    as ``clothsep experiment`` and ``clothsep report`` print them."""
    rows = list(_episodes(batch))
    table = experiments.table_iii(rows)
    new = (experiments.render_table(table), markdown_table(table))
    for row in table:
        name = row.scenario.removesuffix(experiments.DIAGNOSTIC_LABEL)
        separated = sum(bool(r["separated"]) for r in rows if r["scenario"] == name)
        assert row.goal_interval == pytest.approx(
            old_wilson_percent(separated, row.episodes), abs=1e-3
        )
    with monkeypatch.context() as patch:
        _old_statistics(patch)
        old_table = experiments.table_iii(rows)
        old = (experiments.render_table(old_table), markdown_table(old_table))
    assert new == old


def test_every_committed_pairing_prints_as_before(monkeypatch: pytest.MonkeyPatch) -> None:
    """``clothsep compare`` on every two committed batches it pairs: the same text, and
    the same p-value to 1e-13 (``--json`` prints it whole)."""
    new: dict[tuple[str, str], paired.PairedComparison] = {}
    for a, b in itertools.permutations(BATCHES, 2):
        try:
            new[a.name, b.name] = paired.compare(_episodes(a), _episodes(b))
        except ValueError:
            continue  # not the same piles
    assert len(new) >= 50
    _old_statistics(monkeypatch)
    for (a, b), comparison in new.items():
        old = paired.compare(
            _episodes(RESULTS / "experiments" / a), _episodes(RESULTS / "experiments" / b)
        )
        assert paired.render_text(comparison) == paired.render_text(old), (a, b)
        assert math.isclose(comparison.p_value, old.p_value, rel_tol=1e-13), (a, b)


@pytest.mark.parametrize(
    ("a", "b", "printed"),
    [
        (
            "twin-8-partial-seeds1011-1060-b201960.jsonl",
            "twin-8-partial-k8-seeds1011-1060-b201960.jsonl",
            """\
paired on the 50 seeds both ran (1011-1060):
  A twin-8-partial     separated 30 of 50 (46-72 %)
  B twin-8-partial-k8  separated 47 of 50 (84-98 %)
  both 29, only A 1, only B 18, neither 2
  exact sign test on the 19 discordant piles: p = 7.63e-05 (two-sided): twin-8-partial-k8 separates more at the 5 % level
  actions per episode, B minus A: +5.8 (95 % +2.4 to +9.2)
""",  # noqa: E501
        ),
        (
            "twin-10-partial-seeds1011-1060-99b9691.jsonl",
            "twin-10-partial-k8-seeds1011-1060-99b9691.jsonl",
            """\
paired on the 50 seeds both ran (1011-1060):
  A twin-10-partial     separated 16 of 50 (21-46 %)
  B twin-10-partial-k8  separated 43 of 50 (74-93 %)
  both 13, only A 3, only B 30, neither 4
  exact sign test on the 33 discordant piles: p = 1.4e-06 (two-sided): twin-10-partial-k8 separates more at the 5 % level
  actions per episode, B minus A: +15.6 (95 % +11.7 to +19.6)
""",  # noqa: E501
        ),
    ],
)
def test_the_readmes_comparisons_read_as_printed(a: str, b: str, printed: str) -> None:
    folder = RESULTS / "experiments"
    assert paired.render_text(paired.compare(_episodes(folder / a), _episodes(folder / b))) == (
        printed
    )


def _fidelity_cells(figures: dict[str, Any]) -> list[tuple[int, int, list[float]]]:
    """(count, trials, printed interval %) of every cell and rate of a fidelity bench."""
    rows = list(figures["table_i_action_9"])
    for key in ("table_ii", "table_ii_total_occlusion"):
        rows += [row for mode_rows in figures[key].values() for row in mode_rows]
    cells = [(c["count"], row["trials"], c["interval"]) for row in rows for c in row["cells"]]
    for key in ("remove_on_two_takes_two_or_more", "remove_on_one_takes_it"):
        cells.append((figures[key]["count"], figures[key]["trials"], figures[key]["interval"]))
    return cells


def test_the_committed_fidelity_benches_intervals_print_as_before() -> None:
    """Each interval of results/fidelity/*.json (rounded to 0.1 %, as written and printed)."""
    cells = [
        cell
        for path in sorted((RESULTS / "fidelity").glob("*.json"))
        for cell in _fidelity_cells(json.loads(path.read_text(encoding="utf-8")))
    ]
    assert len(cells) >= 100 and all(len(c[2]) == 2 for c in cells)
    for count, trials, printed in cells:
        old = [round(x, 1) for x in old_wilson_percent(count, trials)]
        new = [round(x, 1) for x in wilson_percent(count, trials)]
        assert old == printed and new == printed, (count, trials)


def test_the_committed_counting_benches_intervals_print_as_before() -> None:
    """Each row accuracy's interval of results/counting/*.json (whole %, as printed)."""
    checked = 0
    for path in sorted((RESULTS / "counting").glob("*.json")):
        figures = json.loads(path.read_text(encoding="utf-8"))
        modes = [figures["groups"], *figures.get("groups_by_mode", {}).values()]
        for groups in modes:
            for group in groups.values():
                for row in group["right_vs_present"] + group["right_vs_visible"]:
                    if not row["total"]:
                        continue
                    stored = pytest.approx((row["low"], row["high"]), abs=1e-12)
                    # written by the hand-written formula (older files) or by scipy's
                    written = [
                        old_wilson(row["right"], row["total"]),
                        wilson(row["right"], row["total"]),
                    ]
                    assert any(w == stored for w in written), (path.name, row)
                    printed = [f"{100 * x:3.0f}" for x in (row["low"], row["high"])]
                    new = wilson(row["right"], row["total"])
                    assert [f"{100 * x:3.0f}" for x in new] == printed, (path.name, row)
                    checked += 1
    assert checked >= 200
