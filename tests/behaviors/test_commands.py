"""``clothsep tree`` without a simulator; the text views."""

from __future__ import annotations

import numpy as np
import pytest

from behaviors.cli import main
from behaviors.render import render_belief


def test_tree_prints_every_behaviour_in_ascii(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["tree", "--ascii"]) == 0
    out = capsys.readouterr().out
    assert out.splitlines()[0] == "{-} Cycle"
    assert "    [o] Dispatch" in out
    assert "                -^- Grasp <= 20 s" in out
    out.encode("ascii")


def test_belief_grid_marks_the_most_probable_state() -> None:
    belief = np.zeros(25)
    belief[5 * 1 + 2] = 0.7
    belief[5 * 0 + 3] = 0.3
    grid = render_belief(belief).splitlines()
    assert grid[0].split() == ["L\\R", "0", "1", "2", "3", ">3"]
    assert grid[2].split()[0] == "1" and "0.700*" in grid[2]
    assert "0.300 " in grid[1]
