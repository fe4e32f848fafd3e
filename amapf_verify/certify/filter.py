"""The certifier's filter: interval enclosures of squared distances, many pieces × points at once.

Each quantity is an :class:`~amapf_verify.numbers.interval.IntervalArray` (the one float interval arithmetic):
rigorous in the exact and symbolic kernels, the plain doubles in the float kernel (decisions are then the float
kernel's own — fast, possibly wrong, which is what it is for).  A comparison ``sq ≥ bound`` is decided by
:func:`amapf_verify.numbers.filtered.judge` when the intervals do not overlap; only the undecided pairs go to the
exact functions of :mod:`.distance`.  The formulas here are the k × n (pieces × points) forms the certifier needs;
validation's one-piece-many-points forms are in :mod:`amapf_verify.geometry.batch`.
"""

from __future__ import annotations

import numpy as np

from ..numbers.interval import IntervalArray, enclose
from ..geometry.pieces import Arc, Segment

INF = np.inf


def boxes(xs: IntervalArray, ys: IntervalArray):
    """(xlo, ylo, xhi, yhi) arrays: the enclosures' bounding boxes."""
    return xs.lo, ys.lo, xs.hi, ys.hi


def points_ia(K, pts):
    """(xs, ys) interval arrays of a list of points."""
    flat = enclose(K, [c for p in pts for c in p])
    return flat.take(slice(0, None, 2)), flat.take(slice(1, None, 2))


def _grid(ia_rows, ia_cols):
    """Broadcast a length-k and a length-n interval array to k × n."""
    return (ia_rows.like(ia_rows.lo[:, None], ia_rows.hi[:, None]),
            ia_cols.like(ia_cols.lo[None, :], ia_cols.hi[None, :]))


def _pos(x: IntervalArray):
    """Decided x > 0."""
    return x.lo > 0


def _nonpos(x: IntervalArray):
    """Decided x ≤ 0."""
    return x.hi <= 0


def sq_dist_points_segments(ax, ay, bx, by, px, py) -> IntervalArray:
    """Enclosures of min over x ∈ [a_k, b_k] of |p_j − x|², shape (k, n).  When the perpendicular foot is not
    decided inside or outside the segment the enclosure is [perpendicular lo, nearer-end hi]: the true value is one
    of the two and the line distance never exceeds the end distance."""
    (Ax, Px), (Ay, Py) = _grid(ax, px), _grid(ay, py)
    Bx, By = _grid(bx, px)[0], _grid(by, py)[0]
    return sq_dist_point_segment_pairs(Ax, Ay, Bx, By, Px, Py)


def sq_dist_point_segment_pairs(Ax, Ay, Bx, By, Px, Py) -> IntervalArray:
    """The same enclosure elementwise: point (Px, Py) against segment [A, B], arrays of one (broadcastable)
    shape — the pairs a spatial index kept (:func:`amapf_verify.geometry.batch.near_pairs`), not a whole grid."""
    dx, dy = Bx - Ax, By - Ay
    wx, wy = Px - Ax, Py - Ay
    vx, vy = Px - Bx, Py - By
    t = wx * dx + wy * dy
    length_sq = dx.square() + dy.square()
    ends = (wx.square() + wy.square()).minimum(vx.square() + vy.square())
    perp = ((dx * wy - dy * wx).square() / length_sq).nonneg()
    outside = _nonpos(t) | _nonpos(length_sq - t)
    inside = _pos(t) & _pos(length_sq - t)
    lo = np.where(outside, ends.lo, np.minimum(perp.lo, ends.lo))
    hi = np.where(inside, np.minimum(perp.hi, ends.hi), ends.hi)
    return ends.like(lo, hi)


def sq_dist_points_arcs(cx, cy, ax, ay, bx, by, rho_sq, px, py) -> IntervalArray:
    """Enclosures of min over x on arc_k of |p_j − x|², shape (k, n): [circle lo, nearer-end hi], since the
    distance to the whole circle never exceeds the distance to the arc (the angular range need not be decided)."""
    (Cx, Px), (Cy, Py) = _grid(cx, px), _grid(cy, py)
    Ax, Ay = _grid(ax, px)[0], _grid(ay, py)[0]
    Bx, By = _grid(bx, px)[0], _grid(by, py)[0]
    R = _grid(rho_sq, px)[0]
    ux, uy = Px - Cx, Py - Cy
    circle = ((ux.square() + uy.square()).sqrt() - R.sqrt()).square()
    ends = ((Px - Ax).square() + (Py - Ay).square()).minimum((Px - Bx).square() + (Py - By).square())
    return ends.like(np.minimum(circle.lo, ends.lo), ends.hi)


class PieceBatch:
    """The pieces of one path as interval arrays, split by kind, for :func:`sq_dist_to_points`."""

    def __init__(self, K, pieces):
        self.pieces = pieces
        self.seg_idx = [k for k, p in enumerate(pieces) if isinstance(p, Segment)]
        self.arc_idx = [k for k, p in enumerate(pieces) if isinstance(p, Arc)]
        segs = [pieces[k] for k in self.seg_idx]
        arcs = [pieces[k] for k in self.arc_idx]
        if segs:
            self.sa = points_ia(K, [s.start for s in segs])
            self.sb = points_ia(K, [s.end for s in segs])
        if arcs:
            self.ac = points_ia(K, [a.center for a in arcs])
            self.aa = points_ia(K, [a.start for a in arcs])
            self.ab = points_ia(K, [a.end for a in arcs])
            self.ar = enclose(K, [a.radius_sq for a in arcs])

    def box(self):
        """(xlo, ylo, xhi, yhi): doubles enclosing every piece (an arc by its whole circle)."""
        parts = []  # (xs, ys) interval arrays whose hull holds the pieces
        if self.seg_idx:
            parts += [self.sa, self.sb]
        if self.arc_idx:
            rho = self.ar.sqrt()
            (cx, cy) = self.ac
            parts += [(cx - rho, cy - rho), (cx + rho, cy + rho)]
        return (min(x.lo.min() for x, _ in parts), min(y.lo.min() for _, y in parts),
                max(x.hi.max() for x, _ in parts), max(y.hi.max() for _, y in parts))


def within_reach(px: IntervalArray, py: IntervalArray, box, reach: float):
    """Mask of the points whose enclosures come within ``reach`` of the box in both x and y (the box widened with
    outward rounding): every point left out is surely farther than ``reach`` from everything in the box."""
    x0, y0, x1, y1 = box
    with np.errstate(over="ignore", invalid="ignore"):
        x0, y0 = np.nextafter(x0 - reach, -INF), np.nextafter(y0 - reach, -INF)
        x1, y1 = np.nextafter(x1 + reach, INF), np.nextafter(y1 + reach, INF)
    return ~((px.hi < x0) | (px.lo > x1) | (py.hi < y0) | (py.lo > y1))


def sq_dist_to_points(batch: PieceBatch, px: IntervalArray, py: IntervalArray) -> IntervalArray:
    """Enclosures of the squared distance from every piece (rows, in path order) to every point (columns)."""
    k, n = len(batch.pieces), len(px.lo)
    lo, hi = np.empty((k, n)), np.empty((k, n))
    if batch.seg_idx:
        r = sq_dist_points_segments(*batch.sa, *batch.sb, px, py)
        lo[batch.seg_idx], hi[batch.seg_idx] = r.lo, r.hi
    if batch.arc_idx:
        r = sq_dist_points_arcs(*batch.ac, *batch.aa, *batch.ab, batch.ar, px, py)
        lo[batch.arc_idx], hi[batch.arc_idx] = r.lo, r.hi
    return px.like(lo, hi)
