"""One call per planning step: a frame in, what the robot sees out.

>>> from perception.synthetic import demo_frame
>>> p = perceive(demo_frame(np.random.default_rng(0), garments_left=1, garments_right=2))
>>> p.observation
(1, 2)
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import open3d as o3d
from numpy.typing import NDArray

from perception.areas import (
    AREAS,
    Area,
    area_labels,
    foreground,
    smooth_heights,
    stray_by_area,
    stray_region,
    xy_labels,
)
from perception.cloud import (
    OrganisedPoints,
    organised_points,
    sample_world_points,
    table_point_cloud,
)
from perception.frame import Frame
from perception.garments import (
    cap_count,
    colour_classes,
    count_label,
    count_regions_with_homes,
    counted_elsewhere,
    frame_nadir,
    min_component_pixels,
    split_achromatic,
    visible_area_m2,
)
from perception.grasp import GraspPoint, WrinkledPoint
from perception.hidden import stands_on_hidden_cloth
from perception.highest import highest_point, highest_points, robust_heights
from perception.histogram import count_colour_histogram
from perception.params import PerceptionParams
from perception.plane import TablePlane, fit_table_plane
from perception.wrinkles import WrinkleMap, frame_wrinkles, wrinkled_points


@dataclass(frozen=True, eq=False)
class AreaView:
    """What is seen in one table area.

    Attributes:
        area: :attr:`Area.LEFT` or :attr:`Area.RIGHT`.
        seen: garments seen, capped: 0, 1, 2, 3, or 4 meaning ">3".
        raw_count: garments seen before capping (``hidden`` included).
        highest: the highest point of the garments counted here (``grasp_mask``),
            None if there is none.
        wrinkled: the most wrinkled point of those garments, None if none.
        other_highest: the next-highest points there, each spaced from the ones
            before (:mod:`perception.other_points`), best first.
        other_wrinkled: the next most wrinkled points, likewise.
        mask: ``(H, W)`` bool, this area's garment pixels.
        cap: the cap of ``seen`` (``seen == cap + 1`` means more than ``cap``).
        grasp_mask: ``(H, W)`` bool, where the grasp points are looked for:
            ``mask`` without the cloth of garments counted in another region
            (one lying mostly on the other area and reaching over the border);
            all of ``mask`` when that leaves nothing (the area counts no
            garment).  None: the same as ``mask``.
        cloth_centre: ``(x, y)`` world metres, the mean of the visible cloth in
            ``grasp_mask`` (where a garment grasped here lies around); None if none.
        hidden: 1 if a garment is counted as lying under the visible cloth (not
            seen: :mod:`perception.hidden`), else 0; part of ``raw_count``.
    """

    area: Area
    seen: int
    raw_count: int
    highest: GraspPoint | None
    wrinkled: WrinkledPoint | None
    mask: NDArray[np.bool_]
    cap: int = 3
    grasp_mask: NDArray[np.bool_] | None = None
    other_highest: tuple[GraspPoint, ...] = ()
    other_wrinkled: tuple[WrinkledPoint, ...] = ()
    cloth_centre: tuple[float, float] | None = None
    hidden: int = 0

    @property
    def seen_label(self) -> str:
        """``"0"`` … ``"3"`` or ``">3"`` (with the default cap)."""
        return count_label(self.seen, self.cap)


@dataclass(frozen=True, eq=False)
class Perception:
    """Everything perceived in one frame.

    Attributes:
        left: the left area.
        right: the right area.
        plane: the table plane used (fitted or known).
        heights: ``(H, W)`` float32, metres above the table plane; NaN = no return.
        labels: ``(H, W)`` int8 :class:`Area` of each pixel.
        garments: ``(H, W)`` bool, garment pixels in either area.
        wrinkles: the wrinkledness map.
        points: the organised points (camera and world frames).
        stray_seen: garments seen outside both areas (on the table around and
            between them), raw: those whose visible cloth lies mostly there;
            the POMDP has no place for them (logged only).
        stray_area_m2: visible cloth outside both areas, m² (every stray
            garment pixel, also those of garments lying mostly on an area).
        stray_mask: ``(H, W)`` bool, the garment pixels outside both areas.
        stray_near: ``(left, right)``: the stray garments nearer the left area
            and those nearer the right one (they add up to ``stray_seen``).
        stray_highest: ``(left, right)``: the highest point of the stray cloth
            nearer each area, None where there is none.
    """

    left: AreaView
    right: AreaView
    plane: TablePlane
    heights: NDArray[np.float32]
    labels: NDArray[np.int8]
    garments: NDArray[np.bool_]
    wrinkles: WrinkleMap
    points: OrganisedPoints
    stray_seen: int
    stray_area_m2: float
    stray_mask: NDArray[np.bool_]
    stray_near: tuple[int, int] = (0, 0)
    stray_highest: tuple[GraspPoint | None, GraspPoint | None] = (None, None)

    @property
    def observation(self) -> tuple[int, int]:
        """``(seen_left, seen_right)``, each in 0..4 (4 = ">3"): the POMDP's observation."""
        return (self.left.seen, self.right.seen)

    def area(self, which: Area) -> AreaView:
        """The view of ``Area.LEFT`` or ``Area.RIGHT``."""
        return self.left if which == Area.LEFT else self.right


@dataclass(frozen=True, eq=False)
class TableCloud:
    """A frame's open3d point cloud in the table frame.

    Attributes:
        cloud: valid pixels; x, y world, z = height above the table plane (m);
            colours RGB in [0, 1].
        pixels: ``(N,)`` flat pixel index of each point.
        areas: ``(N,)`` int8 :class:`Area` of each point.
        plane: the table plane used.
    """

    cloud: o3d.geometry.PointCloud
    pixels: NDArray[np.intp]
    areas: NDArray[np.int8]
    plane: TablePlane


def _rng(params: PerceptionParams, rng: np.random.Generator | None) -> np.random.Generator:
    return rng if rng is not None else np.random.default_rng(params.plane.seed)


def table_cloud(
    frame: Frame, params: PerceptionParams | None = None, rng: np.random.Generator | None = None
) -> TableCloud:
    """Depth + intrinsics + pose → open3d cloud in the table frame, split into areas."""
    p = params or PerceptionParams()
    sample = sample_world_points(frame, p.plane.sample_stride_px)
    plane = fit_table_plane(sample, frame.table, p.plane, _rng(p, rng))
    cloud, flat = table_point_cloud(frame, plane.normal, plane.offset)
    xyz = np.asarray(cloud.points)  # table-frame x, y are world x, y
    areas = xy_labels(xyz[:, 0], xyz[:, 1], frame.table)
    return TableCloud(cloud, flat, areas, plane)


def perceive(
    frame: Frame, params: PerceptionParams | None = None, rng: np.random.Generator | None = None
) -> Perception:
    """Garments seen per area and both grasp points per area, from one RGB-D frame.

    Args:
        frame: the RGB-D frame with its camera and table geometry.
        params: every parameter (default :class:`PerceptionParams()`); ``params.mode``
            picks the count (:data:`perception.params.PerceptionMode`: the project's,
            or the paper's colour histogram); the grasp points are the same in both.
        rng: draws the RANSAC hypotheses; default: seeded from ``params.plane.seed``
            (so the same frame always gives the same answer).
    """
    p = params or PerceptionParams()
    pts = organised_points(frame)
    sample = sample_world_points(frame, p.plane.sample_stride_px)
    plane = fit_table_plane(sample, frame.table, p.plane, _rng(p, rng))
    heights = plane.heights(pts.world)
    labels = area_labels(pts.world, frame.table)
    near = stray_region(pts.world, labels, frame.table, p.foreground.stray_margin_m)
    smoothed = smooth_heights(heights, p.foreground.median_px)
    garments, stray = foreground(heights, labels, near, p.foreground, smoothed)
    wmap = frame_wrinkles(frame, garments, plane.normal, p.wrinkle)
    robust = robust_heights(heights, garments, p.highest)
    cloth = garments | stray
    classes = colour_classes(frame.color, cloth, p.count)
    k = frame.intrinsics
    min_px = min_component_pixels(frame.depth, cloth, k.fx, k.fy, p.count)
    masks = [garments & (labels == area) for area in AREAS]
    sides = stray_by_area(pts.world, stray, frame.table)
    regions = [*masks, *sides]
    if p.mode == "colour-histogram":
        # The paper's count; the homes (where the grasp points are looked for) as in
        # the project's mode: they come before its depth split, which needs no heights.
        _, home = count_regions_with_homes(classes, regions, min_px, p.count)
        left_seen, right_seen, *stray_near = count_colour_histogram(
            classes, regions, min_px, p.count.histogram_value_cuts
        )
    else:
        (left_seen, right_seen, *stray_near), home = count_regions_with_homes(
            split_achromatic(classes, p.count.value_cuts),
            regions,
            min_px,
            p.count,
            heights=smoothed,
            nadir=frame_nadir(frame),
        )
    hidden = [0, 0]
    if p.mode == "project" and p.count.hidden_layers:
        hidden = [
            _hidden(heights, mask, seen, p)
            for mask, seen in zip(masks, (left_seen, right_seen), strict=True)
        ]
    raw_counts = (left_seen + hidden[0], right_seen + hidden[1])
    # An area's grasp points lie on the garments it counts, not on cloth of a garment
    # counted in the other area that reaches over the border; an area counting none
    # offers the cloth it holds (the planner may believe a garment lies there).
    owned = [
        mask & ~counted_elsewhere(home, r, classes.stride, mask.shape)
        for r, mask in enumerate(masks)
    ]
    owned = [own if own.any() else mask for own, mask in zip(owned, masks, strict=True)]
    stray_highest: tuple[GraspPoint | None, GraspPoint | None] = (None, None)
    if stray.any():
        stray_robust = robust_heights(heights, stray, p.highest)
        stray_highest = (
            highest_point(stray_robust, sides[0], heights, pts),
            highest_point(stray_robust, sides[1], heights, pts),
        )
    views = [
        _area_view(area, raw, mask, own, robust, heights, pts, wmap, p, under)
        for area, mask, own, raw, under in zip(AREAS, masks, owned, raw_counts, hidden, strict=True)
    ]
    return Perception(
        left=views[0],
        right=views[1],
        plane=plane,
        heights=heights,
        labels=labels,
        garments=garments,
        wrinkles=wmap,
        points=pts,
        stray_seen=sum(stray_near),
        stray_area_m2=visible_area_m2(frame.depth, stray, k.fx, k.fy),
        stray_mask=stray,
        stray_near=(stray_near[0], stray_near[1]),
        stray_highest=stray_highest,
    )


def _area_view(
    area: Area,
    raw: int,
    mask: NDArray[np.bool_],
    own: NDArray[np.bool_],
    robust: NDArray[np.float32],
    heights: NDArray[np.float32],
    pts: OrganisedPoints,
    wmap: WrinkleMap,
    p: PerceptionParams,
    hidden: int = 0,
) -> AreaView:
    """One area's count and grasp points (``own``: where its grasp points are looked for)."""
    n, spacing = p.other_points.count, p.other_points.spacing_m
    highest = highest_points(robust, own, heights, pts, n, spacing)
    wrinkled = wrinkled_points(wmap, own, heights, pts, p.wrinkle, n, spacing)
    return AreaView(
        area=area,
        seen=cap_count(raw, p.count.cap),
        raw_count=raw,
        highest=highest[0] if highest else None,
        wrinkled=wrinkled[0] if wrinkled else None,
        mask=mask,
        cap=p.count.cap,
        grasp_mask=own,
        other_highest=highest[1:],
        other_wrinkled=wrinkled[1:],
        cloth_centre=_cloth_centre(own, pts),
        hidden=hidden,
    )


def _hidden(
    heights: NDArray[np.float32], mask: NDArray[np.bool_], seen: int, p: PerceptionParams
) -> int:
    """1 if a garment lies hidden under an area's cloth (only where 1 .. ``hidden_max_seen``
    are seen), else 0."""
    c = p.count
    if not 1 <= seen <= c.hidden_max_seen:
        return 0
    return int(stands_on_hidden_cloth(heights, mask, c.hidden_quantile, c.hidden_base_m))


def _cloth_centre(mask: NDArray[np.bool_], pts: OrganisedPoints) -> tuple[float, float] | None:
    """``(x, y)`` world metres: the mean of ``mask``'s valid points; None if it has none."""
    xy = pts.world[mask & pts.valid][:, :2]
    if len(xy) == 0:
        return None
    centre = xy.mean(axis=0, dtype=np.float64)
    return (float(centre[0]), float(centre[1]))
