"""The certifier's filter: numpy interval enclosures of squared distances, many pieces × points at once.

CGAL's filtered-predicate idea, vectorised: each quantity is an interval ``[lo, hi]`` of doubles.  In the exact and
symbolic kernels every operation is rounded to nearest and then widened by one ulp on each side
(``numpy.nextafter``), so the interval always contains the true value (round-to-nearest errs by at most half an
ulp); 0·∞ and ∞ − ∞ become the whole line.  In the float kernel nothing is widened: ``lo == hi`` is the plain
double, and decisions are the float kernel's own (fast, possibly wrong — that is what it is for).

A comparison ``sq ≥ bound`` is *decided* when the intervals do not overlap; only the undecided pairs go to the exact
functions of :mod:`.distance`.  Hand-written because the geometry package's batch filters were not available when
the certifier was built, and because these few formulas are all the certifier needs.
"""

from __future__ import annotations

import numpy as np

from ..geometry.pieces import Arc, Segment

INF = np.inf
_ULP = 2.0 ** -52
_TINY = 2.0 ** -1074


class IA:
    """An array of intervals (``lo`` ≤ true value ≤ ``hi`` elementwise when ``rigorous``)."""

    __slots__ = ("lo", "hi", "rigorous")

    def __init__(self, lo, hi, rigorous: bool):
        self.lo, self.hi, self.rigorous = lo, hi, rigorous

    def _make(self, lo, hi):
        # widen by |x|·2⁻⁵² + 2⁻¹⁰⁷⁴ ≥ one ulp of x: the rounded-to-nearest result is within half an ulp of the
        # true one and the widening subtraction itself errs by at most half an ulp the other way (cheaper than
        # numpy.nextafter).  NaN only arises in products (0·∞), which map it to the whole line themselves; a NaN
        # elsewhere would only make a pair undecided (every test below is written so that NaN decides nothing).
        if self.rigorous:
            with np.errstate(invalid="ignore", over="ignore"):  # ±∞ ends stay ±∞ (or NaN: decides nothing)
                lo = lo - (np.abs(lo) * _ULP + _TINY)
                hi = hi + (np.abs(hi) * _ULP + _TINY)
        return IA(lo, hi, self.rigorous)

    def __add__(self, o):
        return self._make(self.lo + o.lo, self.hi + o.hi)

    def __sub__(self, o):
        return self._make(self.lo - o.hi, self.hi - o.lo)

    def __mul__(self, o):
        with np.errstate(invalid="ignore", over="ignore"):
            p = (self.lo * o.lo, self.lo * o.hi, self.hi * o.lo, self.hi * o.hi)
        lo = np.minimum(np.minimum(p[0], p[1]), np.minimum(p[2], p[3]))  # NaN propagates through min/max
        hi = np.maximum(np.maximum(p[0], p[1]), np.maximum(p[2], p[3]))
        out = self._make(lo, hi)
        nan = np.isnan(out.lo) | np.isnan(out.hi)
        if nan.any():
            out.lo, out.hi = np.where(nan, -INF, out.lo), np.where(nan, INF, out.hi)
        return out

    def square(self):
        """x² (tighter than x·x: never negative)."""
        with np.errstate(over="ignore"):  # beyond the double range the square's end is +∞: still an enclosure
            a, b = self.lo * self.lo, self.hi * self.hi
        lo = np.where(self.lo >= 0, a, np.where(self.hi <= 0, b, 0.0))
        hi = np.maximum(a, b)
        out = self._make(lo, hi)
        out.lo = np.maximum(out.lo, 0.0)
        return out

    def __truediv__(self, o):
        zero_in = (o.lo <= 0) & (o.hi >= 0)
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            inv_lo = np.where(zero_in, -INF, 1.0 / np.where(zero_in, 1.0, o.hi))
            inv_hi = np.where(zero_in, INF, 1.0 / np.where(zero_in, 1.0, o.lo))
        inv = self._make(inv_lo, inv_hi)
        out = self * inv
        out.lo, out.hi = np.where(zero_in, -INF, out.lo), np.where(zero_in, INF, out.hi)
        return out

    def sqrt(self):
        """√x of a quantity known to be ≥ 0 (negative lower ends are clamped to 0)."""
        with np.errstate(invalid="ignore"):
            lo, hi = np.sqrt(np.maximum(self.lo, 0.0)), np.sqrt(np.maximum(self.hi, 0.0))
        out = self._make(lo, hi)
        out.lo = np.maximum(out.lo, 0.0)
        return out

    def minimum(self, o):
        return IA(np.minimum(self.lo, o.lo), np.minimum(self.hi, o.hi), self.rigorous)

    def maximum(self, o):
        return IA(np.maximum(self.lo, o.lo), np.maximum(self.hi, o.hi), self.rigorous)

    def take(self, idx):
        return IA(self.lo[idx], self.hi[idx], self.rigorous)

    def nonneg(self):
        return IA(np.maximum(self.lo, 0.0), np.maximum(self.hi, 0.0), self.rigorous)


def intervals(K, values) -> IA:
    """Kernel numbers as an interval array: exact enclosures for exact kernels, the doubles themselves for float."""
    if K.exact:
        pairs = np.array([K.interval(v) for v in values], dtype=float).reshape(-1, 2)
        return IA(pairs[:, 0].copy(), pairs[:, 1].copy(), True)
    arr = np.array([float(v) for v in values], dtype=float)
    return IA(arr, arr.copy(), False)


def points_ia(K, pts):
    """(xs, ys) interval arrays of a list of points."""
    flat = intervals(K, [c for p in pts for c in p])
    return flat.take(slice(0, None, 2)), flat.take(slice(1, None, 2))


def _grid(ia_rows, ia_cols):
    """Broadcast a length-k and a length-n interval array to k × n."""
    return (IA(ia_rows.lo[:, None], ia_rows.hi[:, None], ia_rows.rigorous),
            IA(ia_cols.lo[None, :], ia_cols.hi[None, :], ia_cols.rigorous))


def _pos(x: IA):
    """Decided x > 0."""
    return x.lo > 0


def _nonpos(x: IA):
    """Decided x ≤ 0."""
    return x.hi <= 0


def sq_dist_points_segments(ax, ay, bx, by, px, py) -> IA:
    """Enclosures of min over x ∈ [a_k, b_k] of |p_j − x|², shape (k, n).  When the perpendicular foot is not
    decided inside or outside the segment the enclosure is [perpendicular lo, nearer-end hi]: the true value is one
    of the two and the line distance never exceeds the end distance."""
    (Ax, Px), (Ay, Py) = _grid(ax, px), _grid(ay, py)
    Bx, By = _grid(bx, px)[0], _grid(by, py)[0]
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
    return IA(lo, hi, ends.rigorous)


def sq_dist_points_arcs(cx, cy, ax, ay, bx, by, rho_sq, px, py) -> IA:
    """Enclosures of min over x on arc_k of |p_j − x|², shape (k, n): [circle lo, nearer-end hi], since the
    distance to the whole circle never exceeds the distance to the arc (the angular range need not be decided)."""
    (Cx, Px), (Cy, Py) = _grid(cx, px), _grid(cy, py)
    Ax, Ay = _grid(ax, px)[0], _grid(ay, py)[0]
    Bx, By = _grid(bx, px)[0], _grid(by, py)[0]
    R = _grid(rho_sq, px)[0]
    ux, uy = Px - Cx, Py - Cy
    circle = ((ux.square() + uy.square()).sqrt() - R.sqrt()).square()
    ends = ((Px - Ax).square() + (Py - Ay).square()).minimum((Px - Bx).square() + (Py - By).square())
    return IA(np.minimum(circle.lo, ends.lo), ends.hi, ends.rigorous)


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
            self.ar = intervals(K, [a.radius_sq for a in arcs])


def sq_dist_to_points(batch: PieceBatch, px: IA, py: IA) -> IA:
    """Enclosures of the squared distance from every piece (rows, in path order) to every point (columns)."""
    k, n = len(batch.pieces), len(px.lo)
    lo, hi = np.empty((k, n)), np.empty((k, n))
    if batch.seg_idx:
        r = sq_dist_points_segments(*batch.sa, *batch.sb, px, py)
        lo[batch.seg_idx], hi[batch.seg_idx] = r.lo, r.hi
    if batch.arc_idx:
        r = sq_dist_points_arcs(*batch.ac, *batch.aa, *batch.ab, batch.ar, px, py)
        lo[batch.arc_idx], hi[batch.arc_idx] = r.lo, r.hi
    return IA(lo, hi, px.rigorous)
