"""An episode a person can watch: the camera picture of every planning step, annotated.

``clothsep run --frames DIR`` wraps the episode's perception in a
:class:`FrameRecorder`, which keeps the frame each planning step was decided
on; after the step it writes ``DIR/step-NN.png``: the camera's picture with
the two areas outlined (as perception sees them), the chosen grasp point
(a cross), and a caption — the action, the garments seen per area, the
belief's most probable state and its probability, and the ground truth
after the action.  At the end, ``DIR/contact-sheet.png`` tiles every step.
PNGs are written atomically (twin/images.py).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence
from pathlib import Path

import cv2
import numpy as np
from numpy.typing import NDArray

from behaviors.episodes.episode import StepRecord
from behaviors.episodes.scenario import Scenario
from behaviors.episodes.session import Builder, Components, SeedStreams
from behaviors.executive.ports import Percept, PerceptionPort
from perception.frame import Frame
from perception.pictures import outlined_text
from planning.buckets import CountBuckets
from twin.images import write_png

AREA_COLOURS = {"left": (40, 140, 255), "right": (255, 140, 40)}  # RGB
GRASP_COLOUR = (255, 0, 255)
#: Outlines of the cloth perception saw in each area (RGB): lighter than the area's own.
SEEN_COLOURS = {"left": (160, 220, 255), "right": (255, 220, 150)}
SHEET_TILE = (400, 300)  # width, height of one step's picture on the contact sheet, pixels
SHEET_COLUMNS = 3
#: Under each tile its caption, drawn at the sheet's own scale (a caption drawn on the
#: full picture and then shrunk with it cannot be read): line height, font scale, pixels.
SHEET_LINE_PX = 17
SHEET_FONT_SCALE = 0.42


def project(frame: Frame, points: NDArray[np.float64]) -> NDArray[np.float64]:
    """(N, 2) pixel coordinates (u, v) of (N, 3) world points, metres, in ``frame``."""
    pose = frame.camera_pose
    camera = (points - pose[:3, 3]) @ pose[:3, :3]  # world → camera (OpenCV axes)
    k = frame.intrinsics
    u = k.fx * camera[:, 0] / camera[:, 2] + k.cx
    v = k.fy * camera[:, 1] / camera[:, 2] + k.cy
    return np.stack([u, v], axis=1)


def annotate(
    frame: Frame,
    record: StepRecord,
    captioned: bool = True,
    cloth_masks: Sequence[NDArray[np.bool_]] = (),
) -> NDArray[np.uint8]:
    """The frame's (H, W, 3) RGB picture with areas, the outlines of the garments seen
    (``cloth_masks``: each area's ``(H, W)`` cloth pixels, as perception counted them),
    the grasp point and (if ``captioned``) the caption drawn on."""
    image = np.ascontiguousarray(frame.color.copy())
    for name, mask in zip(("left", "right"), cloth_masks, strict=False):
        if mask.shape == image.shape[:2] and mask.any():
            contours, _ = cv2.findContours(
                mask.astype(np.uint8), cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE
            )
            cv2.drawContours(image, contours, -1, SEEN_COLOURS[name], 2)
    z = frame.table.top_z
    for name, area in (("left", frame.table.left), ("right", frame.table.right)):
        corners = np.array(
            [
                [area.x_min, area.y_min, z],
                [area.x_max, area.y_min, z],
                [area.x_max, area.y_max, z],
                [area.x_min, area.y_max, z],
            ]
        )
        pixels = np.round(project(frame, corners)).astype(np.int32)
        cv2.polylines(image, [pixels.reshape(-1, 1, 2)], True, AREA_COLOURS[name], 2)
    if record.grasp_point is not None:
        ((u, v),) = np.round(project(frame, np.array([record.grasp_point]))).astype(int)
        cv2.drawMarker(image, (int(u), int(v)), GRASP_COLOUR, cv2.MARKER_CROSS, 24, 3)
    return with_caption(image, record) if captioned else image


def with_caption(picture: NDArray[np.uint8], record: StepRecord) -> NDArray[np.uint8]:
    """A copy of ``picture`` with the step's caption drawn at its top left."""
    image = picture.copy()
    for row, text in enumerate(caption(record)):
        y = 22 + 22 * row
        outlined_text(image, text, (8, y), 0.55)
    return image


def caption(record: StepRecord) -> list[str]:
    """The caption's lines for one planning step."""
    best = int(np.argmax(record.belief))
    action = record.action_name or f"no action ({record.outcome}: {record.reason})"
    t = record.truth
    stray = f" stray={record.stray_seen}" if record.stray_seen else ""
    return [
        f"step {record.step}: {action}",
        f"seen L={record.seen[0]} R={record.seen[1]}{stray}; "
        f"belief {CountBuckets.for_states(len(record.belief)).state_names[best]}"
        f" p={record.belief[best]:.2f}",
        f"after: truth L={t.left} R={t.right} basket={t.basket} stray={t.stray} lost={t.elsewhere}",
    ]


def contact_sheet(
    images: Sequence[NDArray[np.uint8]], captions: Sequence[Sequence[str]] = ()
) -> NDArray[np.uint8]:
    """The images scaled to ``SHEET_TILE`` and tiled ``SHEET_COLUMNS`` wide, each with
    its caption's lines (``captions[i]``, if given) in black on white under it; (H, W, 3) RGB."""
    w, h = SHEET_TILE
    lines = max((len(c) for c in captions), default=0)
    band = lines * SHEET_LINE_PX + (6 if lines else 0)
    rows = max(1, math.ceil(len(images) / SHEET_COLUMNS))
    sheet = np.full((rows * (h + band), SHEET_COLUMNS * w, 3), 255, dtype=np.uint8)
    for i, image in enumerate(images):
        r, c = divmod(i, SHEET_COLUMNS)
        top, left = r * (h + band), c * w
        sheet[top : top + h, left : left + w] = cv2.resize(
            image, (w, h), interpolation=cv2.INTER_AREA
        )
        for k, text in enumerate(captions[i] if i < len(captions) else ()):
            y = top + h + SHEET_LINE_PX * (k + 1)
            font = cv2.FONT_HERSHEY_SIMPLEX
            cv2.putText(
                sheet, text, (left + 4, y), font, SHEET_FONT_SCALE, (0, 0, 0), 1, cv2.LINE_AA
            )
    return sheet


class FrameRecorder:
    """Perception that remembers its last frame, and writes one PNG per planning step."""

    def __init__(self, inner: PerceptionPort, directory: Path) -> None:
        self.inner = inner
        self.directory = directory
        self.last: Frame | None = None
        self.last_masks: tuple[NDArray[np.bool_], ...] = ()
        self.pictures: list[NDArray[np.uint8]] = []
        self._plain: list[NDArray[np.uint8]] = []
        self._captions: list[list[str]] = []

    def perceive(self, frame: object) -> Percept:
        """Keep the frame, then perceive it with the wrapped perception."""
        if isinstance(frame, Frame):
            self.last = frame
        percept = self.inner.perceive(frame)
        self.last_masks = percept.cloth_masks or ()
        return percept

    def on_step(self, record: StepRecord) -> None:
        """Write ``step-NN.png`` for the planning step just recorded."""
        if self.last is None:
            return
        plain = annotate(self.last, record, captioned=False, cloth_masks=self.last_masks)
        picture = with_caption(plain, record)
        self.pictures.append(picture)
        self._plain.append(plain)
        self._captions.append(caption(record))
        write_png(self.directory / f"step-{record.step:02d}.png", picture)

    def finish(self) -> Path:
        """Write ``contact-sheet.png`` of every step; its path."""
        path = self.directory / "contact-sheet.png"
        write_png(path, contact_sheet(self._plain, self._captions))
        return path


class RecordingBuilder:
    """A builder that builds with ``build`` and records the perception's frames to ``directory``."""

    def __init__(self, build: Builder, directory: Path) -> None:
        self.build = build
        self.directory = directory
        self.recorder: FrameRecorder | None = None

    def __call__(self, scenario: Scenario, seeds: SeedStreams) -> Components:
        """The parts ``build`` makes, with their perception wrapped in a FrameRecorder."""
        parts = self.build(scenario, seeds)
        self.recorder = FrameRecorder(parts.perception, self.directory)
        return dataclasses.replace(parts, perception=self.recorder)
