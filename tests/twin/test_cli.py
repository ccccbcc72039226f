"""``clothsep scene`` writes the pictures and a frame perception can read."""

from __future__ import annotations

from pathlib import Path

import pytest

from behaviors.cli import main
from perception.frame import load_frame


@pytest.mark.physics
def test_scene_writes_pngs_and_a_loadable_frame(tmp_path: Path) -> None:
    assert main(["scene", "--garments", "1", "--seed", "3", "--out", str(tmp_path)]) == 0
    for name in ("camera.png", "side.png", "depth.png"):
        assert (tmp_path / name).stat().st_size > 1000
    frame = load_frame(tmp_path / "frame.npz")
    assert frame.shape == (480, 640)
    assert frame.table.right.y_max <= 0 <= frame.table.left.y_min


def test_bad_grasp_option_is_one_line_and_exit_2(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["scene", "--grasp", "medium:claw", "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert "--grasp" in err and len(err.strip().splitlines()) == 1
