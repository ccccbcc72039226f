"""Episode pictures (``clothsep run --frames``): projection, annotation, files (no physics)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from behaviors.episodes.episode import NodeStatus, StepRecord
from behaviors.episodes.frames import (
    SEEN_COLOURS,
    FrameRecorder,
    annotate,
    caption,
    contact_sheet,
    project,
)
from behaviors.executive.ports import GroundTruth, Percept
from perception.frame import AreaBounds, Frame, Intrinsics, TableGeometry

BELIEF = tuple(0.9 if i == 7 else 0.1 / 24 for i in range(25))


def _frame() -> Frame:
    pose = np.eye(4)  # looking straight down from 1 m above the origin
    pose[:3, :3] = np.array([[0.0, -1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, -1.0]])
    pose[:3, 3] = [0.0, 0.0, 1.0]
    table = TableGeometry(0.0, AreaBounds(-0.2, 0.2, 0.0, 0.2), AreaBounds(-0.2, 0.2, -0.2, 0.0))
    color = np.full((240, 320, 3), 128, dtype=np.uint8)
    return Frame(
        color, np.ones((240, 320), np.float32), Intrinsics(300, 300, 160, 120), pose, table
    )


def _record(step: int) -> StepRecord:
    return StepRecord(
        step=step, sim_steps=100 * step, sim_time_s=step / 2.4, seen=(1, 2), observation=7,
        belief=BELIEF, belief_note="", action=3, action_name="move R->L highest shallow",
        grasp_point=(0.05, -0.1, 0.02), reward=-1.0, removed=0,
        truth=GroundTruth(left=1, right=2, basket=0, elsewhere=0),
        tree=(NodeStatus(0, "Sequence", "root", "SUCCESS", ""),), outcome=None, reason="",
    )  # fmt: skip


class FakePerception:
    """A fake perception: always the same percept (the pictures are under test, not it)."""

    def perceive(self, frame: object) -> Percept:
        return Percept(1, 2, {})


def test_the_cloth_perception_saw_is_outlined_in_its_area_colour() -> None:
    right = np.zeros((240, 320), dtype=bool)
    right[150:200, 240:290] = True  # a garment counted on the right, below the caption
    picture = annotate(_frame(), _record(0), cloth_masks=(np.zeros_like(right), right))
    assert tuple(picture[175, 240]) == SEEN_COLOURS["right"]  # its left edge
    assert tuple(picture[175, 265]) == (128, 128, 128)  # inside: the picture as it was


def test_a_point_below_the_camera_projects_to_the_principal_point() -> None:
    frame = _frame()
    uv = project(frame, np.array([[0.0, 0.0, 0.0], [0.1, 0.0, 0.0], [0.0, -0.1, 0.0]]))
    assert np.allclose(uv[0], [160, 120])
    assert np.allclose(uv[1], [160, 90])  # world +x is image up (camera y = world -x)
    assert np.allclose(uv[2], [190, 120])  # world -y is image right


def test_the_caption_names_action_counts_belief_and_truth() -> None:
    lines = caption(_record(2))
    assert lines[0] == "step 2: move R->L highest shallow"
    assert lines[1] == "seen L=1 R=2; belief L1-R2 p=0.90"
    assert lines[2].startswith("after: truth L=1 R=2 basket=0")


def test_recorder_writes_one_picture_per_step_and_a_contact_sheet(tmp_path: Path) -> None:
    recorder = FrameRecorder(FakePerception(), tmp_path / "frames")
    for step in range(5):
        assert recorder.perceive(_frame()).seen_right == 2
        recorder.on_step(_record(step))
    sheet = recorder.finish()
    names = sorted(p.name for p in (tmp_path / "frames").iterdir())
    assert names == ["contact-sheet.png"] + [f"step-{i:02d}.png" for i in range(5)]
    assert sheet.stat().st_size > 0
    picture = recorder.pictures[0]
    assert picture.shape == (240, 320, 3) and not np.all(picture == 128)  # something drawn
    assert tuple(picture[105, 191]) == (255, 0, 255)  # the grasp cross: (0.05, -0.1, 0.02) m
    assert contact_sheet(recorder.pictures).shape == (2 * 300, 3 * 400, 3)  # no captions
    captioned = contact_sheet(recorder.pictures, [caption(_record(i)) for i in range(5)])
    band = 3 * 17 + 6  # three caption lines under each tile
    assert captioned.shape == (2 * (300 + band), 3 * 400, 3)
    under_first = captioned[300 : 300 + band, :400]
    assert (under_first < 100).any() and (under_first == 255).mean() > 0.7  # black on white
