"""Vectorised interval filters for the hot predicates: many points against one point, segment, arc or polygon.

This is the *semi-static filter* of CGAL / Shewchuk, done with numpy: every input coordinate becomes an
enclosing double interval (``K.interval``), every operation is evaluated on interval arrays with round-to-nearest
and then widened outward by one ulp (``np.nextafter``) — round-to-nearest is off by at most half an ulp, so each
result interval provably contains the true value (the same argument as :mod:`amapf_verify.numbers.interval`).
Results that error-free transformations (Knuth's TwoSum, Dekker's TwoProduct) prove exact are not widened, so
exact input (integers, dyadic decimals) keeps zero-width intervals.  A comparison ``sign(value − bound)`` is
*decided* when the interval excludes 0 or is exactly [0, 0] (a proven tie); otherwise the entry is flagged
``undecided`` and the caller sends exactly those entries to the exact predicate.  So the filter is never wrong, only
sometimes silent.

Every ``compare_*`` function returns ``(signs, undecided)``: an ``int8`` array of −1/0/+1 for decided entries (0
where undecided too — always read the mask) and a boolean mask.  :func:`resolve` fills the undecided entries with an exact predicate.

Hand-written because numpy has no interval type and the per-op ``nextafter`` widening is what makes it rigorous
(libraries such as ``mpmath.iv`` are scalar and far too slow for millions of pairs).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .arcs import is_point_arc
from .pieces import Arc
from .predicates import cross, dot, squared_distance, vsub

INF = np.inf


@dataclass(frozen=True)
class Iv:
    """Arrays (or scalars) lo ≤ x ≤ hi."""

    lo: np.ndarray
    hi: np.ndarray


def _down(x):
    with np.errstate(over="ignore", invalid="ignore"):
        return np.nextafter(x, -INF)


def _up(x):
    with np.errstate(over="ignore", invalid="ignore"):
        return np.nextafter(x, INF)


# Error-free transformations decide which rounded results are exact, so that exact inputs (integers, dyadic
# decimals — grid maps, Pythagorean test points) keep zero-width intervals and exact ties stay decidable.  Where an
# op was inexact, the sign of its rounding error says which side to widen by one ulp.
_SPLIT = 134217729.0  # 2^27 + 1, Veltkamp's splitter (Dekker's product without FMA)
_SAFE_BIG = 2.0 ** 995
_SAFE_SMALL = 2.0 ** -900  # below this Dekker's error terms may underflow and lose bits


def _two_sum_err(a, b, s):
    """Knuth's TwoSum: the exact error a + b − s of s = fl(a + b) (valid unless s overflows)."""
    bv = s - a
    av = s - bv
    return (a - av) + (b - bv)


def _sum_bounds(a, b, toward_lo: bool):
    with np.errstate(invalid="ignore", over="ignore"):
        s = a + b
        err = _two_sum_err(a, b, s)
    ok = np.isfinite(s) & np.isfinite(err)
    if toward_lo:
        out = np.where(ok & (err >= 0), s, _down(s))
    else:
        out = np.where(ok & (err <= 0), s, _up(s))
    return out


def _two_prod_err(a, b, p):
    """Dekker's TwoProduct: the exact error a·b − p of p = fl(a·b), valid away from overflow and underflow."""
    c = _SPLIT * a
    ah = c - (c - a)
    al = a - ah
    c = _SPLIT * b
    bh = c - (c - b)
    bl = b - bh
    return ((ah * bh - p) + ah * bl + al * bh) + al * bl


def _prod_candidates(a, b):
    """(lower, upper) bounds of the exact product a·b for arrays of doubles."""
    with np.errstate(invalid="ignore", over="ignore", under="ignore"):
        p = a * b
        err = _two_prod_err(a, b, p)
    aa, ab = np.abs(a), np.abs(b)
    zero = (a == 0) | (b == 0)
    trusted = np.isfinite(p) & np.isfinite(err) & (aa < _SAFE_BIG) & (ab < _SAFE_BIG) & (np.abs(p) > _SAFE_SMALL)
    lo = np.where(zero, 0.0, np.where(trusted & (err >= 0), p, _down(p)))
    hi = np.where(zero, 0.0, np.where(trusted & (err <= 0), p, _up(p)))
    return lo, hi


def _fix_nan(lo, hi):
    # NaN bounds (∞ − ∞, 0·∞) become the whole line: a correct, if useless, enclosure
    return np.where(np.isnan(lo), -INF, lo), np.where(np.isnan(hi), INF, hi)


def iv_add(a: Iv, b: Iv) -> Iv:
    return Iv(*_fix_nan(_sum_bounds(a.lo, b.lo, True), _sum_bounds(a.hi, b.hi, False)))


def iv_sub(a: Iv, b: Iv) -> Iv:
    return Iv(*_fix_nan(_sum_bounds(a.lo, -b.hi, True), _sum_bounds(a.hi, -b.lo, False)))


def iv_mul(a: Iv, b: Iv) -> Iv:
    c = [_prod_candidates(x, y) for x, y in ((a.lo, b.lo), (a.lo, b.hi), (a.hi, b.lo), (a.hi, b.hi))]
    lo = np.minimum(np.minimum(c[0][0], c[1][0]), np.minimum(c[2][0], c[3][0]))
    hi = np.maximum(np.maximum(c[0][1], c[1][1]), np.maximum(c[2][1], c[3][1]))
    bad = np.isnan(lo) | np.isnan(hi)
    return Iv(np.where(bad, -INF, lo), np.where(bad, INF, hi))


def iv_sqr(a: Iv) -> Iv:
    """x² (tighter than x·x: never negative)."""
    l_lo, l_hi = _prod_candidates(a.lo, a.lo)
    h_lo, h_hi = _prod_candidates(a.hi, a.hi)
    lo = np.where(a.lo >= 0, l_lo, np.where(a.hi <= 0, h_lo, 0.0))
    hi = np.maximum(l_hi, h_hi)
    lo = np.where(np.isnan(lo), 0.0, np.maximum(lo, 0.0))
    return Iv(lo, np.where(np.isnan(hi), INF, hi))


def iv_div_pos(a: Iv, b: Iv) -> Iv:
    """a / b for b known to be > 0 where b.lo > 0; whole line elsewhere."""
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        rlo = np.where(b.lo > 0, _down(1.0 / b.hi), -INF)
        rhi = np.where(b.lo > 0, _up(1.0 / np.where(b.lo > 0, b.lo, 1.0)), INF)
        return iv_mul(a, Iv(rlo, rhi))


def _sqrt_bound(x, toward_lo: bool):
    with np.errstate(invalid="ignore", under="ignore", over="ignore"):
        r = np.sqrt(np.maximum(x, 0.0))
        p = r * r
        err = _two_prod_err(r, r, p)
    exact = (p == x) & (err == 0) & np.isfinite(r) & ((x > _SAFE_SMALL) | (x == 0))
    if toward_lo:
        return np.where(x > 0, np.where(exact, r, np.maximum(_down(r), 0.0)), 0.0)
    return np.where(x > 0, np.where(exact, r, _up(r)), 0.0)


def iv_sqrt(a: Iv) -> Iv:
    return Iv(_sqrt_bound(a.lo, True), _sqrt_bound(a.hi, False))


def iv_min(a: Iv, b: Iv) -> Iv:
    return Iv(np.minimum(a.lo, b.lo), np.minimum(a.hi, b.hi))


def iv_where(mask, a: Iv, b: Iv) -> Iv:
    return Iv(np.where(mask, a.lo, b.lo), np.where(mask, a.hi, b.hi))


# ----- kernel numbers → intervals -----------------------------------------------------------------------------
def scalar(K, x) -> Iv:
    lo, hi = K.interval(K.num(x) if isinstance(x, str) else x)
    return Iv(np.float64(lo), np.float64(hi))


@dataclass(frozen=True)
class PointsIv:
    """Enclosures of many points' coordinates."""

    x: Iv
    y: Iv

    def __len__(self):
        return len(self.x.lo)

    def take(self, idx) -> "PointsIv":
        return PointsIv(Iv(self.x.lo[idx], self.x.hi[idx]), Iv(self.y.lo[idx], self.y.hi[idx]))


def points_iv(K, points) -> PointsIv:
    """Enclosures of the points' coordinates (a :class:`PointsIv` passes through)."""
    if isinstance(points, PointsIv):
        return points
    xs = np.array([K.interval(p[0]) for p in points], dtype=float).reshape(-1, 2)
    ys = np.array([K.interval(p[1]) for p in points], dtype=float).reshape(-1, 2)
    return PointsIv(Iv(xs[:, 0], xs[:, 1]), Iv(ys[:, 0], ys[:, 1]))


def point_iv(K, p) -> tuple[Iv, Iv]:
    return scalar(K, p[0]), scalar(K, p[1])


# ----- deciding -------------------------------------------------------------------------------------------------
def decide(value: Iv, bound: Iv):
    """(signs, undecided) of value − bound: −1/+1 where the enclosure excludes 0."""
    diff = iv_sub(value, bound)
    signs = np.zeros(np.shape(diff.lo), dtype=np.int8)
    signs[diff.lo > 0] = 1
    signs[diff.hi < 0] = -1
    return signs, ~((diff.lo > 0) | (diff.hi < 0) | ((diff.lo == 0) & (diff.hi == 0)))


def resolve(signs, undecided, exact_sign):
    """Fill the undecided entries: ``exact_sign(index)`` → −1/0/1 for each index of ``np.argwhere(undecided)``
    (an int for 1-D arrays, a tuple otherwise).  Returns a new array of exact signs."""
    out = signs.copy()
    for idx in np.argwhere(undecided):
        key = int(idx[0]) if len(idx) == 1 else tuple(int(i) for i in idx)
        out[key] = exact_sign(key)
    return out


# ----- squared distances on intervals -------------------------------------------------------------------------
def _sq_norm(dx: Iv, dy: Iv) -> Iv:
    return iv_add(iv_sqr(dx), iv_sqr(dy))


def iv_sq_dist_point_point(P: PointsIv, qx: Iv, qy: Iv) -> Iv:
    """Enclosures of |p − q|²."""
    return _sq_norm(iv_sub(P.x, qx), iv_sub(P.y, qy))


def iv_sq_dist_point_segment(K, P: PointsIv, a, b) -> Iv:
    """Enclosures of |p − [a, b]|² (a, b kernel points).

    With t = (p − a)·d, d = b − a, L = |d|² (computed exactly, then enclosed): where t ≤ 0 or t ≥ L surely, the
    value is min(|p − a|², |p − b|²) (the nearer endpoint is then the right one); where 0 < t < L surely, it is
    ((p − a) × d)²/L; where undecided, the true value lies between the perpendicular distance (a lower bound: the
    line is closer than the segment) and the nearer endpoint (an upper bound)."""
    ax, ay = point_iv(K, a)
    bx, by = point_iv(K, b)
    ends = iv_min(iv_sq_dist_point_point(P, ax, ay), iv_sq_dist_point_point(P, bx, by))
    d = vsub(b, a)
    L_exact = dot(d, d)
    if K.sign(L_exact) == 0:
        return ends
    dx, dy = scalar(K, d[0]), scalar(K, d[1])
    L = scalar(K, L_exact)
    ex, ey = iv_sub(P.x, ax), iv_sub(P.y, ay)
    t = iv_add(iv_mul(ex, dx), iv_mul(ey, dy))
    c = iv_sub(iv_mul(ex, dy), iv_mul(ey, dx))
    perp = iv_div_pos(iv_sqr(c), Iv(np.full_like(t.lo, L.lo), np.full_like(t.lo, L.hi)))
    perp = Iv(np.maximum(perp.lo, 0.0), perp.hi)
    outside = (t.hi <= 0) | (t.lo >= L.hi)
    inside = (t.lo > 0) & (t.hi < L.lo)
    mixed = Iv(perp.lo, ends.hi)
    return iv_where(outside, ends, iv_where(inside, perp, mixed))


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


def _ge0(x: Iv) -> _Tri:
    return _Tri(x.lo >= 0, (x.lo >= 0) | (x.hi < 0))


def _gt0(x: Iv) -> _Tri:
    return _Tri(x.lo > 0, (x.lo > 0) | (x.hi <= 0))


def _iv_cross(ux: Iv, uy: Iv, vx: Iv, vy: Iv) -> Iv:
    return iv_sub(iv_mul(ux, vy), iv_mul(uy, vx))


def _in_ccw_sweep_iv(K, u, v, wx: Iv, wy: Iv) -> _Tri:
    """Vectorised closed :func:`~amapf_verify.geometry.predicates.in_ccw_sweep` for fixed kernel directions u, v
    (their case decided exactly once with K) and many interval directions w."""
    ux, uy = scalar(K, u[0]), scalar(K, u[1])
    vx, vy = scalar(K, v[0]), scalar(K, v[1])
    c = K.sign(cross(u, v))
    if c > 0:
        return _ge0(_iv_cross(ux, uy, wx, wy)) & _ge0(_iv_cross(wx, wy, vx, vy))
    if c < 0:
        return ~(_gt0(_iv_cross(vx, vy, wx, wy)) & _gt0(_iv_cross(wx, wy, ux, uy)))
    if K.sign(dot(u, v)) < 0:
        return _ge0(_iv_cross(ux, uy, wx, wy))
    n = np.shape(wx.lo)
    return _Tri(np.zeros(n, dtype=bool), np.zeros(n, dtype=bool))  # zero sweep: leave to the exact predicate


def iv_sq_dist_point_arc(K, P: PointsIv, arc: Arc) -> Iv:
    """Enclosures of |p − arc|²: (|p − c| − ρ)² where the ray c → p is surely in the arc's range, the nearer
    endpoint where surely not, and between the two (circle distance ≤ arc distance ≤ nearer endpoint) where the
    range test is undecided — which includes p at the centre (then both bounds equal ρ²)."""
    sx, sy = point_iv(K, arc.start)
    ends = iv_sq_dist_point_point(P, sx, sy)
    if is_point_arc(K, arc):
        return ends
    ex, ey = point_iv(K, arc.end)
    ends = iv_min(ends, iv_sq_dist_point_point(P, ex, ey))
    cx, cy = point_iv(K, arc.center)
    wx, wy = iv_sub(P.x, cx), iv_sub(P.y, cy)
    r = iv_sqrt(scalar(K, arc.radius_sq))
    d = iv_sqrt(_sq_norm(wx, wy))
    circle = iv_sqr(iv_sub(d, Iv(np.full_like(d.lo, r.lo), np.full_like(d.lo, r.hi))))
    u, v = vsub(arc.start, arc.center), vsub(arc.end, arc.center)
    member = _in_ccw_sweep_iv(K, u, v, wx, wy) if arc.ccw else _in_ccw_sweep_iv(K, v, u, wx, wy)
    sure_in = member.known & member.val
    sure_out = member.known & ~member.val
    mixed = Iv(circle.lo, ends.hi)
    return iv_where(sure_in, circle, iv_where(sure_out, ends, mixed))


# ----- the public filters ----------------------------------------------------------------------------------------
def compare_sq_dist_points_point(K, points, q, bound_sq):
    """sign(|p − q|² − bound_sq) for many points p: ``(signs, undecided)``."""
    P = points_iv(K, points)
    qx, qy = point_iv(K, q)
    return decide(iv_sq_dist_point_point(P, qx, qy), scalar(K, bound_sq))


def compare_sq_dist_points_segment(K, points, a, b, bound_sq):
    """sign(|p − [a, b]|² − bound_sq) for many points p: ``(signs, undecided)``."""
    return decide(iv_sq_dist_point_segment(K, points_iv(K, points), a, b), scalar(K, bound_sq))


def compare_sq_dist_points_arc(K, points, arc: Arc, bound_sq):
    """sign(|p − arc|² − bound_sq) for many points p: ``(signs, undecided)``."""
    return decide(iv_sq_dist_point_arc(K, points_iv(K, points), arc), scalar(K, bound_sq))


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
    bound = scalar(K, bound_sq)
    signs = np.zeros((n, n), dtype=np.int8)
    undecided = np.zeros((n, n), dtype=bool)
    mx, my = P.x.lo, P.y.lo
    with np.errstate(over="ignore", invalid="ignore"):
        wx = _up(P.x.hi - P.x.lo)
        wy = _up(P.y.hi - P.y.lo)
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
            d2 = _sq_norm(iv_sub(Iv(P.x.lo[gi], P.x.hi[gi]), Iv(P.x.lo[gj], P.x.hi[gj])),
                          iv_sub(Iv(P.y.lo[gi], P.y.hi[gi]), Iv(P.y.lo[gj], P.y.hi[gj])))
            s2, u2 = decide(d2, bound)
            s[ii, jj] = s2
            u[ii, jj] = u2
        signs[r] = np.where(upper, s, 0)
        undecided[r] = u
    return signs, undecided


def points_in_polygon(K, points, poly):
    """Point location for many points against one polygon: ``(location, undecided)`` with location −1 inside,
    +1 outside (decided entries; points on the boundary are always undecided, as are those for which an orientation
    or a y-comparison the crossing number needs is within rounding) — send undecided ones to
    :func:`~amapf_verify.geometry.polygons.point_in_polygon`."""
    P = points_iv(K, points)
    n = len(P)
    inside = np.zeros(n, dtype=bool)
    undecided = np.zeros(n, dtype=bool)
    m = len(poly)
    vx = [scalar(K, v[0]) for v in poly]
    vy = [scalar(K, v[1]) for v in poly]
    # above[i]: vertex i strictly above p (known where decided)
    above = [_gt0(iv_sub(Iv(np.full(n, y.lo), np.full(n, y.hi)), P.y)) for y in vy]
    for i in range(m):
        j = (i + 1) % m
        ai, bj = above[i], above[j]
        # skippable: both surely above, or both surely strictly below (p.y − v.y > 0)
        strictly_below_i = _gt0(iv_sub(P.y, Iv(np.full(n, vy[i].lo), np.full(n, vy[i].hi))))
        strictly_below_j = _gt0(iv_sub(P.y, Iv(np.full(n, vy[j].lo), np.full(n, vy[j].hi))))
        skip = ((ai.known & ai.val & bj.known & bj.val)
                | (strictly_below_i.known & strictly_below_i.val & strictly_below_j.known & strictly_below_j.val))
        known_sides = ai.known & bj.known
        straddle = known_sides & (ai.val != bj.val)
        dx, dy = iv_sub(vx[j], vx[i]), iv_sub(vy[j], vy[i])
        o = _iv_cross(Iv(np.full(n, dx.lo), np.full(n, dx.hi)), Iv(np.full(n, dy.lo), np.full(n, dy.hi)),
                      iv_sub(P.x, Iv(np.full(n, vx[i].lo), np.full(n, vx[i].hi))),
                      iv_sub(P.y, Iv(np.full(n, vy[i].lo), np.full(n, vy[i].hi))))
        o_pos, o_neg = o.lo > 0, o.hi < 0
        o_known = o_pos | o_neg
        relevant = ~skip
        undecided |= relevant & (~known_sides | ~o_known)
        flip = straddle & o_known & (o_pos == bj.val)
        inside ^= flip & ~undecided
    loc = np.where(inside, -1, 1).astype(np.int8)
    loc[undecided] = 0
    return loc, undecided
