"""PNG pictures of a perception result: the annotated colour image and the wrinkledness map."""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np
from numpy.typing import NDArray

from perception.areas import Area
from perception.files import write_bytes_atomic
from perception.frame import AreaBounds, Frame
from perception.perceive import AreaView, Perception

#: Drawing colours (BGR) per area.
_AREA_BGR = {Area.LEFT: (255, 200, 0), Area.RIGHT: (0, 200, 255)}
#: Outline of stray cloth (on the table outside both areas).
_STRAY_BGR = (255, 0, 255)


def _project(frame: Frame, xyz: NDArray[np.float64]) -> NDArray[np.int32]:
    """World points ``(N, 3)`` → pixel ``(N, 2)`` (x, y) int."""
    rot, t = frame.camera_pose[:3, :3], frame.camera_pose[:3, 3]
    cam = (xyz - t) @ rot
    k = frame.intrinsics
    u = k.fx * cam[:, 0] / cam[:, 2] + k.cx
    v = k.fy * cam[:, 1] / cam[:, 2] + k.cy
    return np.rint(np.stack([u, v], axis=1)).astype(np.int32)


def _area_outline(frame: Frame, area: AreaBounds) -> NDArray[np.int32]:
    z = frame.table.top_z
    corners = np.array(
        [
            [area.x_min, area.y_min, z],
            [area.x_max, area.y_min, z],
            [area.x_max, area.y_max, z],
            [area.x_min, area.y_max, z],
        ]
    )
    return _project(frame, corners)


#: Pixel offsets the dark outline of :func:`outlined_text` is drawn at (a ring of radius 1).
_OUTLINE_OFFSETS = tuple((dx, dy) for dx in (-1, 0, 1) for dy in (-1, 0, 1) if dx or dy)


def outlined_text(
    img: NDArray[np.uint8],
    text: str,
    org: tuple[int, int],
    scale: float,
    colour: tuple[int, int, int] = (255, 255, 255),
    thickness: int = 1,
) -> None:
    """Draw ``text`` at ``org`` (bottom-left, px) in ``colour`` with a black outline, in place.

    The outline is the same text at the same thickness shifted one pixel each way:
    OpenCV's glyph advance grows with the stroke, so a thicker black copy under the
    text (the usual outline) drifts right along the line — 11 px over 60 letters
    at scale 0.5, thickness 3 under 1.
    """
    font = cv2.FONT_HERSHEY_SIMPLEX
    for dx, dy in _OUTLINE_OFFSETS:
        at = (org[0] + dx, org[1] + dy)
        cv2.putText(img, text, at, font, scale, (0, 0, 0), thickness, cv2.LINE_AA)
    cv2.putText(img, text, org, font, scale, colour, thickness, cv2.LINE_AA)


def _caption(img: NDArray[np.uint8], text: str) -> None:
    outlined_text(img, text, (8, img.shape[0] - 10), 0.5)


def _marks(img: NDArray[np.uint8], view: AreaView) -> None:
    if view.highest is not None:
        r, c = view.highest.pixel
        cv2.drawMarker(img, (c, r), (255, 255, 255), cv2.MARKER_TRIANGLE_UP, 22, 3)
        cv2.drawMarker(img, (c, r), (0, 0, 0), cv2.MARKER_TRIANGLE_UP, 22, 1)
    if view.wrinkled is not None:
        r, c = view.wrinkled.pixel
        cv2.circle(img, (c, r), 10, (255, 255, 255), 3)
        cv2.circle(img, (c, r), 10, (0, 0, 0), 1)


def annotated(frame: Frame, result: Perception) -> NDArray[np.uint8]:
    """BGR image: area outlines, garment outlines per area and outside them, counts, grasp points.

    Triangle = highest point, circle = most wrinkled point.
    """
    img = np.asarray(cv2.cvtColor(frame.color, cv2.COLOR_RGB2BGR), dtype=np.uint8)
    for view, bounds in ((result.left, frame.table.left), (result.right, frame.table.right)):
        bgr = _AREA_BGR[view.area]
        cv2.polylines(img, [_area_outline(frame, bounds)], True, bgr, 1)
        contours, _ = cv2.findContours(
            view.mask.astype(np.uint8), cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE
        )
        cv2.drawContours(img, contours, -1, bgr, 2)
        _marks(img, view)
        anchor = _area_outline(frame, bounds).min(axis=0)
        text = f"{view.area.name.lower()}: {view.seen_label} seen"
        org = (int(anchor[0]) + 4, max(int(anchor[1]) - 6, 16))
        outlined_text(img, text, org, 0.6, bgr, 2)
    contours, _ = cv2.findContours(
        result.stray_mask.astype(np.uint8), cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE
    )
    cv2.drawContours(img, contours, -1, _STRAY_BGR, 2)
    _caption(
        img,
        f"triangle: highest point  circle: most wrinkled point  stray: {result.stray_seen}",
    )
    return img


def heat_map(result: Perception) -> NDArray[np.uint8]:
    """BGR image of the wrinkledness (inferno colour map, black off the garments)."""
    score = np.clip(result.wrinkles.score, 0.0, 1.0)
    byte = np.rint(score * 255).astype(np.uint8)
    img = np.asarray(cv2.applyColorMap(byte, cv2.COLORMAP_INFERNO), dtype=np.uint8)
    img[~result.garments] = (40, 40, 40)
    for view in (result.left, result.right):
        _marks(img, view)
    h = img.shape[0]
    bar = np.linspace(0, 255, 120).astype(np.uint8)[None, :].repeat(10, axis=0)
    img[h - 48 : h - 38, 8:128] = cv2.applyColorMap(bar, cv2.COLORMAP_INFERNO)
    cv2.putText(img, "0", (8, h - 52), cv2.FONT_HERSHEY_SIMPLEX, 0.4, (255, 255, 255), 1)
    cv2.putText(img, "1", (122, h - 52), cv2.FONT_HERSHEY_SIMPLEX, 0.4, (255, 255, 255), 1)
    _caption(img, "wrinkledness (normal-orientation entropy / log bins)")
    return img


def write_png(path: Path, image: NDArray[np.uint8]) -> None:
    """Encode ``image`` (BGR) as PNG and write it atomically."""
    ok, buf = cv2.imencode(".png", image)
    if not ok:
        raise OSError(f"{path}: PNG encoding failed")
    write_bytes_atomic(path, buf.tobytes(), make_parents=True)


def write_pictures(outdir: Path, stem: str, frame: Frame, result: Perception) -> list[Path]:
    """Write ``STEM-perception.png`` and ``STEM-wrinkles.png`` into ``outdir``; return the paths."""
    paths = [outdir / f"{stem}-perception.png", outdir / f"{stem}-wrinkles.png"]
    write_png(paths[0], annotated(frame, result))
    write_png(paths[1], heat_map(result))
    return paths
