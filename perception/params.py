"""Parameters of every perception step, with their defaults and what they mean.

Pixel sizes refer to the full-resolution image; the defaults are tuned for a
640×480 Kinect-like camera about 1 m above the table (one pixel ≈ 1.7 mm
there).  Every record is frozen; build a variant with ``dataclasses.replace``.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass, field
from typing import Literal, get_args

from perception.errors import PerceptionInputError


@dataclass(frozen=True)
class PlaneParams:
    """RANSAC fit of the table plane, checked against the known geometry.

    Attributes:
        sample_stride_px: fit on every ``n``-th pixel in each direction.
        search_band_m: only points within this height of the known table top
            take part (keeps the floor and tall piles out).
        inlier_m: a point is on a candidate plane within this distance.
        iterations: RANSAC hypotheses (drawn from the run's Generator).
        score_points: hypotheses are scored on at most this many of the points.
        max_tilt_deg: a fit tilted more than this from the known table normal
            is rejected and the known geometry used instead.
        max_offset_m: likewise for a fit whose height at the image centre
            differs from the known table top by more than this.
        min_inliers: fewer inliers than this → the known geometry is used.
        seed: seeds the RANSAC Generator when ``perceive`` is not given one.
    """

    sample_stride_px: int = 8
    search_band_m: float = 0.03
    inlier_m: float = 0.003
    iterations: int = 64
    score_points: int = 1500
    max_tilt_deg: float = 3.0
    max_offset_m: float = 0.01
    min_inliers: int = 200
    seed: int = 0


@dataclass(frozen=True)
class ForegroundParams:
    """Which pixels belong to garments: those above the table.

    Attributes:
        min_height_m: a pixel is garment if its (median-filtered) height above the
            table plane exceeds this.  Must exceed the depth noise by several σ.
        median_px: median filter on the height image before thresholding (3 or 5).
        open_px: morphological opening of the mask (removes specks this small).
        stray_margin_m: cloth outside both areas is *stray* when it lies inside
            the bounding rectangle of the two areas grown by this margin (so
            also on any strip of table between them).  Keep it inside the
            table top and short of anything standing on the table: the twin's
            3 cm rim stands 2.5 cm outside the areas, so 2 cm (the 5x5 median
            reaches ~4 mm further out at 1 m) keeps the rim out; a real
            table's edge, seen beyond it, would be taken for cloth.
    """

    min_height_m: float = 0.003
    median_px: int = 5
    open_px: int = 3
    stray_margin_m: float = 0.02


@dataclass(frozen=True)
class HighestParams:
    """Highest grasp point.

    Attributes:
        min_filter_px: the height image is min-filtered (grey erosion) with a
            square this wide before the argmax, so a spike narrower than it
            cannot win (default 5: robust to spikes up to 4 px wide).
    """

    min_filter_px: int = 5


@dataclass(frozen=True)
class OtherPointsParams:
    """The further grasp points each detector offers (:mod:`perception.other_points`).

    Attributes:
        count: further points per area and detector (0: only the best).
        spacing_m: each lies at least this far (table xy, metres) from the best
            point and from the others: about half the hand's span (the fingers
            close over ~0.09 m), so a grasp there closes on other cloth.
    """

    count: int = 3
    spacing_m: float = 0.04


@dataclass(frozen=True)
class WrinkleParams:
    """Wrinkledness: entropy of surface-normal orientations in a window.

    Normals come from the organised depth image (smoothed, then finite
    differences of the back-projected points), computed at ``1/stride``
    resolution.  Each normal falls in one bin: a *flat* bin for inclinations
    below ``inclination_edges_deg[1]`` (where the azimuth is only noise), and
    ``azimuth_bins`` azimuth sectors for each further inclination ring.  The
    score is the Shannon entropy of the bin histogram over the garment pixels
    in a square window, divided by ``log(n_bins)`` so it lies in [0, 1].

    Attributes:
        window_px: side of the square window (full-resolution pixels).
        inclination_edges_deg: ring edges from 0 to 90 degrees, increasing.
        azimuth_bins: sectors per inclination ring above the flat one.
        depth_sigma_px: Gaussian smoothing of depth before the normals
            (full-resolution pixels; applied on the stride grid).
        depth_median_px: median filter of depth on the stride grid, before the
            Gaussian (kills single-pixel spikes): 1 (off), 3 or 5.
        map_sigma_px: Gaussian smoothing of the entropy map.
        stride: normals and histograms at this subsampling (1 or 2).
        edge_px: only garment pixels at least this far inside the garment mask
            enter the histograms: the depth step at a garment's edge, once
            smoothed, gives steep false normals about this far in.
        min_fill: a window whose histogram holds fewer than this fraction of its
            pixels scores 0 (too few normals for an entropy).
        border_px: the maximum is taken this far inside the garment mask.
    """

    window_px: int = 21
    inclination_edges_deg: tuple[float, ...] = (0.0, 10.0, 30.0, 50.0, 90.0)
    azimuth_bins: int = 8
    depth_sigma_px: float = 2.0
    depth_median_px: int = 3
    map_sigma_px: float = 3.0
    stride: int = 2
    edge_px: int = 8
    min_fill: float = 0.25
    border_px: int = 12

    @property
    def n_bins(self) -> int:
        """Flat bin plus ``azimuth_bins`` per further inclination ring."""
        return 1 + (len(self.inclination_edges_deg) - 2) * self.azimuth_bins


@dataclass(frozen=True)
class CountParams:
    """Garments seen per area: colour classes, then connected components.

    Attributes:
        stride: work at this subsampling of the image (speed).
        min_saturation: HSV saturation (0-255) below which a pixel is
            achromatic (grey, white, black garments form one class).
        min_value: HSV value (0-255) below which a pixel is achromatic too.
        hue_smooth_bins: circular box smoothing of the 180-bin hue histogram.
        valley_ratio: neighbouring hue peaks are one class unless the
            histogram between them drops below this fraction of the lower one.
        min_class_fraction: a hue class must hold this fraction of the
            garment pixels to be kept (the rest is ignored as noise).
        min_area_m2: a connected component smaller than this (on the table)
            is not a garment.
        open_px: morphological opening of each class mask (full-res pixels):
            it says where a class is; the class's own pixels within this
            distance of what it kept count as seen too, so a strip of a garment
            a few pixels wide keeps its area.
        cap: counts above this are reported as ``cap + 1`` (meaning ">cap").
        depth_split: also split the colour units by depth steps
            (:mod:`perception.layers`), so same-coloured garments lying on
            each other count apart.
        step_m: least height step (metres) of one garment's edge lying on
            another; also the most a level contact may differ.  The twin's
            layers are 12 mm apart, a real cloth 1-3 mm; 4 mm is ≥ 8 σ of the
            5×5-median height noise of a Kinect at 1 m.
        step_sharpness: least ratio of a step to the sum of the two height
            differences beside it along the same axis (the wrinkle guard: a
            plane of any slope gives 0.5, a fold's kink or crest at most 1, a
            step on a flat garment ≫ 1).
        min_fragment_m2: a piece smaller than this (on the table) cannot
            keep two pieces apart (slivers along a step are not evidence).
        min_split_area_m2: a garment the depth split cuts from a colour
            garment counts on its own only with at least this much seen (the
            folds of one crumpled garment lie on each other in pieces of
            15-25 cm²); a colour garment none of whose pieces reach it counts
            once if it shows ``min_area_m2``.
        colour_join: with the depth split, join pieces of two colours that
            meet along a long boundary with no step across it (one garment's
            two colours: stripes, a collar, a pocket, a print;
            :func:`perception.layers.colour_joins`).
        join_min_m: least length (metres) of such a level boundary.
        join_share: least share of the smaller piece's perimeter the level
            boundary must make up (an enclosed blob ≈ 1, a stripe ≈ 0.8, a
            collar's band ≈ 0.4).
        join_level: least share of the two pieces' shared boundary that is
            level (the rest stepped: one lying on the other).
        histogram_value_cuts: the colour histogram's (``colour-histogram`` mode only)
            achromatic bins: HSV value (0-255) cuts, increasing; empty: one
            achromatic class, as the project's count has.  The default ``(65,
            155)``: black below 65, grey below 155, white above, each cut half-way
            between what the laundry world's Kinect shows of them (1st-99th
            percentile of a lone plain garment's pixels, 12 piles: black 17-33,
            grey 99-139, white 175-247).  Chosen on the 140 partially occluded
            laundry piles of ``bench counting --world laundry --seed 1``
            (docs/perception.md, *Counting laundry*): Table II's cells more than 10
            points from the paper's, 8 with one achromatic class, 3 with these cuts
            (the rows for three and for more than three then match).
        value_cuts: (``project`` mode only) the achromatic class split by HSV value
            (0-255) cuts, increasing (:func:`perception.garments.split_achromatic`),
            so a black, a grey and a white garment lying together count apart; empty:
            one achromatic class.
        max_colours: with ``colour_join``, pieces of one colour in one pile
            that no step keeps apart are one garment only if together they
            show at most this many colour classes (a garment has a base
            colour and at most one accent).
        hidden_layers: (``project`` mode only) add one to an area's count when its
            visible cloth stands high enough to hide a garment (:mod:`perception.hidden`).
            Off, and no world turns it on: its heights are the laundry world's (its
            Kinect's depth levels, its cloth), and there, in episodes, it counted heaps
            the robot had dropped many times as more than they held
            (docs/perception.md, *Hidden garments*).
        hidden_quantile: the share of the area's cloth pixels whose height is read.
        hidden_base_m: at most this high (metres), no garment is hidden.
        hidden_max_seen: only where 1 .. this many garments are seen (more seen: the
            pile is no longer told from a heap by its height).
    """

    stride: int = 2
    min_saturation: int = 60
    min_value: int = 40
    hue_smooth_bins: int = 5
    valley_ratio: float = 0.5
    min_class_fraction: float = 0.01
    min_area_m2: float = 0.001
    open_px: int = 5
    cap: int = 3
    depth_split: bool = True
    step_m: float = 0.004
    step_sharpness: float = 1.25
    min_fragment_m2: float = 0.0005
    min_split_area_m2: float = 0.003
    colour_join: bool = True
    join_min_m: float = 0.015
    join_share: float = 0.3
    join_level: float = 0.8
    max_colours: int = 2
    histogram_value_cuts: tuple[int, ...] = (65, 155)
    value_cuts: tuple[int, ...] = (65, 155)
    hidden_layers: bool = False
    hidden_quantile: float = 0.4
    hidden_base_m: float = 0.011
    hidden_max_seen: int = 2


#: How garments are counted per area (:attr:`PerceptionParams.mode`):
#:
#: - ``project``: this project's count (:mod:`perception.garments`): colour classes
#:   per connected pile, one count per garment across borders, and the depth split
#:   (:mod:`perception.layers`).
#: - ``colour-histogram``: the paper's "simple colour histogram algorithm"
#:   (:mod:`perception.histogram`): an area counts the colour classes that cover
#:   ``CountParams.min_area_m2`` in it; no piles, no depth, no borders.
PerceptionMode = Literal["project", "colour-histogram"]
#: The modes, the default first.
PERCEPTION_MODES: tuple[PerceptionMode, ...] = get_args(PerceptionMode)


@dataclass(frozen=True)
class PerceptionParams:
    """All perception parameters; ``PerceptionParams()`` is the documented default.

    Attributes:
        mode: how garments are counted (:data:`PerceptionMode`); the grasp points
            are found the same way in every mode.
    """

    plane: PlaneParams = field(default_factory=PlaneParams)
    foreground: ForegroundParams = field(default_factory=ForegroundParams)
    highest: HighestParams = field(default_factory=HighestParams)
    other_points: OtherPointsParams = field(default_factory=OtherPointsParams)
    wrinkle: WrinkleParams = field(default_factory=WrinkleParams)
    count: CountParams = field(default_factory=CountParams)
    mode: PerceptionMode = "project"

    def __post_init__(self) -> None:
        for name in ("histogram_value_cuts", "value_cuts"):
            cuts = getattr(self.count, name)
            if any(not 0 < c < 256 for c in cuts) or any(
                b <= a for a, b in itertools.pairwise(cuts)
            ):
                raise PerceptionInputError(
                    f"params: count.{name}: expected increasing values in 1..255, found {cuts}"
                )
        c = self.count
        if not 0.0 < c.hidden_quantile < 1.0 or c.hidden_base_m < 0.0 or c.hidden_max_seen < 1:
            raise PerceptionInputError(
                "params: count.hidden_*: expected a quantile in (0, 1), a base >= 0 m and a "
                f"max seen >= 1, found {c.hidden_quantile}, {c.hidden_base_m}, {c.hidden_max_seen}"
            )
        if self.mode not in PERCEPTION_MODES:
            raise PerceptionInputError(
                f"params: mode: expected {' or '.join(PERCEPTION_MODES)}, found {self.mode!r}"
            )
        w = self.wrinkle
        edges = w.inclination_edges_deg
        if len(edges) < 3 or edges[0] != 0.0 or edges[-1] != 90.0:
            raise PerceptionInputError(
                "params: wrinkle.inclination_edges_deg: expected 0, ..., 90 with at least "
                f"3 edges, found {edges}"
            )
        if any(b <= a for a, b in itertools.pairwise(edges)):
            raise PerceptionInputError(
                f"params: wrinkle.inclination_edges_deg: expected increasing, found {edges}"
            )
        if w.stride not in (1, 2) or self.count.stride not in (1, 2, 4):
            raise PerceptionInputError(
                "params: stride: expected wrinkle.stride in {1, 2} and count.stride in "
                f"{{1, 2, 4}}, found {w.stride}, {self.count.stride}"
            )
        if w.window_px < 3 or w.azimuth_bins < 1:
            raise PerceptionInputError(
                f"params: wrinkle: expected window_px >= 3 and azimuth_bins >= 1, found "
                f"{w.window_px}, {w.azimuth_bins}"
            )
        for name, k in (
            ("foreground.median_px", self.foreground.median_px),
            ("wrinkle.depth_median_px", w.depth_median_px),
        ):
            if k not in (1, 3, 5):
                raise PerceptionInputError(f"params: {name}: expected 1, 3 or 5, found {k}")
        if not self.foreground.stray_margin_m >= 0.0:
            raise PerceptionInputError(
                "params: foreground.stray_margin_m: expected >= 0, found "
                f"{self.foreground.stray_margin_m}"
            )
        if self.highest.min_filter_px < 1:
            raise PerceptionInputError(
                f"params: highest.min_filter_px: expected >= 1, found {self.highest.min_filter_px}"
            )
