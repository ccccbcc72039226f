"""Garments seen per area: piles (connected components), then colour classes in each pile.

The paper counts garments with "a simple colour histogram algorithm"; this is
one.  Garment pixels (above the table, :mod:`perception.areas`) are split
into colour classes: one *achromatic* class (low saturation or dark: white,
grey, black garments) and one class per peak of the circular hue histogram
(each hue bin joins the peak it climbs to; peaks with a shallow valley
between them merge).  The garment pixels of an area fall into piles
(connected components); the garments seen in a pile are the colour classes
with at least ``min_area_m2`` of visible pixels in it (each class mask is
opened first to drop boundary specks); the area's count is the sum over its
piles.  So a garment seen in several pieces (cut by another lying across it,
or a corner poking through another) counts once, and separate garments of
the same colour count separately when they lie apart.

What this gets wrong (the POMDP's observation table absorbs it once
calibrated in the twin):

- two garments of the same colour class in one pile (touching, overlapping,
  or both touching a third) count as one;
- a garment fully hidden under others is not seen at all; one whose visible
  part is smaller than ``min_area_m2`` is not counted;
- a garment lying across the border between the areas counts in both
  areas (each visible part large enough); the parts on no area are ignored;
- a multi-coloured (striped, printed) garment counts once per colour;
- strong shading can push a dark, weakly saturated garment into the
  achromatic class.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np
from numpy.typing import NDArray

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
    """

    labels: NDArray[np.int16]
    hue_peaks: tuple[int, ...]
    stride: int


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
    """Split the garment pixels of ``color`` ``(H, W, 3)`` RGB into colour classes."""
    s = params.stride
    rgb = np.ascontiguousarray(color[::s, ::s])
    g = garments[::s, ::s]
    hsv = cv2.cvtColor(rgb, cv2.COLOR_RGB2HSV)
    hue, sat, val = hsv[..., 0], hsv[..., 1], hsv[..., 2]
    chroma = g & (sat >= params.min_saturation) & (val >= params.min_value)
    labels = np.full(g.shape, -1, dtype=np.int16)
    labels[g & ~chroma] = ACHROMATIC
    total = int(g.sum())
    if not chroma.any():
        return ColourClasses(labels, (), s)
    hist = np.bincount(hue[chroma], minlength=180).astype(np.float64)[:180]
    k = params.hue_smooth_bins
    if k > 1:
        padded = np.concatenate([hist[-k:], hist, hist[:k]])
        hist = np.convolve(padded, np.ones(k) / k, mode="same")[k:-k]
    peak_of = _hill_climb(hist)
    peaks = [int(p) for p in np.unique(peak_of) if hist[p] > 0]
    rep = _merge_shallow(hist, peaks, params.valley_ratio)
    class_of = np.array([rep.get(int(p), -1) for p in peak_of])
    reps = sorted(set(rep.values()))
    lut = np.full(180, -1, dtype=np.int16)
    kept: list[int] = []
    for r in reps:
        bins = class_of == r
        if hist[bins].sum() >= params.min_class_fraction * total:
            kept.append(r)
            lut[bins] = len(kept)
    labels[chroma] = lut[hue[chroma]]
    return ColourClasses(labels, tuple(kept), s)


def count_garments(
    classes: ColourClasses, area_mask: NDArray[np.bool_], min_pixels: float, params: CountParams
) -> int:
    """Garments seen in ``area_mask``: Σ over its piles of the colour classes present in each.

    A *pile* is a connected component of the area's garment pixels; a colour
    class is present in a pile if its pixels there (each class mask opened
    first, to drop boundary specks) number at least ``min_pixels``.
    ``area_mask`` is full resolution; ``min_pixels`` is on the ``stride`` grid.
    """
    s = classes.stride
    in_area = area_mask[::s, ::s]
    rows = np.flatnonzero(in_area.any(axis=1))
    if rows.size == 0:
        return 0
    cols = np.flatnonzero(in_area.any(axis=0))
    # Work on the bounding box (plus a pixel, so borders stay borders).
    r0, r1 = max(int(rows[0]) - 1, 0), int(rows[-1]) + 2
    c0, c1 = max(int(cols[0]) - 1, 0), int(cols[-1]) + 2
    in_area = in_area[r0:r1, c0:c1]
    labels = classes.labels[r0:r1, c0:c1]
    n_cls = len(classes.hue_peaks) + 1
    open_k = max(1, round(params.open_px / s))
    kernel = np.ones((open_k, open_k), np.uint8)
    cleaned = np.full(labels.shape, -1, dtype=np.int32)
    for cls in range(n_cls):
        mask = ((labels == cls) & in_area).astype(np.uint8)
        if not mask.any():
            continue
        if open_k > 1:
            mask = cv2.morphologyEx(mask, cv2.MORPH_OPEN, kernel)
        cleaned[mask.astype(bool)] = cls
    n_piles, pile = cv2.connectedComponents(in_area.astype(np.uint8), connectivity=8)
    kept = cleaned >= 0
    key = pile[kept].astype(np.int64) * n_cls + cleaned[kept]
    hist = np.bincount(key, minlength=n_piles * n_cls).reshape(n_piles, n_cls)
    return int((hist[1:] >= min_pixels).sum())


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


def cap_count(n: int, cap: int) -> int:
    """``min(n, cap + 1)``: counts above ``cap`` become ``cap + 1`` (shown as ``>cap``)."""
    return min(n, cap + 1)


def count_label(seen: int, cap: int) -> str:
    """``"0"`` … ``"3"`` or ``">3"`` for a capped count."""
    return f">{cap}" if seen > cap else str(seen)
