"""Depth layers inside the colour count: where one garment's edge lies on another.

Colour alone counts two garments of one colour class in one pile as one.
Depth tells them apart where one lies on the other: the upper garment's edge
is a *step* of a cloth thickness in the height image, while a wrinkle or a
garment draping over a hidden edge is a *ramp*.  On the count's ``stride``
grid (default 2: one grid pixel ≈ 3-3.7 mm at 0.9-1.1 m):

1. **Step edges** (:func:`step_edges`).  Along each image axis a step
   between neighbouring pixels is a height difference of at least ``step_m``
   that is also at least ``step_sharpness`` (default 1.5) times the sum of
   the two differences beside it.  On a plane of any slope that ratio is
   0.5; at a fold's kink or crest (any piecewise-linear wrinkle) at most 1;
   across a jump ``J`` on a slope rising ``g`` per pixel ``(J + g) / 2g``
   (so a 12 mm step is found on slopes up to 4.8 mm per grid pixel, about
   55°).  The second test is the wrinkle guard, whatever the fold's height.
   A step edge is a band two grid pixels wide (both sides of it).
2. **Fragments** (:func:`fragments`): 4-connected components of each colour
   unit's pixels with the step edges (and the pixels where two units meet)
   taken out, so that an upper garment's edge cuts a same-coloured garment
   beneath it off; the removed pixels then join the neighbouring fragment of
   their own unit whose height is nearest theirs (two passes).
3. **Contacts** (:func:`contacts`): fragments of one colour class whose
   pixels come within 2 grid pixels (across a step band, or a border between
   regions) are compared by the mean height difference over their touching
   pixel pairs: below ``step_m`` they lie at one layer (*level*), otherwise
   one lies on the other (*stepped*).
4. **Garments** (:func:`garment_groups`): level contacts join fragments
   (also across region borders: a garment across the border between the
   areas); stepped contacts between fragments of at least
   ``min_fragment_m2`` forbid them to be one garment; the other fragments of
   one colour in one pile (e.g. a garment cut in pieces by another lying
   across it) are one garment, as in the colour count, unless depth forbids
   it.  So merging is the colour count's rule and a split needs positive
   depth evidence: a step between two pieces of one colour.

Measured (see the README's perception section): in the twin a garment lying
on another shows a 12 mm step (cloth rests a collision margin, 6 mm, above
what it lies on: 2 × 6 mm between two cloth surfaces); inside a garment the
height changes ≤ 2-3 mm over 6 mm (99th percentile), and ``S`` on a garment's
inside is < 0.5 mm for 90 % of its pixels.  ``step_m`` = 4 mm sits between
(≥ 8 σ of the 5×5-median-filtered height noise of a Kinect at 1 m).

What depth cannot do: two same-coloured garments side by side at one level
(touching, not overlapping) have no step between them and count as one; two
of one colour not touching each other but both touching a third garment are
one garment by the colour rule; a real garment 1-2 mm thick would need a
lower ``step_m`` than a Kinect's noise allows; a garment folded so that its
own edge lies on itself counts twice if the fold line is hidden.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np
from numpy.typing import NDArray

_K3 = np.ones((3, 3), np.uint8)
_K5 = np.ones((5, 5), np.uint8)
#: Offsets of the 8-neighbourhood (the reassignment of removed pixels).
_RING8 = tuple((dy, dx) for dy in (-1, 0, 1) for dx in (-1, 0, 1) if (dy, dx) != (0, 0))
#: Half of the 5×5 neighbourhood (each unordered pair of pixels once): contacts.
_HALF5 = tuple((dy, dx) for dy in range(0, 3) for dx in range(-2, 3) if (dy, dx) > (0, 0))


def _axis_steps(
    h: NDArray[np.float32], cloth: NDArray[np.bool_], step_m: float, sharpness: float
) -> NDArray[np.bool_]:
    """Step edges along axis 1 (between columns x and x + 1); see :func:`step_edges`."""
    both = cloth[:, 1:] & cloth[:, :-1]
    d = np.where(both, h[:, 1:] - h[:, :-1], np.float32(0.0))  # (h, w - 1)
    side = np.abs(d)
    pad = np.zeros((h.shape[0], 1), np.float32)
    before = np.concatenate([pad, side[:, :-1]], axis=1)  # |h(x) - h(x-1)|
    after = np.concatenate([side[:, 1:], pad], axis=1)  # |h(x+2) - h(x+1)|
    jump = both & (side >= step_m) & (side >= sharpness * (before + after))
    out = np.zeros(h.shape, dtype=bool)
    out[:, :-1] |= jump
    out[:, 1:] |= jump
    return out


def step_edges(
    heights: NDArray[np.float32], cloth: NDArray[np.bool_], step_m: float, sharpness: float
) -> NDArray[np.bool_]:
    """``(h, w)`` bool: cloth pixels on either side of a height step within the cloth.

    Along each image axis, between neighbouring cloth pixels x and x + 1,
    the difference ``b = h(x+1) − h(x)`` is a step if ``|b| ≥ step_m`` and
    ``|b| ≥ sharpness · (|h(x) − h(x−1)| + |h(x+2) − h(x+1)|)``, a difference
    with a table pixel counting 0.  A plane of any slope gives the ratio 0.5,
    a fold's kink or crest at most 1, a jump ``J`` on a slope of ``g`` per
    pixel ``(J + g) / 2g``: the second test is the wrinkle guard, whatever
    the fold's height.

    Args:
        heights: ``(h, w)`` float32, metres above the table (already median
            filtered; no NaN), on the count's grid.
        cloth: ``(h, w)`` bool, the cloth pixels (a garment's step down to the
            table is not a step within the cloth).
        step_m: least step height, metres.
        sharpness: least ratio of the step to the two differences beside it.
    """
    h = np.ascontiguousarray(heights, dtype=np.float32)
    along_rows = _axis_steps(h, cloth, step_m, sharpness)
    along_cols = _axis_steps(h.T, cloth.T, step_m, sharpness).T
    out: NDArray[np.bool_] = along_rows | along_cols
    return out


@dataclass(frozen=True, eq=False)
class Fragments:
    """Pieces of the colour units cut apart by step edges.

    Attributes:
        labels: ``(h, w)`` int32 fragment of each grid pixel, −1 none.
        unit: ``(n,)`` int64 unit id (:func:`perception.garments.count_regions`) of each.
        sizes: ``(n,)`` int64 grid pixels of each.
    """

    labels: NDArray[np.int32]
    unit: NDArray[np.int64]
    sizes: NDArray[np.int64]


def _unit_borders(unit: NDArray[np.int32]) -> NDArray[np.bool_]:
    """``(h, w)`` bool: unit pixels with a 4-neighbour in another unit."""
    out = np.zeros(unit.shape, dtype=bool)
    for a, b in (
        (unit[1:, :], unit[:-1, :]),
        (unit[:, 1:], unit[:, :-1]),
    ):
        differ = (a >= 0) & (b >= 0) & (a != b)
        if a.shape[0] != unit.shape[0]:
            out[1:, :] |= differ
            out[:-1, :] |= differ
        else:
            out[:, 1:] |= differ
            out[:, :-1] |= differ
    return out


def fragments(
    unit: NDArray[np.int32], edge: NDArray[np.bool_], heights: NDArray[np.float32], passes: int = 2
) -> Fragments:
    """Fragments of ``unit`` (``(h, w)`` int32 unit ids, −1 none) cut by ``edge`` (``(h, w)`` bool).

    Pixels taken out (step edges, unit borders) join, over ``passes``
    rounds, the 8-neighbouring fragment of their own unit whose height
    (``heights``, ``(h, w)`` metres) is nearest theirs; those that find none
    stay −1.
    """
    member = unit >= 0
    keep = member & ~edge & ~_unit_borders(unit)
    n, comp = cv2.connectedComponents(keep.astype(np.uint8), connectivity=4)
    frag_unit = np.zeros(n, dtype=np.int64)
    frag_unit[comp[keep]] = unit[keep]
    labels = np.where(keep, comp - 1, -1).astype(np.int32)
    frag_unit = frag_unit[1:]
    hh, ww = unit.shape
    for _ in range(passes):
        rows, cols = np.nonzero(member & (labels < 0))
        if rows.size == 0:
            break
        own_unit, own_h = unit[rows, cols], heights[rows, cols]
        best = np.full(rows.size, np.inf, np.float32)
        best_label = np.full(rows.size, -1, np.int32)
        for dy, dx in _RING8:
            r, c = np.clip(rows + dy, 0, hh - 1), np.clip(cols + dx, 0, ww - 1)
            lab = labels[r, c]
            ok = lab >= 0
            ok[ok] = frag_unit[lab[ok]] == own_unit[ok]
            gap = np.abs(heights[r, c] - own_h)
            better = ok & (gap < best)
            best[better] = gap[better]
            best_label[better] = lab[better]
        found = best_label >= 0
        labels[rows[found], cols[found]] = best_label[found]
    sizes = np.bincount(labels[labels >= 0], minlength=frag_unit.size).astype(np.int64)
    return Fragments(labels, frag_unit, sizes)


def contacts(
    labels: NDArray[np.int32], same: NDArray[np.int64], heights: NDArray[np.float32]
) -> tuple[NDArray[np.int64], NDArray[np.float64]]:
    """Pairs of fragments of one kind whose pixels come within 2 grid pixels, and their step.

    Args:
        labels: ``(h, w)`` int32 fragment of each pixel, −1 none.
        same: ``(n,)`` int64 kind of each fragment (its colour class): only
            fragments of one kind are paired.
        heights: ``(h, w)`` float32, metres.

    Returns:
        ``(E, 2)`` pairs ``a < b`` and ``(E,)`` the mean of ``h(b pixel) − h(a pixel)``
        over their pixel pairs within reach, metres (> 0: ``b`` lies higher).
    """
    lab = labels.astype(np.float32)
    hi = cv2.dilate(lab, _K5)
    lo = cv2.erode(np.where(labels >= 0, lab, np.float32(np.inf)), _K5)
    near = (labels >= 0) & ((hi > lab) | (lo < lab))
    rows, cols = np.nonzero(near)
    empty = (np.zeros((0, 2), np.int64), np.zeros(0, np.float64))
    if rows.size == 0:
        return empty
    hh, ww = labels.shape
    own, own_h = labels[rows, cols].astype(np.int64), heights[rows, cols]
    keys, steps = [], []
    n = same.size
    for dy, dx in _HALF5:
        r, c = rows + dy, cols + dx
        inside = (r >= 0) & (r < hh) & (c >= 0) & (c < ww)
        r, c = np.clip(r, 0, hh - 1), np.clip(cols + dx, 0, ww - 1)
        other = labels[r, c].astype(np.int64)
        ok = inside & (other >= 0) & (other != own)
        ok[ok] = same[other[ok]] == same[own[ok]]
        if not ok.any():
            continue
        a, b = own[ok], other[ok]
        dh = (heights[r[ok], c[ok]] - own_h[ok]).astype(np.float64)
        keys.append(np.minimum(a, b) * n + np.maximum(a, b))
        steps.append(np.where(a < b, dh, -dh))
    if not keys:
        return empty
    key, inverse = np.unique(np.concatenate(keys), return_inverse=True)
    mean = np.bincount(inverse, weights=np.concatenate(steps)) / np.bincount(inverse)
    return np.stack([key // n, key % n], axis=1), mean


def garment_groups(
    frags: Fragments,
    pairs: NDArray[np.int64],
    steps: NDArray[np.float64],
    step_m: float,
    min_fragment_px: float,
) -> NDArray[np.intp]:
    """``(n,)`` one representative fragment per garment.

    Level contacts (``|step| < step_m``) join fragments; stepped ones between
    fragments of at least ``min_fragment_px`` grid pixels keep their
    garments apart; the remaining fragments of one unit then join, largest
    garment first, the first garment of that unit that nothing keeps apart
    from them.  Loops run over contacts and fragments, never pixels.
    """
    n = frags.unit.size
    root = np.arange(n, dtype=np.intp)

    def find(u: int) -> int:
        while root[u] != u:
            root[u] = root[root[u]]
            u = int(root[u])
        return u

    level = np.abs(steps) < step_m
    for a, b in pairs[level]:
        ra, rb = find(int(a)), find(int(b))
        if ra != rb:
            root[max(ra, rb)] = min(ra, rb)
    big = frags.sizes >= min_fragment_px
    apart = [(int(a), int(b)) for a, b in pairs[~level] if big[a] and big[b] and find(a) != find(b)]

    def kept_apart(ra: int, rb: int) -> bool:
        return any({find(a), find(b)} == {ra, rb} for a, b in apart)

    roots_now = np.array([find(m) for m in range(n)], dtype=np.intp)
    size = np.bincount(roots_now, weights=frags.sizes, minlength=n)
    order = np.argsort(frags.unit, kind="stable")
    bounds = np.flatnonzero(np.diff(frags.unit[order])) + 1
    for members in np.split(order, bounds):
        roots = sorted({int(roots_now[m]) for m in members}, key=lambda r: (-size[r], r))
        kept: list[int] = []
        for r in roots:
            r = find(r)
            if any(find(k) == r for k in kept):
                continue  # already joined to one of them (through another unit)
            target = next((k for k in kept if not kept_apart(r, find(k))), None)
            if target is None:
                kept.append(r)
            else:
                root[r] = find(target)
    return np.array([find(m) for m in range(n)], dtype=np.intp)
