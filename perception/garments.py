"""Garments seen per area: piles (connected components), then colour classes in each pile.

The paper counts garments with "a simple colour histogram algorithm"; this is
one.  Garment pixels (above the table, :mod:`perception.areas`) are split
into colour classes: one *achromatic* class (low saturation or dark: white,
grey, black garments) and one class per peak of the circular hue histogram
(each hue bin joins the peak it climbs to; peaks with a shallow valley
between them merge).  The garment pixels of each region (the left area, the
right area, and the *stray* cloth on the table outside both) fall into piles
(connected components); a *unit* is the pixels of one colour class in one
pile (each class mask opened first, to drop boundary specks, and then
given back its own pixels next to what the opening kept).  Units of the
same class in different regions that touch (within 2 grid pixels) are parts
of one garment lying across a border, or across the strip of table between
the areas; a garment counts once if its units hold at least ``min_area_m2``
of visible pixels together, in the region holding most of them
(:func:`count_regions`).  So a garment seen in several pieces (cut by
another lying across it, or a corner poking through another) counts once,
separate garments of the same colour count separately when they lie apart,
and a garment wholly inside one area counts as the per-area rule
(:func:`count_garments`) counts it.

What this gets wrong (the POMDP's observation table absorbs it once
calibrated in the twin):

- two garments of the same colour class in one pile (touching, overlapping,
  or both touching a third) count as one by colour alone; with the depth
  image (``heights`` of :func:`count_regions`, :mod:`perception.layers`)
  those lying on each other with a step of at least ``step_m`` count apart,
  while side by side at one level they still count as one, also across the
  border between the areas (once, in the area where more of them is seen);
- a garment fully hidden under others is not seen at all; one whose visible
  part is smaller than ``min_area_m2`` is not counted;
- a garment across the border counts where most of its *visible* cloth
  lies, which need not be where most of the garment lies (one partly
  covered by another);
- cloth outside both areas is looked at only within
  ``ForegroundParams.stray_margin_m`` of their bounding rectangle; beyond
  it, it is ignored;
- a garment of two colours (stripes, a collar, a pocket, a print) counts once
  when depth is used: pieces of two colours meeting level along a long boundary
  are one cloth (:func:`perception.layers.colour_joins`); without depth it counts
  once per colour; and two garments of different colours lying side by side at
  one level, touching along a long edge, count as one (rare in a pile: piles
  overlap, and overlapping garments meet at a step);
- strong shading can push a dark, weakly saturated garment into the
  achromatic class.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import cv2
import numpy as np
from numpy.typing import NDArray

from perception.frame import Frame
from perception.layers import (
    boundaries,
    colour_joins,
    contacts,
    fragments,
    garment_groups,
    nadir_pixel,
    step_edges,
)
from perception.params import CountParams

#: Class label of achromatic pixels in :attr:`ColourClasses.labels`.
ACHROMATIC = 0


@dataclass(frozen=True, eq=False)
class ColourClasses:
    """Colour class of every garment pixel, on the ``stride`` grid.

    Attributes:
        labels: ``(h, w)`` int16: −1 not a garment pixel (or an unkept hue),
            0 achromatic, ``k ≥ 1`` the k-th hue class.
        hue_peaks: OpenCV hue (0-179) of each hue class's peak, class k at ``k − 1``.
        stride: full-resolution pixels per grid step.
        value: ``(h, w)`` uint8 HSV value (0-255) of every garment pixel (0 elsewhere;
            None when not known): how light an achromatic pixel is.
        value_bands: achromatic pixels darker than the lightest band's cut
            (:func:`split_achromatic`) carry labels ``len(hue_peaks) + 1 + band``,
            band 0 the darkest; 0: one achromatic class.
    """

    labels: NDArray[np.int16]
    hue_peaks: tuple[int, ...]
    stride: int
    value: NDArray[np.uint8] | None = None
    value_bands: int = 0

    @property
    def n_classes(self) -> int:
        """Class labels in use: achromatic, one per hue, one per darker value band."""
        return len(self.hue_peaks) + 1 + self.value_bands


def _hill_climb(hist: NDArray[np.float64]) -> NDArray[np.intp]:
    """For each bin of a circular histogram, the local maximum it climbs to.

    Ties are broken towards the higher bin index (a tiny tilt), so a plateau
    climbs to one end instead of splitting into several peaks.
    """
    n = hist.size
    tilted = hist + 1e-9 * np.arange(n)
    idx = np.arange(n)
    left, right = (idx - 1) % n, (idx + 1) % n
    best = np.where(tilted[left] > tilted[right], left, right)
    up = np.where(tilted[best] > tilted, best, idx)
    for _ in range(n):
        nxt = up[up]
        if np.array_equal(nxt, up):
            break
        up = nxt
    return up


def _merge_shallow(hist: NDArray[np.float64], peaks: list[int], ratio: float) -> dict[int, int]:
    """Map each peak to a representative, merging neighbours whose valley is shallow.

    Two circularly adjacent peaks are one class if the histogram between them
    never drops below ``ratio`` times the lower peak.
    """
    n = hist.size
    rep = {p: p for p in peaks}

    def find(p: int) -> int:
        while rep[p] != p:
            p = rep[p]
        return p

    if len(peaks) < 2:
        return rep
    order = sorted(peaks)
    for a, b in zip(order, [*order[1:], order[0]], strict=True):
        arc = np.arange(a, a + ((b - a) % n or n) + 1) % n
        if hist[arc].min() >= ratio * min(hist[a], hist[b]):
            ra, rb = find(a), find(b)
            if ra != rb:
                keep, drop = (ra, rb) if hist[ra] >= hist[rb] else (rb, ra)
                rep[drop] = keep
    return {p: find(p) for p in peaks}


def colour_classes(
    color: NDArray[np.uint8], garments: NDArray[np.bool_], params: CountParams
) -> ColourClasses:
    """Split the garment pixels of ``color`` ``(H, W, 3)`` RGB into colour classes.

    Only the garment pixels of the ``stride`` grid are converted to HSV (a
    per-pixel conversion, gathered by flat index).
    """
    s = params.stride
    g = garments[::s, ::s]
    labels = np.full(g.shape, -1, dtype=np.int16)
    at = np.flatnonzero(g)  # flat index on the grid
    if at.size == 0:
        return ColourClasses(labels, (), s)
    rows, cols = np.divmod(at, g.shape[1])
    rgb = color.reshape(-1, 3)[rows * (s * color.shape[1]) + cols * s]
    hsv = cv2.cvtColor(rgb[:, None, :], cv2.COLOR_RGB2HSV)[:, 0, :]
    hue, sat, val = hsv[:, 0], hsv[:, 1], hsv[:, 2]
    value = np.zeros(g.shape, dtype=np.uint8)
    value.ravel()[at] = val
    chroma = (sat >= params.min_saturation) & (val >= params.min_value)
    flat = labels.ravel()
    flat[at[~chroma]] = ACHROMATIC
    total = at.size
    if not chroma.any():
        return ColourClasses(labels, (), s, value)
    hist = np.bincount(hue[chroma], minlength=180).astype(np.float64)[:180]
    k = params.hue_smooth_bins
    if k > 1:
        padded = np.concatenate([hist[-k:], hist, hist[:k]])
        hist = np.convolve(padded, np.ones(k) / k, mode="same")[k:-k]
    peak_of = _hill_climb(hist)
    peaks = [int(p) for p in np.unique(peak_of) if hist[p] > 0]
    rep = _merge_shallow(hist, peaks, params.valley_ratio)
    rep_of = np.full(hist.size, -1, dtype=np.int64)
    rep_of[list(rep)] = list(rep.values())
    class_of = rep_of[peak_of]
    reps = sorted(set(rep.values()))
    lut = np.full(180, -1, dtype=np.int16)
    kept: list[int] = []
    for r in reps:
        bins = class_of == r
        if hist[bins].sum() >= params.min_class_fraction * total:
            kept.append(r)
            lut[bins] = len(kept)
    flat[at[chroma]] = lut[hue[chroma]]
    return ColourClasses(labels, tuple(kept), s, value)


def split_achromatic(classes: ColourClasses, value_cuts: Sequence[int]) -> ColourClasses:
    """The achromatic class split by HSV value: black, grey, white garments apart.

    ``value_cuts`` (increasing, 0-255, ``CountParams.value_cuts``): an achromatic
    pixel darker than ``value_cuts[i]`` (and not darker than the cut before) gets
    the label of band ``i``, ``len(hue_peaks) + 1 + i``; the lightest keep
    :data:`ACHROMATIC`.  No cuts, or no values known: ``classes`` unchanged.
    """
    if not value_cuts or classes.value is None:
        return classes
    band = np.searchsorted(np.asarray(value_cuts), classes.value, side="right")
    darker = (classes.labels == ACHROMATIC) & (band < len(value_cuts))
    first = len(classes.hue_peaks) + 1
    labels = np.where(darker, first + band, classes.labels).astype(np.int16)
    return ColourClasses(labels, classes.hue_peaks, classes.stride, classes.value, len(value_cuts))


def _units(
    classes: ColourClasses, region: NDArray[np.bool_], params: CountParams
) -> tuple[NDArray[np.int32], int, tuple[int, int, int, int]]:
    """Cloth *units* of one region: the pixels of one colour class in one of its piles.

    Args:
        classes: colour classes on the ``stride`` grid.
        region: ``(h, w)`` bool on the ``stride`` grid: this region's garment pixels.
        params: ``open_px`` (each class mask is opened, to drop boundary specks;
            the class's pixels within ``open_px`` of what the opening kept are
            kept too).

    Returns:
        ``(h, w)`` int32 unit of each kept pixel, ``pile * n_classes + class``
        (piles numbered from 1), −1 elsewhere; the number of unit ids
        (``n_piles * n_classes``, pile 0 being the background); and the box
        ``(r0, r1, c0, c1)`` outside which there is no unit.
    """
    n_cls = classes.n_classes
    unit = np.full(region.shape, -1, dtype=np.int32)
    inside_all = np.ascontiguousarray(region, dtype=bool)
    x, y, w, h = cv2.boundingRect(inside_all.view(np.uint8))
    if w == 0:
        return unit, n_cls, (0, 0, 0, 0)
    # Work on the bounding box (plus a pixel, so borders stay borders).
    r0, r1 = max(y - 1, 0), min(y + h + 1, region.shape[0])
    c0, c1 = max(x - 1, 0), min(x + w + 1, region.shape[1])
    inside = inside_all[r0:r1, c0:c1]
    labels = np.where(inside, classes.labels[r0:r1, c0:c1], np.int16(-1))
    open_k = max(1, round(params.open_px / classes.stride))
    kernel = np.ones((open_k, open_k), np.uint8)
    reach = np.ones((2 * open_k + 1, 2 * open_k + 1), np.uint8)
    cleaned = np.full(labels.shape, -1, dtype=np.int32)
    for cls in range(n_cls):
        mask = labels == cls
        bx, by, bw, bh = cv2.boundingRect(mask.view(np.uint8))
        if bw == 0:
            continue
        if open_k > 1:
            # The opening on the class's box grown by the kernel: the same as on
            # the whole box (nothing to erode or to dilate into beyond it).
            y0, y1, x0, x1 = (
                max(by - open_k, 0),
                by + bh + open_k,
                max(bx - open_k, 0),
                bx + bw + open_k,
            )
            part = mask[y0:y1, x0:x1].view(np.uint8)
            opened = cv2.morphologyEx(part, cv2.MORPH_OPEN, kernel)
            # The opening says where the class is; its own pixels next to what the
            # opening kept are seen cloth too (a strip a few pixels wide, the edge
            # of a garment peeping out from under another, loses them all to the
            # opening otherwise).
            near = cv2.dilate(opened, reach).astype(bool)
            cleaned[y0:y1, x0:x1][near & part.astype(bool)] = cls
        else:
            cleaned[mask] = cls
    n_piles, pile = cv2.connectedComponents(inside.view(np.uint8), connectivity=8)
    # An even opening kernel shifts a mask by up to a pixel (OpenCV does not
    # reflect it for the dilation), so a kept pixel can fall outside the region
    # (pile 0): it is dropped, as the count always did.
    unit[r0:r1, c0:c1] = np.where((cleaned >= 0) & (pile > 0), pile * n_cls + cleaned, -1)
    return unit, n_piles * n_cls, (r0, r1, c0, c1)


def count_garments(
    classes: ColourClasses, area_mask: NDArray[np.bool_], min_pixels: float, params: CountParams
) -> int:
    """Garments seen in ``area_mask`` alone: Σ over its piles of the colour classes present in each.

    A *pile* is a connected component of the area's garment pixels; a colour
    class is present in a pile if its pixels there (each class mask opened
    first, to drop boundary specks, its pixels next to what it kept given back)
    number at least ``min_pixels``.
    ``area_mask`` is full resolution; ``min_pixels`` is on the ``stride`` grid.
    A garment reaching beyond the mask counts by its part inside it; see
    :func:`count_regions` for one count per garment over several regions.
    """
    return count_regions(classes, (area_mask,), min_pixels, params)[0]


#: Units of one class in different regions are parts of one garment when they
#: come this close (grid pixels, Chebyshev): the class masks are opened with an
#: even kernel, which OpenCV does not reflect, so each region's mask may lose
#: the row or column along a border: a gap of one pixel.
_LINK_REACH = 2
_OFFSETS = tuple(
    (dy, dx)
    for dy in range(-_LINK_REACH, _LINK_REACH + 1)
    for dx in range(-_LINK_REACH, _LINK_REACH + 1)
    if (dy, dx) != (0, 0)
)


def _cross_links(
    unit: NDArray[np.int32], region: NDArray[np.int8], n_cls: int
) -> NDArray[np.int64]:
    """``(E, 2)`` distinct pairs of units of one colour class in different regions that touch.

    *Touch*: pixels at most ``_LINK_REACH`` apart.  ``unit`` and ``region``
    are ``(h, w)`` (−1: none).  Only pixels with such a neighbour in another
    region are looked at (a band along the borders), and only their
    neighbours in another region: the units of one region are
    never joined, so a region alone counts as :func:`count_garments` does.
    """
    h, w = unit.shape
    border = np.zeros((h, w), dtype=bool)
    ring = np.ones((2 * _LINK_REACH + 1,) * 2, np.uint8)
    for r in range(int(region.max()) + 1):
        near = cv2.dilate((region == r).astype(np.uint8), ring).astype(bool)
        border |= near & (region >= 0) & (region != r)
    rows, cols = np.nonzero(border)
    if rows.size == 0:
        return np.zeros((0, 2), dtype=np.int64)
    own, own_region = unit[rows, cols], region[rows, cols]
    pairs = []
    for dy, dx in _OFFSETS:
        at = (np.clip(rows + dy, 0, h - 1), np.clip(cols + dx, 0, w - 1))
        other = unit[at]
        touch = (
            (own >= 0) & (other >= 0) & (region[at] != own_region) & (other % n_cls == own % n_cls)
        )
        if touch.any():
            pairs.append(np.stack([own[touch], other[touch]], axis=1).astype(np.int64))
    if not pairs:
        return np.zeros((0, 2), dtype=np.int64)
    return np.unique(np.sort(np.concatenate(pairs), axis=1), axis=0)


def _garment_of(n_units: int, links: NDArray[np.int64]) -> NDArray[np.intp]:
    """``(n_units,)`` one representative unit per group of linked units (union-find).

    The loops run over the links and the units in them (a few per garment
    lying across a border), never over pixels.
    """
    root = np.arange(n_units, dtype=np.intp)

    def find(u: int) -> int:
        while root[u] != u:
            u = int(root[u])
        return u

    for a, b in links:
        ra, rb = find(int(a)), find(int(b))
        if ra != rb:
            root[max(ra, rb)] = min(ra, rb)
    for u in np.unique(links):
        root[u] = find(int(u))
    return root


def count_regions(
    classes: ColourClasses,
    regions: Sequence[NDArray[np.bool_]],
    min_pixels: float,
    params: CountParams,
    heights: NDArray[np.float32] | None = None,
    nadir: tuple[float, float] | None = None,
) -> tuple[int, ...]:
    """Garments seen in each region: the counts of :func:`count_regions_with_homes`."""
    return count_regions_with_homes(classes, regions, min_pixels, params, heights, nadir)[0]


def count_regions_with_homes(
    classes: ColourClasses,
    regions: Sequence[NDArray[np.bool_]],
    min_pixels: float,
    params: CountParams,
    heights: NDArray[np.float32] | None = None,
    nadir: tuple[float, float] | None = None,
) -> tuple[tuple[int, ...], NDArray[np.int8]]:
    """Garments seen in each region, each garment counted once, where most of it is seen.

    In each region (full-resolution ``(H, W)`` bool masks of garment pixels,
    disjoint) a *unit* is the pixels of one colour class in one pile (a
    connected component of the region's garment pixels), as in
    :func:`count_garments`.  Units of the same class in different regions
    whose pixels touch are parts of one garment crossing a border (or a strip
    between the areas, when it is one of the regions).  A garment counts if
    its units hold at least ``min_pixels`` (``stride`` grid) together, and
    only in the region holding most of them (the first on a tie).  A garment
    wholly inside one region counts exactly as :func:`count_garments` counts it.

    With ``heights`` (``(H, W)`` float32, metres above the table, median
    filtered, full resolution) and ``params.depth_split``, depth splits the
    units further (:mod:`perception.layers`): pieces of one colour separated
    by a step of at least ``params.step_m`` (one lying on the other) are
    different garments; pieces joined across a border must lie at one level.
    ``nadir``: ``(row, col)`` full-resolution pixel below the camera
    (:func:`perception.layers.nadir_pixel`), for the step test.

    Returns:
        ``(len(regions),)`` raw counts, and the *home* of every cloth pixel:
        ``(h, w)`` int8 on the ``stride`` grid, the region holding most of the
        visible cloth of the (colour) garment the pixel belongs to — the region
        it counts in — or −1 where no unit lies.  Cloth of a garment that lies
        mostly on the left area but reaches over the border has home 0 (left)
        also where it lies on the right area.
    """
    if not regions:
        return (), np.full(classes.labels.shape, -1, dtype=np.int8)
    s = classes.stride
    n_cls = classes.n_classes
    unit = np.full(classes.labels.shape, -1, dtype=np.int32)
    region = np.full(classes.labels.shape, -1, dtype=np.int8)
    region_of: list[NDArray[np.intp]] = []
    base = 0
    for r, mask in enumerate(regions):
        local, n_ids, (r0, r1, c0, c1) = _units(classes, mask[::s, ::s], params)
        part = local[r0:r1, c0:c1]
        kept = part >= 0
        # base is a multiple of n_cls: class = id % n_cls
        unit[r0:r1, c0:c1][kept] = part[kept] + base
        region[r0:r1, c0:c1][kept] = r
        region_of.append(np.full(n_ids, r, dtype=np.intp))
        base += n_ids
    n_reg = len(regions)
    sizes = np.bincount(unit[unit >= 0], minlength=base)
    garment = _garment_of(base, _cross_links(unit, region, n_cls))
    per = (
        np.bincount(
            garment * n_reg + np.concatenate(region_of), weights=sizes, minlength=base * n_reg
        )
        .reshape(base, n_reg)
        .astype(np.float64)
    )
    # per's rows are the garments' root units: argmax is the region counting each
    unit_home = np.argmax(per, axis=1).astype(np.int8)[garment]
    home = np.where(unit >= 0, unit_home[np.maximum(unit, 0)], np.int8(-1)).astype(np.int8)
    if heights is not None and params.depth_split:
        grid_nadir = None if nadir is None else (nadir[0] / s, nadir[1] / s)
        depth_per, members = _per_depth_garment(
            unit, region, garment, n_reg, n_cls, heights[::s, ::s], min_pixels, params, grid_nadir
        )
        split_pixels = min_pixels * params.min_split_area_m2 / params.min_area_m2
        per = _keep_colour_garments(depth_per, members, garment, per, min_pixels, split_pixels)
    return _counted(per, min_pixels, n_reg), home


#: Grid pixels of unit-less cloth next to another region's garment that go with it
#: (at least the class opening's reach, ``open_px`` / ``stride`` rounded, + 1).
_ELSEWHERE_REACH = 4


def counted_elsewhere(
    home: NDArray[np.int8], region: int, stride: int, shape: tuple[int, int]
) -> NDArray[np.bool_]:
    """``(H, W)`` bool: the pixels whose cloth counts in a region other than ``region``.

    ``home`` is :func:`count_regions_with_homes`'s ``(h, w)`` grid (``stride``
    full-resolution pixels per step); each grid cell stands for the
    ``stride`` × ``stride`` block of pixels it samples the top-left of.  Cloth
    in no unit (the rim a class's opening took, −1 in ``home``) within
    ``_ELSEWHERE_REACH`` grid pixels of such cloth counts with it.
    """
    elsewhere = ((home >= 0) & (home != region)).astype(np.uint8)
    reach = np.ones((2 * _ELSEWHERE_REACH + 1,) * 2, np.uint8)
    elsewhere = cv2.dilate(elsewhere, reach) & (home < 0).astype(np.uint8) | elsewhere
    full = cv2.resize(elsewhere, None, fx=stride, fy=stride, interpolation=cv2.INTER_NEAREST)
    out = np.zeros(shape, dtype=bool)
    rows, cols = min(shape[0], full.shape[0]), min(shape[1], full.shape[1])
    out[:rows, :cols] = full[:rows, :cols].astype(bool)
    return out


def _keep_colour_garments(
    depth_per: NDArray[np.float64],
    members: NDArray[np.intp],
    garment: NDArray[np.intp],
    colour_per: NDArray[np.float64],
    min_pixels: float,
    split_pixels: float,
) -> NDArray[np.float64]:
    """The depth-split garments of at least ``split_pixels``, plus every colour garment
    of at least ``min_pixels`` none of whose pieces reached that.

    Depth can only add garments to what colour sees: a crumpled garment whose
    folds lie on each other splits into pieces each below ``min_pixels``, and
    without this rule it would count zero times although its colour shows
    ``min_pixels`` and more (seen: a lone garment crumpled on the left area
    counted 0, and the planner declared the table empty).  ``depth_per``:
    ``(D, n_regions)`` pixels of each depth garment; ``members``: ``(P, 2)``
    ``(depth garment, colour garment)`` of each piece (a depth garment joining
    two colours covers both colour garments); ``garment``: ``(units,)`` the
    colour garment of each unit.
    """
    counted = depth_per.sum(axis=1) >= max(split_pixels, min_pixels)
    covered = np.zeros(colour_per.shape[0], dtype=bool)
    if members.size:
        covered[members[counted[members[:, 0]], 1]] = True
    roots = np.unique(garment)
    lost = roots[(colour_per[roots].sum(axis=1) >= min_pixels) & ~covered[roots]]
    return np.vstack([depth_per[counted], colour_per[lost]])


def _per_depth_garment(
    unit: NDArray[np.int32],
    region: NDArray[np.int8],
    colour_garment: NDArray[np.intp],
    n_reg: int,
    n_cls: int,
    heights: NDArray[np.float32],
    min_pixels: float,
    params: CountParams,
    nadir: tuple[float, float] | None,
) -> tuple[NDArray[np.float64], NDArray[np.intp]]:
    """``(G, n_regions)`` grid pixels of each depth-split garment in each region, and
    ``(P, 2)`` ``(depth garment, colour garment)`` of each piece (a row of the first,
    an entry of ``colour_garment``).

    ``unit``, ``region``: ``(h, w)`` ids on the grid (−1 none); ``colour_garment``:
    ``(units,)`` the colour garment of each unit; ``heights`` ``(h, w)`` metres on
    the grid.  Works on the bounding box of the units (plus the 5×5 window's reach).
    With ``params.colour_join``, pieces of two colours meeting level along a long
    boundary are one garment (:func:`perception.layers.colour_joins`).
    """
    x, y, w, h = cv2.boundingRect((unit >= 0).view(np.uint8))
    if w == 0:
        return np.zeros((0, n_reg)), np.zeros((0, 2), dtype=np.intp)
    r0, r1 = max(y - 3, 0), y + h + 3
    c0, c1 = max(x - 3, 0), x + w + 3
    box_unit = unit[r0:r1, c0:c1]
    box_region = region[r0:r1, c0:c1]
    box_h = np.array(heights[r0:r1, c0:c1], dtype=np.float32)  # a copy
    if not np.isfinite(box_h).all():
        box_h = np.nan_to_num(box_h, nan=0.0)
    box_nadir = None if nadir is None else (nadir[0] - r0, nadir[1] - c0)
    edge = step_edges(box_h, box_unit >= 0, params.step_m, params.step_sharpness, box_nadir)
    frags = fragments(box_unit, edge, box_h)
    pairs, steps = contacts(frags.labels, box_h)
    min_fragment_px = min_pixels * params.min_fragment_m2 / params.min_area_m2
    kind = frags.unit % n_cls
    joins = None
    if params.colour_join:
        # One grid pixel's side on the table, metres: min_pixels cover min_area_m2.
        pixel_m = float(np.sqrt(params.min_area_m2 / max(min_pixels, 1e-9)))
        meet, level, stepped, perimeter = boundaries(frags.labels, box_h, params.step_m)
        joins = colour_joins(
            kind,
            meet,
            level,
            stepped,
            np.pad(perimeter, (0, max(0, frags.unit.size - perimeter.size))),
            params.join_min_m / pixel_m,
            params.join_share,
            params.join_level,
        )
    garment = garment_groups(
        frags,
        kind,
        pairs,
        steps,
        params.step_m,
        min_fragment_px,
        joins,
        params.max_colours if params.colour_join else None,
    )
    lab = frags.labels
    ok = lab >= 0
    n = frags.unit.size
    counts = np.bincount(garment[lab[ok]] * n_reg + box_region[ok], minlength=n * n_reg).reshape(
        n, n_reg
    )
    members = np.stack([garment, colour_garment[frags.unit]], axis=1).astype(np.intp)
    return counts.astype(np.float64), members


def _counted(per: NDArray[np.float64], min_pixels: float, n_reg: int) -> tuple[int, ...]:
    """Count each row of ``per`` (a garment's pixels per region) in its largest region."""
    total = per.sum(axis=1)
    counted = (total >= min_pixels) & (total > 0)
    where = np.argmax(per[counted], axis=1)
    counts = np.bincount(where, minlength=n_reg)
    return tuple(int(c) for c in counts)


def frame_nadir(frame: Frame) -> tuple[float, float] | None:
    """``(row, col)`` full-resolution pixel of the table point below ``frame``'s camera."""
    k = frame.intrinsics
    return nadir_pixel(frame.camera_pose, k.fx, k.fy, k.cx, k.cy, frame.table.top_z)


def min_component_pixels(
    depth: NDArray[np.float32],
    garments: NDArray[np.bool_],
    fx: float,
    fy: float,
    params: CountParams,
) -> float:
    """``min_area_m2`` in ``stride``-grid pixels at the garments' median depth."""
    d = depth[garments]
    d = d[np.isfinite(d) & (d > 0)]
    z = float(np.median(d)) if d.size else 1.0
    full_px = params.min_area_m2 / ((z / fx) * (z / fy))
    return full_px / (params.stride * params.stride)


def visible_area_m2(
    depth: NDArray[np.float32], mask: NDArray[np.bool_], fx: float, fy: float
) -> float:
    """Area (m²) seen in the ``(H, W)`` ``mask``: Σ of each pixel's footprint ``(z / fx)(z / fy)``.

    ``depth``: ``(H, W)`` float32, metres; a pixel without a return takes the
    mask's median depth.  Footprints are perpendicular to the optical axis
    (a looking-down camera: the area on the table).
    """
    d = depth[mask].astype(np.float64)
    ok = np.isfinite(d) & (d > 0)
    if not ok.any():
        return 0.0
    if not ok.all():
        d = np.where(ok, d, float(np.median(d[ok])))
    return float(np.sum(d * d) / (fx * fy))


def cap_count(n: int, cap: int) -> int:
    """``min(n, cap + 1)``: counts above ``cap`` become ``cap + 1`` (shown as ``>cap``)."""
    return min(n, cap + 1)


def count_label(seen: int, cap: int) -> str:
    """``"0"`` … ``"3"`` or ``">3"`` for a capped count."""
    return f">{cap}" if seen > cap else str(seen)
