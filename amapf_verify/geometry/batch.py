"""Vectorised interval filters for the hot predicates: many points against one point, segment, arc or polygon.

This is the *semi-static filter* of CGAL / Shewchuk, done with numpy: every input coordinate becomes an
enclosing double interval (``K.interval``) and every operation is evaluated on
:class:`~amapf_verify.numbers.interval.IntervalArray` (the one float interval arithmetic, with its one outward
rounding rule), so each result interval provably contains the true value, and exact input keeps zero-width
intervals.  A comparison ``sign(value − bound)`` is *decided* when the interval excludes 0 or is exactly [0, 0] (a
proven tie); otherwise the entry is flagged ``undecided`` and the caller sends exactly those entries to the exact
predicate (:func:`amapf_verify.numbers.filtered.resolve`).  So the filter is never wrong, only sometimes silent.

Every ``compare_*`` function returns ``(signs, undecided)``: an ``int8`` array of −1/0/+1 for decided entries (0
where undecided too — always read the mask) and a boolean mask.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..numbers.filtered import decide
from ..numbers.interval import SAFE_SMALL as _SAFE_SMALL
from ..numbers.interval import IntervalArray, enclose_scalar
from .arcs import is_point_arc
from .pieces import Arc
from .predicates import cross, dot, squared_distance, vsub

INF = np.inf


# ----- kernel numbers → intervals -----------------------------------------------------------------------------
@dataclass(frozen=True)
class PointsIv:
    """Enclosures of many points' coordinates."""

    x: IntervalArray
    y: IntervalArray

    def __len__(self):
        return len(self.x.lo)

    def take(self, idx) -> "PointsIv":
        return PointsIv(IntervalArray(self.x.lo[idx], self.x.hi[idx]), IntervalArray(self.y.lo[idx], self.y.hi[idx]))


def points_iv(K, points) -> PointsIv:
    """Enclosures of the points' coordinates (a :class:`PointsIv` passes through)."""
    if isinstance(points, PointsIv):
        return points
    xs = np.array([K.interval(p[0]) for p in points], dtype=float).reshape(-1, 2)
    ys = np.array([K.interval(p[1]) for p in points], dtype=float).reshape(-1, 2)
    return PointsIv(IntervalArray(xs[:, 0], xs[:, 1]), IntervalArray(ys[:, 0], ys[:, 1]))


def point_iv(K, p) -> tuple[IntervalArray, IntervalArray]:
    return enclose_scalar(K, p[0]), enclose_scalar(K, p[1])


# ----- squared distances on intervals -------------------------------------------------------------------------
def _sq_norm(dx: IntervalArray, dy: IntervalArray) -> IntervalArray:
    return dx.square() + dy.square()


def iv_sq_dist_point_point(P: PointsIv, qx: IntervalArray, qy: IntervalArray) -> IntervalArray:
    """Enclosures of |p − q|²."""
    return _sq_norm((P.x - qx), (P.y - qy))


def iv_sq_dist_point_segment(K, P: PointsIv, a, b) -> IntervalArray:
    """Enclosures of |p − [a, b]|² (a, b kernel points).

    With t = (p − a)·d, d = b − a, L = |d|² (computed exactly, then enclosed): where t ≤ 0 or t ≥ L surely, the
    value is min(|p − a|², |p − b|²) (the nearer endpoint is then the right one); where 0 < t < L surely, it is
    ((p − a) × d)²/L; where undecided, the true value lies between the perpendicular distance (a lower bound: the
    line is closer than the segment) and the nearer endpoint (an upper bound)."""
    ax, ay = point_iv(K, a)
    bx, by = point_iv(K, b)
    ends = iv_sq_dist_point_point(P, ax, ay).minimum(iv_sq_dist_point_point(P, bx, by))
    d = vsub(b, a)
    L_exact = dot(d, d)
    if K.sign(L_exact) == 0:
        return ends
    dx, dy = enclose_scalar(K, d[0]), enclose_scalar(K, d[1])
    L = enclose_scalar(K, L_exact)
    ex, ey = (P.x - ax), (P.y - ay)
    t = ((ex * dx) + (ey * dy))
    c = ((ex * dy) - (ey * dx))
    perp = c.square() / L.broadcast(t.lo)
    perp = IntervalArray(np.maximum(perp.lo, 0.0), perp.hi)
    outside = (t.hi <= 0) | (t.lo >= L.hi)
    inside = (t.lo > 0) & (t.hi < L.lo)
    mixed = IntervalArray(perp.lo, ends.hi)
    return IntervalArray.where(outside, ends, IntervalArray.where(inside, perp, mixed))


class _Tri:
    """Three-valued booleans on arrays: ``val`` where ``known``."""

    __slots__ = ("val", "known")

    def __init__(self, val, known):
        self.val, self.known = val, known

    def __and__(self, other):
        known = (self.known & other.known) | (self.known & ~self.val) | (other.known & ~other.val)
        return _Tri(self.val & other.val, known)

    def __invert__(self):
        return _Tri(~self.val, self.known)


def _ge0(x: IntervalArray) -> _Tri:
    return _Tri(x.lo >= 0, (x.lo >= 0) | (x.hi < 0))


def _gt0(x: IntervalArray) -> _Tri:
    return _Tri(x.lo > 0, (x.lo > 0) | (x.hi <= 0))


def _iv_cross(ux: IntervalArray, uy: IntervalArray, vx: IntervalArray, vy: IntervalArray) -> IntervalArray:
    return ux * vy - uy * vx


def _in_ccw_sweep_iv(K, u, v, wx: IntervalArray, wy: IntervalArray) -> _Tri:
    """Vectorised closed :func:`~amapf_verify.geometry.predicates.in_ccw_sweep` for fixed kernel directions u, v
    (their case decided exactly once with K) and many interval directions w."""
    ux, uy = enclose_scalar(K, u[0]), enclose_scalar(K, u[1])
    vx, vy = enclose_scalar(K, v[0]), enclose_scalar(K, v[1])
    c = K.sign(cross(u, v))
    if c > 0:
        return _ge0(_iv_cross(ux, uy, wx, wy)) & _ge0(_iv_cross(wx, wy, vx, vy))
    if c < 0:
        return ~(_gt0(_iv_cross(vx, vy, wx, wy)) & _gt0(_iv_cross(wx, wy, ux, uy)))
    if K.sign(dot(u, v)) < 0:
        return _ge0(_iv_cross(ux, uy, wx, wy))
    n = np.shape(wx.lo)
    return _Tri(np.zeros(n, dtype=bool), np.zeros(n, dtype=bool))  # zero sweep: leave to the exact predicate


def iv_sq_dist_point_arc(K, P: PointsIv, arc: Arc) -> IntervalArray:
    """Enclosures of |p − arc|²: (|p − c| − ρ)² where the ray c → p is surely in the arc's range, the nearer
    endpoint where surely not, and between the two (circle distance ≤ arc distance ≤ nearer endpoint) where the
    range test is undecided — which includes p at the centre (then both bounds equal ρ²)."""
    sx, sy = point_iv(K, arc.start)
    ends = iv_sq_dist_point_point(P, sx, sy)
    if is_point_arc(K, arc):
        return ends
    ex, ey = point_iv(K, arc.end)
    ends = ends.minimum(iv_sq_dist_point_point(P, ex, ey))
    cx, cy = point_iv(K, arc.center)
    wx, wy = (P.x - cx), (P.y - cy)
    r = enclose_scalar(K, arc.radius_sq).sqrt()
    d = _sq_norm(wx, wy).sqrt()
    circle = (d - r.broadcast(d.lo)).square()
    u, v = vsub(arc.start, arc.center), vsub(arc.end, arc.center)
    member = _in_ccw_sweep_iv(K, u, v, wx, wy) if arc.ccw else _in_ccw_sweep_iv(K, v, u, wx, wy)
    sure_in = member.known & member.val
    sure_out = member.known & ~member.val
    mixed = IntervalArray(circle.lo, ends.hi)
    return IntervalArray.where(sure_in, circle, IntervalArray.where(sure_out, ends, mixed))


# ----- the public filters ----------------------------------------------------------------------------------------
def compare_sq_dist_points_point(K, points, q, bound_sq):
    """sign(|p − q|² − bound_sq) for many points p: ``(signs, undecided)``."""
    P = points_iv(K, points)
    qx, qy = point_iv(K, q)
    return decide(iv_sq_dist_point_point(P, qx, qy), enclose_scalar(K, bound_sq))


def compare_sq_dist_points_segment(K, points, a, b, bound_sq):
    """sign(|p − [a, b]|² − bound_sq) for many points p: ``(signs, undecided)``."""
    return decide(iv_sq_dist_point_segment(K, points_iv(K, points), a, b), enclose_scalar(K, bound_sq))


def compare_sq_dist_points_arc(K, points, arc: Arc, bound_sq):
    """sign(|p − arc|² − bound_sq) for many points p: ``(signs, undecided)``."""
    return decide(iv_sq_dist_point_arc(K, points_iv(K, points), arc), enclose_scalar(K, bound_sq))


_U = 2.0 ** -53  # unit roundoff of binary64


def _semi_static_sq_dist(mx_i, wx_i, my_i, wy_i, mx_j, wx_j, my_j, wy_j, b_lo, b_hi):
    """Stage 1 of the pair filter (Shewchuk/CGAL *semi-static* style): plain float evaluation of
    |p_i − p_j|² at the interval lower ends m, with a proven error bound, no per-op ``nextafter``.

    True coordinates lie in [m, m + w].  dx_f = fl(m_i − m_j) errs from the true dx by at most
    E = u|dx_f| + w_i + w_j; so dx² ∈ dx_f² ± (2|dx_f|E + E²), and fl(dx_f² + dy_f²) adds at most 2u·(dx_f² + dy_f²).
    The bound is itself evaluated in floats, so it is inflated by (1 + 16u) and an absolute 2⁻⁹⁰⁰ (underflow).
    Returns (signs, undecided) like :func:`decide`."""
    dx = mx_i - mx_j
    dy = my_i - my_j
    ax, ay = np.abs(dx), np.abs(dy)
    ex = _U * ax + wx_i + wx_j
    ey = _U * ay + wy_i + wy_j
    sq = dx * dx + dy * dy
    err = 2 * _U * sq + (2 * ax + ex) * ex + (2 * ay + ey) * ey
    err = err * (1 + 16 * _U) + _SAFE_SMALL
    signs = np.zeros(np.shape(sq), dtype=np.int8)
    pos = sq - err > b_hi * (1 + 4 * _U) + _SAFE_SMALL
    neg = sq + err < b_lo * (1 - 4 * _U) - _SAFE_SMALL
    signs[pos] = 1
    signs[neg] = -1
    bad = ~np.isfinite(sq) | ~np.isfinite(err)
    undecided = ~(pos | neg) | bad
    signs[bad] = 0
    return signs, undecided


def pairwise_compare_sq_dist(K, points, bound_sq, block: int = 512):
    """sign(|p_i − p_j|² − bound_sq) for every pair i < j: ``(signs, undecided)`` as n×n arrays whose strict upper
    triangle holds the answers (elsewhere sign 0, not undecided).

    Two filter stages: the semi-static one (:func:`_semi_static_sq_dist`: a few float ops per pair and a proven
    error bound) decides almost every pair; the few it cannot go through the interval arithmetic with
    error-free transformations (which also proves exact ties).  Rows are processed in blocks to bound memory
    (O(block·n) floats at a time; the two n×n result arrays are int8/bool)."""
    P = points_iv(K, points)
    n = len(P)
    bound = enclose_scalar(K, bound_sq)
    signs = np.zeros((n, n), dtype=np.int8)
    undecided = np.zeros((n, n), dtype=bool)
    mx, my = P.x.lo, P.y.lo
    with np.errstate(over="ignore", invalid="ignore"):
        wx = np.nextafter(P.x.hi - P.x.lo, INF)
        wy = np.nextafter(P.y.hi - P.y.lo, INF)
    wx = np.where(P.x.hi == P.x.lo, 0.0, wx)
    wy = np.where(P.y.hi == P.y.lo, 0.0, wy)
    cols = np.arange(n)
    for start in range(0, n, block):
        stop = min(n, start + block)
        r = slice(start, stop)
        with np.errstate(over="ignore", invalid="ignore"):
            s, u = _semi_static_sq_dist(mx[r, None], wx[r, None], my[r, None], wy[r, None],
                                        mx[None, :], wx[None, :], my[None, :], wy[None, :], bound.lo, bound.hi)
        upper = cols[None, :] > np.arange(start, stop)[:, None]
        u &= upper
        ii, jj = np.nonzero(u)
        if len(ii):
            gi, gj = ii + start, jj
            d2 = _sq_norm((IntervalArray(P.x.lo[gi], P.x.hi[gi]) - IntervalArray(P.x.lo[gj], P.x.hi[gj])),
                          (IntervalArray(P.y.lo[gi], P.y.hi[gi]) - IntervalArray(P.y.lo[gj], P.y.hi[gj])))
            s2, u2 = decide(d2, bound)
            s[ii, jj] = s2
            u[ii, jj] = u2
        signs[r] = np.where(upper, s, 0)
        undecided[r] = u
    return signs, undecided


def compare_sq_dist_point_pairs(K, points, i, j, bound_sq):
    """sign(|p_i − p_j|² − bound_sq) for the pairs (i[t], j[t]): ``(signs, undecided)`` as 1-D arrays — the
    semi-static stage of :func:`pairwise_compare_sq_dist`, then intervals for what it leaves, on just these pairs
    (those :func:`near_pairs` finds within reach, say)."""
    P = points_iv(K, points)
    bound = enclose_scalar(K, bound_sq)
    mx, my = P.x.lo, P.y.lo
    with np.errstate(over="ignore", invalid="ignore"):
        wx = np.where(P.x.hi == P.x.lo, 0.0, np.nextafter(P.x.hi - P.x.lo, INF))
        wy = np.where(P.y.hi == P.y.lo, 0.0, np.nextafter(P.y.hi - P.y.lo, INF))
        signs, undecided = _semi_static_sq_dist(mx[i], wx[i], my[i], wy[i], mx[j], wx[j], my[j], wy[j],
                                                bound.lo, bound.hi)
    t = np.nonzero(undecided)[0]
    if len(t):
        a, b = P.take(i[t]), P.take(j[t])
        signs[t], undecided[t] = decide(_sq_norm(a.x - b.x, a.y - b.y), bound)
    return signs, undecided


def points_in_polygon(K, points, poly, block: int = 1 << 18):
    """Point location for many points against one polygon: ``(location, undecided)`` with location −1 inside,
    +1 outside (decided entries; points on the boundary are always undecided, as are those for which an orientation
    or a y-comparison the crossing number needs is within rounding) — send undecided ones to
    :func:`~amapf_verify.geometry.polygons.point_in_polygon`.

    The crossing number of the ray towards +x, every (point, edge) pair at once: points × edges arrays, in blocks
    of about ``block`` pairs (a polygon of thousands of edges — a map's outer wall — costs a few array operations,
    not a Python loop over its edges)."""
    P = points_iv(K, points)
    n, m = len(P), len(poly)
    V = points_iv(K, poly)
    nxt = np.roll(np.arange(m), -1)
    vx, vy = V.x.take(np.arange(m)), V.y.take(np.arange(m))
    wx, wy = V.x.take(nxt), V.y.take(nxt)
    dx, dy = wx - vx, wy - vy
    loc = np.ones(n, dtype=np.int8)
    undecided = np.zeros(n, dtype=bool)
    rows = max(1, block // max(1, m))

    def row(a):  # edges along the second axis
        return IntervalArray(a.lo[None, :], a.hi[None, :])

    for start in range(0, n, rows):
        sl = slice(start, min(n, start + rows))
        px, py = IntervalArray(P.x.lo[sl, None], P.x.hi[sl, None]), IntervalArray(P.y.lo[sl, None], P.y.hi[sl, None])
        ai, bj = _gt0(row(vy) - py), _gt0(row(wy) - py)  # edge ends strictly above p (known where decided)
        below_i, below_j = _gt0(py - row(vy)), _gt0(py - row(wy))
        # skippable: both surely above, or both surely strictly below
        skip = (ai.known & ai.val & bj.known & bj.val) | (below_i.known & below_i.val & below_j.known & below_j.val)
        known_sides = ai.known & bj.known
        o = _iv_cross(row(dx), row(dy), px - row(vx), py - row(vy))
        o_pos = o.lo > 0
        o_known = o_pos | (o.hi < 0)
        und = (~skip & (~known_sides | ~o_known)).any(axis=1)
        flips = (known_sides & (ai.val != bj.val) & o_known & (o_pos == bj.val)).sum(axis=1)
        loc[sl] = np.where(flips % 2 == 1, -1, 1)
        undecided[sl] = und
    loc[undecided] = 0
    return loc, undecided


def iv_sq_dist_points_segments_paired(P: PointsIv, A: PointsIv, B: PointsIv) -> IntervalArray:
    """Enclosures of |p_t − [a_t, b_t]|² elementwise (the pairs a spatial index kept, :func:`near_pairs`), the
    segment's direction enclosed too (not computed exactly as in :func:`iv_sq_dist_point_segment`): where
    0 < t < |d|² surely, ((p − a) × d)²/|d|²; where surely outside, the nearer end; where undecided, between the
    two (the line is never farther than the segment, the segment never farther than its nearer end)."""
    ends = iv_sq_dist_point_point(P, A.x, A.y).minimum(iv_sq_dist_point_point(P, B.x, B.y))
    dx, dy = B.x - A.x, B.y - A.y
    ex, ey = P.x - A.x, P.y - A.y
    t = ex * dx + ey * dy
    L = _sq_norm(dx, dy)
    perp = (_iv_cross(dx, dy, ex, ey).square() / L).nonneg()
    outside = (t.hi <= 0) | (t.lo >= L.hi)
    inside = (t.lo > 0) & (t.hi < L.lo)
    mixed = IntervalArray(np.minimum(perp.lo, ends.lo), ends.hi)
    on_foot = IntervalArray(perp.lo, np.minimum(perp.hi, ends.hi))
    return IntervalArray.where(outside, ends, IntervalArray.where(inside, on_foot, mixed))


def near_pairs(query_boxes, tree_boxes, reach: float):
    """(query, tree) index arrays, sorted (row-major order), of every pair of boxes ``(xlo, ylo, xhi, yhi)`` within
    ``reach`` of each other in both x and y — a superset of the pairs of things inside them at distance ≤ reach.
    The query boxes are widened by ``reach`` with outward rounding and intersected with the tree boxes by
    shapely's STRtree, whose envelope test only compares doubles (exact), so a pair left out is surely farther
    apart than ``reach``.  Non-finite boxes (an unbounded enclosure) or reach give every pair."""
    import shapely

    n_q, n_t = len(query_boxes[0]), len(tree_boxes[0])
    if not (np.isfinite(reach) and all(np.isfinite(b).all() for b in (*query_boxes, *tree_boxes))):
        q, t = np.divmod(np.arange(n_q * n_t, dtype=np.intp), n_t)
        return q, t
    if not n_q or not n_t:
        return np.zeros(0, dtype=np.intp), np.zeros(0, dtype=np.intp)
    tree = shapely.STRtree(shapely.box(*tree_boxes))
    with np.errstate(over="ignore", invalid="ignore"):
        x0, y0 = (np.nextafter(v - reach, -INF) for v in query_boxes[:2])
        x1, y1 = (np.nextafter(v + reach, INF) for v in query_boxes[2:])
    q, t = tree.query(shapely.box(x0, y0, x1, y1))
    order = np.lexsort((t, q))
    return q[order].astype(np.intp), t[order].astype(np.intp)
