"""The .npz frame format: round trip and clear errors."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from perception.errors import PerceptionInputError
from perception.frame import AreaBounds, Frame, Intrinsics, TableGeometry, load_frame, save_frame


def _frame() -> Frame:
    rng = np.random.default_rng(0)
    return Frame(
        color=rng.integers(0, 255, (4, 6, 3), dtype=np.uint8),
        depth=rng.uniform(0.5, 1.5, (4, 6)).astype(np.float32),
        intrinsics=Intrinsics(500.0, 500.0, 3.0, 2.0),
        camera_pose=np.eye(4),
        table=TableGeometry(0.7, AreaBounds(0, 1, 0, 0.5), AreaBounds(0, 1, -0.5, 0)),
    )


def test_round_trip(tmp_path: Path) -> None:
    frame = _frame()
    save_frame(tmp_path / "f.npz", frame)
    back = load_frame(tmp_path / "f.npz")
    assert np.array_equal(back.color, frame.color)
    assert np.array_equal(back.depth, frame.depth)
    assert back.intrinsics == frame.intrinsics
    assert back.table == frame.table


def test_missing_field_is_named(tmp_path: Path) -> None:
    path = tmp_path / "bad.npz"
    np.savez(path, format=np.array("clothsep-frame/1"), depth=np.zeros((2, 2), np.float32))
    with pytest.raises(PerceptionInputError, match=r"bad\.npz: field 'color'"):
        load_frame(path)


def test_not_a_frame_file(tmp_path: Path) -> None:
    path = tmp_path / "text.npz"
    path.write_text("hello")
    with pytest.raises(PerceptionInputError, match=r"text\.npz"):
        load_frame(path)
