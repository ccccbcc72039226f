"""``planning.widen`` and ``clothsep model widen``: a statistics file at a larger cap."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from behaviors.cli import main
from planning.clothes import load_clothes_model
from planning.errors import PlanningInputError
from planning.statistics import parse_statistics, read_statistics
from planning.widen import widen_statistics

MODELS = Path(__file__).resolve().parents[2] / "models"


@pytest.mark.parametrize("source", ["paper.yaml", "twin.yaml"])
def test_rows_up_to_the_cap_are_kept_and_larger_piles_repeat_the_top_row(source: str) -> None:
    old = read_statistics(MODELS / source)
    new = parse_statistics(widen_statistics(MODELS / source, 6), "widened")
    assert new.count_cap == 6 and new.buckets.size == 8
    top = old.count_cap + 1
    for before, after in [
        *zip(old.grasp, new.grasp, strict=True),
        (old.observe["left"], new.observe["left"]),
    ]:
        p, q = before.probabilities, after.probabilities
        np.testing.assert_allclose(q[:top, :top], p[:top, :top], atol=1e-12)
        for n in range(top, 8):
            np.testing.assert_allclose(q[n, :top], p[top, :top], atol=1e-12)
            assert q[n, n] == pytest.approx(p[top, top])
            assert q[n, top:n].sum() == 0 and q[n, n + 1 :].sum() == 0
    seen_more = old.observe["left"].probabilities[1, top]
    assert new.observe["left"].probabilities[1, top] == pytest.approx(seen_more)
    assert new.discount == old.discount and new.rewards == old.rewards
    assert new.more_than_cap == ((7, 0.5), (8, 0.5))


@pytest.mark.parametrize("cap", [3, 2, 21])
def test_a_cap_not_above_the_files_is_refused(cap: int) -> None:
    with pytest.raises(PlanningInputError, match="--count-cap: expected 4 to 20"):
        widen_statistics(MODELS / "paper.yaml", cap)


def test_command_writes_a_file_that_builds_and_bad_input_writes_nothing(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "twin-k8.yaml"
    assert (
        main(["model", "widen", str(MODELS / "twin.yaml"), "--count-cap", "8", "-o", str(out)]) == 0
    )
    assert load_clothes_model(out).pomdp.n_states == 100
    data = yaml.safe_load(out.read_text())
    assert "widened from twin.yaml" in data["grasp"]["remove L"]["source"]
    assert main(["model", "check", str(out)]) == 0
    capsys.readouterr()
    again = tmp_path / "again.yaml"
    assert (
        main(["model", "widen", str(MODELS / "twin.yaml"), "--count-cap", "8", "-o", str(again)])
        == 0
    )
    assert again.read_bytes() == out.read_bytes()
    bad = tmp_path / "bad.yaml"
    assert (
        main(["model", "widen", str(MODELS / "twin.yaml"), "--count-cap", "2", "-o", str(bad)]) == 2
    )
    assert (
        main(["model", "widen", str(tmp_path / "none.yaml"), "--count-cap", "8", "-o", str(bad)])
        == 2
    )
    assert not bad.exists()
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 2 and all(line.startswith("clothsep: error: ") for line in err)
    assert "count_cap 3" in err[0] and "none.yaml" in err[1]
