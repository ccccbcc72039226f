"""``clothsep bench perception``: median timings on a synthetic 640×480 frame.

The frame is :func:`perception.synthetic.demo_frame` (2 garments left, 4 right,
1 mm depth noise), rendered once; each figure is the median over ``repeats``
runs of one step, with its inputs computed beforehand.  The wrinkledness is
computed only around the garments (their bounding box plus the window
margin), so it is also timed with the whole table taken as garment (the
worst case).  The garment count is timed as ``perceive`` runs it (foreground,
colour classes, the depth split) and without the depth split (the colour
count alone).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from statistics import median
from typing import Any

import numpy as np

from perception.areas import (
    Area,
    area_labels,
    foreground,
    garment_mask,
    smooth_heights,
    stray_region,
)
from perception.cloud import organised_points, sample_world_points
from perception.garments import (
    colour_classes,
    count_regions,
    frame_nadir,
    min_component_pixels,
    split_achromatic,
)
from perception.highest import highest_point, robust_heights
from perception.params import PerceptionParams
from perception.perceive import perceive, table_cloud
from perception.plane import fit_table_plane
from perception.synthetic import demo_frame
from perception.wrinkles import frame_wrinkles, most_wrinkled


def _median_ms(fn: Callable[[], object], repeats: int) -> float:
    fn()  # warm-up (imports, first-touch allocations)
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return 1000.0 * median(times)


def run(repeats: int) -> dict[str, Any]:
    """Median milliseconds of each perception step (see the module doc)."""
    params = PerceptionParams()
    frame = demo_frame(np.random.default_rng(0), garments_left=2, garments_right=4)
    pts = organised_points(frame)
    sample = sample_world_points(frame, params.plane.sample_stride_px)
    plane = fit_table_plane(sample, frame.table, params.plane, np.random.default_rng(0))
    heights = plane.heights(pts.world)
    labels = area_labels(pts.world, frame.table)
    garments = garment_mask(heights, labels, params.foreground)
    masks = [garments & (labels == a) for a in (Area.LEFT, Area.RIGHT)]

    def cloud() -> object:
        return table_cloud(frame, params)

    def wrinkles() -> object:
        wmap = frame_wrinkles(frame, garments, plane.normal, params.wrinkle)
        return [most_wrinkled(wmap, m, heights, pts, params.wrinkle) for m in masks]

    everything = labels != Area.OFF  # worst case: the whole table is garment

    def wrinkles_whole_table() -> object:
        wmap = frame_wrinkles(frame, everything, plane.normal, params.wrinkle)
        return most_wrinkled(wmap, everything, heights, pts, params.wrinkle)

    def highest() -> object:
        robust = robust_heights(heights, garments, params.highest)
        return [highest_point(robust, m, heights, pts) for m in masks]

    def seen(depth_split: bool = True) -> object:
        near = stray_region(pts.world, labels, frame.table, params.foreground.stray_margin_m)
        smoothed = smooth_heights(heights, params.foreground.median_px)
        g, stray = foreground(heights, labels, near, params.foreground, smoothed)
        classes = split_achromatic(
            colour_classes(frame.color, g | stray, params.count), params.count.value_cuts
        )
        k = frame.intrinsics
        min_px = min_component_pixels(frame.depth, g | stray, k.fx, k.fy, params.count)
        regions = [g & (labels == a) for a in (Area.LEFT, Area.RIGHT)]
        depth = smoothed if depth_split else None
        return count_regions(
            classes,
            [*regions, stray],
            min_px,
            params.count,
            heights=depth,
            nadir=frame_nadir(frame),
        )

    return {
        "frame": f"{frame.shape[1]}x{frame.shape[0]} synthetic, 2 + 4 garments",
        "repeats": repeats,
        "depth_to_point_cloud_ms_median": _median_ms(cloud, repeats),
        "wrinkle_map_and_max_ms_median": _median_ms(wrinkles, repeats),
        "wrinkle_map_and_max_whole_table_ms_median": _median_ms(wrinkles_whole_table, repeats),
        "highest_point_ms_median": _median_ms(highest, repeats),
        "garments_seen_ms_median": _median_ms(seen, repeats),
        "garments_seen_colour_only_ms_median": _median_ms(lambda: seen(False), repeats),
        "perceive_total_ms_median": _median_ms(lambda: perceive(frame, params), repeats),
    }
