"""A perception result as plain data (for ``--json``) and as text lines."""

from __future__ import annotations

from typing import Any

from perception.grasp import GraspPoint
from perception.perceive import AreaView, Perception


def _point(p: GraspPoint | None) -> dict[str, Any] | None:
    if p is None:
        return None
    return {
        "position_m": list(p.position),
        "world_m": list(p.world),
        "approach": list(p.approach),
        "score": p.score,
        "pixel_row_col": list(p.pixel),
    }


def _area(view: AreaView) -> dict[str, Any]:
    return {
        "seen": view.seen,
        "seen_label": view.seen_label,
        "raw_count": view.raw_count,
        "garment_pixels": int(view.mask.sum()),
        "highest": _point(view.highest),
        "wrinkled": _point(view.wrinkled),
    }


def as_dict(result: Perception) -> dict[str, Any]:
    """JSON-ready summary: garments seen and grasp points per area, stray cloth, the table plane."""
    pl = result.plane
    return {
        "observation": list(result.observation),
        "left": _area(result.left),
        "right": _area(result.right),
        "stray": {
            "seen": result.stray_seen,
            "area_m2": result.stray_area_m2,
            "garment_pixels": int(result.stray_mask.sum()),
            "nearer_left": result.stray_near[0],
            "nearer_right": result.stray_near[1],
            "highest_nearer_left": _point(result.stray_highest[0]),
            "highest_nearer_right": _point(result.stray_highest[1]),
        },
        "table_plane": {
            "source": pl.source,
            "normal": list(pl.normal),
            "offset_m": pl.offset,
            "inliers": pl.inliers,
            "tilt_deg": pl.tilt_deg,
            "offset_vs_known_m": pl.offset_m,
        },
    }


def _fmt(p: GraspPoint | None, unit: str, scale: float) -> str:
    if p is None:
        return "none"
    x, y, z = p.position
    return f"({x:+.3f}, {y:+.3f}, {z:+.3f}) m, score {p.score * scale:.3g}{unit}"


def as_lines(result: Perception) -> list[str]:
    """Human-readable summary, one line per fact."""
    pl = result.plane
    lines = [
        f"table plane: {pl.source} (tilt {pl.tilt_deg:.2f} deg, "
        f"offset vs known {1000 * pl.offset_m:+.1f} mm, {pl.inliers} inliers)"
    ]
    for view in (result.left, result.right):
        name = view.area.name.lower()
        lines.append(f"{name}: {view.seen_label} garments seen ({view.raw_count} found)")
        lines.append(f"  highest:  {_fmt(view.highest, ' mm', 1000.0)}")
        lines.append(f"  wrinkled: {_fmt(view.wrinkled, '', 1.0)}")
    lines.append(
        f"outside the areas: {result.stray_seen} garments seen, "
        f"{1e4 * result.stray_area_m2:.0f} cm2 of cloth"
    )
    lines.append(f"observation: {result.left.seen_label}, {result.right.seen_label}")
    return lines
