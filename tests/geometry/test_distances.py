"""Squared distances point/segment/arc — one suite for every kernel.

Ground truth: sympy.geometry for point–segment; for arcs an independent construction (nearest circle point along
the ray, membership from float angles where clearly decided) and, for segment–arc and arc–arc, dense sampling
with the Lipschitz bound |d(x, y) − d(x', y')| ≤ |x − x'| + |y − y'|.  Degenerate cases (touching, tangent, exact
bound, zero length, point at the centre) are built exactly.
"""

import math
from fractions import Fraction as Fr

import numpy as np
from scipy.spatial import cKDTree
import pytest
import sympy
import sympy.geometry as sg
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from amapf_verify import geometry as G
from amapf_verify.geometry import Arc

coord = st.builds(Fr, st.integers(-30, 30), st.sampled_from([1, 2, 3, 5]))
point = st.tuples(coord, coord)
# rational points on circles of radius 5 and 13 (Pythagorean triples), so arcs have exact rational data
RIM5 = sorted({(sx * a, sy * b) for a, b in ((3, 4), (4, 3), (5, 0), (0, 5)) for sx in (1, -1) for sy in (1, -1)})
RIM13 = sorted({(sx * a, sy * b) for a, b in ((5, 12), (12, 5), (13, 0), (0, 13)) for sx in (1, -1)
                for sy in (1, -1)})


def examples(n):
    return settings(max_examples=n, suppress_health_check=[HealthCheck.function_scoped_fixture])


@st.composite
def arcs(draw):
    cx, cy = draw(st.integers(-10, 10)), draw(st.integers(-10, 10))
    rim = draw(st.sampled_from([RIM5, RIM13]))
    scale = draw(st.sampled_from([Fr(1), Fr(1, 2), Fr(2, 5)]))
    s, e = draw(st.sampled_from(rim)), draw(st.sampled_from(rim))
    ccw = draw(st.booleans())
    return ((Fr(cx), Fr(cy)), (cx + scale * s[0], cy + scale * s[1]), (cx + scale * e[0], cy + scale * e[1]), ccw)


def kp(K, p):
    return (K.num(p[0]), K.num(p[1]))


def karc(K, a):
    return Arc(kp(K, a[0]), kp(K, a[1]), kp(K, a[2]), a[3])


def to_ref(K, R, x):
    return R.num(K.to_str(x))


def assert_same(K, R, got, truth):
    """Exact kernels: exactly equal; float: close."""
    if K.exact:
        assert R.sign(to_ref(K, R, got) - truth) == 0, (K.to_str(got), truth)
    else:
        assert math.isclose(K.to_float(got), float(truth), rel_tol=1e-9, abs_tol=1e-9)


def rat(x):
    return sympy.Rational(x.numerator, x.denominator)


def spt(p):
    return sg.Point(rat(p[0]), rat(p[1]))


# ----- point–segment -------------------------------------------------------------------------------------------
@examples(60)
@given(point, point, point)
def test_point_segment_matches_sympy(kernel, reference, p, a, b):
    truth = spt(p).distance(spt(a)) ** 2 if a == b else sg.Segment(spt(a), spt(b)).distance(spt(p)) ** 2
    got = G.sq_dist_point_segment(kernel, kp(kernel, p), kp(kernel, a), kp(kernel, b))
    assert_same(kernel, reference, got, truth)


def test_point_segment_degenerate(kernel):
    K = kernel
    z = kp(K, (0, 0))
    assert K.sign(G.sq_dist_point_segment(K, kp(K, (1, 0)), z, kp(K, (2, 0)))) == 0  # on the segment
    assert K.cmp(G.sq_dist_point_segment(K, kp(K, (3, 0)), z, kp(K, (2, 0))), K.num(1)) == 0  # beyond the end
    assert K.cmp(G.sq_dist_point_segment(K, kp(K, (3, 4)), z, z), K.num(25)) == 0  # zero-length segment
    # exactly at the bound 2: the foot of (1, 2) on [(−5, 0), (5, 0)]
    assert G.compare_sq(K, G.sq_dist_point_segment(K, kp(K, (1, 2)), kp(K, (-5, 0)), kp(K, (5, 0))), 4) == 0


def test_point_segment_radical_endpoints(exact_kernel):
    """A segment with irrational ends at exactly distance 2 from a point: tangent to the circle |x| = 2."""
    K = exact_kernel
    s3 = K.sqrt(K.num(3))
    a, b = (K.num(2), -s3), (K.num(2), s3 * 5)
    assert G.compare_sq(K, G.sq_dist_point_segment(K, (K.num(0), K.num(0)), a, b), 4) == 0


@examples(40)
@given(point, point, point, point)
def test_segment_segment(kernel, reference, a, b, c, d):
    def seg(u, v):
        return spt(u) if u == v else sg.Segment(spt(u), spt(v))

    s1, s2 = seg(a, b), seg(c, d)
    if isinstance(s1, sg.Segment) and isinstance(s2, sg.Segment) and sg.intersection(s1, s2):
        truth = sympy.Integer(0)
    else:
        def pd(p, s):
            return p.distance(s) ** 2 if isinstance(s, sg.Point) else s.distance(p) ** 2
        truth = min(pd(spt(a), s2), pd(spt(b), s2), pd(spt(c), s1), pd(spt(d), s1))
    got = G.sq_dist_segment_segment(kernel, *(kp(kernel, p) for p in (a, b, c, d)))
    assert_same(kernel, reference, got, truth)


# ----- point–arc -------------------------------------------------------------------------------------------------
def _angle_from(u, w, ccw):
    a = (math.atan2(w[1], w[0]) - math.atan2(u[1], u[0])) % (2 * math.pi)
    return a if ccw else (2 * math.pi - a) % (2 * math.pi)


@examples(80)
@given(arcs(), point)
def test_point_arc_independent(kernel, reference, arc, p):
    c, s, e, ccw = arc
    R = reference
    ends = min(spt(p).distance(spt(s)) ** 2, spt(p).distance(spt(e)) ** 2)
    r = spt(s).distance(spt(c))
    dc = spt(p).distance(spt(c))
    circle = (dc - r) ** 2
    u = (float(s[0] - c[0]), float(s[1] - c[1]))
    w = (float(p[0] - c[0]), float(p[1] - c[1]))
    got = G.sq_dist_point_arc(kernel, kp(kernel, p), karc(kernel, arc))
    if s == e:
        return assert_same(kernel, R, got, spt(p).distance(spt(s)) ** 2)
    if w == (0.0, 0.0):
        return assert_same(kernel, R, got, r ** 2)
    sweep = _angle_from(u, (float(e[0] - c[0]), float(e[1] - c[1])), ccw)
    at = _angle_from(u, w, ccw)
    assume(min(abs(at - sweep), at, 2 * math.pi - at) > 1e-9)
    truth = sympy.Min(circle, ends) if at <= sweep else ends
    assert_same(kernel, R, got, truth)


def test_point_arc_degenerate(kernel):
    K = kernel
    quarter = Arc(kp(K, (0, 0)), kp(K, (2, 0)), kp(K, (0, 2)), True)
    assert K.cmp(G.sq_dist_point_arc(K, kp(K, (0, 0)), quarter), K.num(4)) == 0  # at the centre: ρ²
    assert K.sign(G.sq_dist_point_arc(K, kp(K, (0, 2)), quarter)) == 0  # on the end point
    assert K.cmp(G.sq_dist_point_arc(K, kp(K, (4, 0)), quarter), K.num(4)) == 0  # on the start ray
    assert K.cmp(G.sq_dist_point_arc(K, kp(K, (0, -2)), quarter), K.num(8)) == 0  # outside the range: end
    cw = Arc(kp(K, (0, 0)), kp(K, (2, 0)), kp(K, (0, 2)), False)  # the long way round, 270°
    assert K.cmp(G.sq_dist_point_arc(K, kp(K, (0, -5)), cw), K.num(9)) == 0
    point_arc = Arc(kp(K, (0, 0)), kp(K, (2, 0)), kp(K, (2, 0)), True)  # zero length
    assert K.cmp(G.sq_dist_point_arc(K, kp(K, (-2, 0)), point_arc), K.num(16)) == 0


# ----- segment–arc and arc–arc: sampling bounds ------------------------------------------------------------------
def _arc_samples(arc, n=4000):
    c, s, e, ccw = [tuple(map(float, v)) if isinstance(v, tuple) else v for v in arc]
    r = math.hypot(s[0] - c[0], s[1] - c[1])
    a0 = math.atan2(s[1] - c[1], s[0] - c[0])
    sweep = _angle_from((s[0] - c[0], s[1] - c[1]), (e[0] - c[0], e[1] - c[1]), ccw)
    t = np.linspace(0.0, sweep, n) * (1 if ccw else -1) + a0
    return np.stack([c[0] + r * np.cos(t), c[1] + r * np.sin(t)], axis=1), r * sweep / (n - 1)


def _seg_samples(a, b, n=2000):
    a, b = np.array(a, dtype=float), np.array(b, dtype=float)
    t = np.linspace(0.0, 1.0, n)[:, None]
    return a + t * (b - a), float(np.hypot(*(b - a))) / (n - 1)


def _assert_sampled(got_sq, X, hx, Y, hy):
    d = float(cKDTree(Y).query(X)[0].min())
    got = math.sqrt(max(got_sq, 0.0))
    assert got <= d + 1e-7
    assert got >= d - (hx + hy) / 2 - 1e-7


@examples(40)
@given(point, point, arcs())
def test_segment_arc_against_sampling(kernel, a, b, arc):
    got = G.sq_dist_segment_arc(kernel, kp(kernel, a), kp(kernel, b), karc(kernel, arc))
    X, hx = _seg_samples(a, b)
    Y, hy = _arc_samples(arc)
    _assert_sampled(kernel.to_float(got), X, hx, Y, hy)


@examples(25)
@given(arcs(), arcs())
def test_arc_arc_against_sampling(kernel, arc1, arc2):
    got = G.sq_dist_arc_arc(kernel, karc(kernel, arc1), karc(kernel, arc2))
    X, hx = _arc_samples(arc1)
    Y, hy = _arc_samples(arc2)
    _assert_sampled(kernel.to_float(got), X, hx, Y, hy)


def test_segment_arc_tangent_and_touching(kernel):
    K = kernel
    arc = Arc(kp(K, (0, 0)), kp(K, (2, 0)), kp(K, (-2, 0)), True)  # upper half circle
    # tangent at the top: exactly 0
    assert K.sign(G.sq_dist_segment_arc(K, kp(K, (-3, 2)), kp(K, (3, 2)), arc)) == 0
    assert G.segment_meets_arc(K, kp(K, (-3, 2)), kp(K, (3, 2)), arc)
    # parallel line one unit higher: distance exactly 1 (the common normal through the centre)
    assert K.cmp(G.sq_dist_segment_arc(K, kp(K, (-3, 3)), kp(K, (3, 3)), arc), K.num(1)) == 0
    # below the centre the nearest points are the arc's ends
    assert K.cmp(G.sq_dist_segment_arc(K, kp(K, (-3, -1)), kp(K, (3, -1)), arc), K.num(1)) == 0
    # a segment inside the circle, under the arc: its ends are nearest, (2 − √2)² = 6 − 4√2 (the foot of the
    # centre is farthest)
    got = G.sq_dist_segment_arc(K, kp(K, (-1, 1)), kp(K, (1, 1)), arc)
    if K.exact:
        assert K.cmp(got, K.num("6 - 4*sqrt(2)")) == 0
    else:
        assert math.isclose(got, 6 - 4 * math.sqrt(2), rel_tol=1e-12)
    # zero-length segment at the centre
    assert K.cmp(G.sq_dist_segment_arc(K, kp(K, (0, 0)), kp(K, (0, 0)), arc), K.num(4)) == 0


def test_arc_arc_tangent_and_concentric(kernel):
    K = kernel
    a1 = Arc(kp(K, (0, 0)), kp(K, (0, -2)), kp(K, (0, 2)), True)   # right half of radius 2
    a2 = Arc(kp(K, (5, 0)), kp(K, (5, 3)), kp(K, (5, -3)), True)   # left half of radius 3 round (5, 0)
    assert K.sign(G.sq_dist_arc_arc(K, a1, a2)) == 0                    # externally tangent at (2, 0)
    a3 = Arc(kp(K, (6, 0)), kp(K, (6, 3)), kp(K, (6, -3)), True)
    assert K.cmp(G.sq_dist_arc_arc(K, a1, a3), K.num(1)) == 0            # gap 1 along the centre line
    inner = Arc(kp(K, (0, 0)), kp(K, (1, 0)), kp(K, (0, 1)), True)
    outer = Arc(kp(K, (0, 0)), kp(K, (0, 3)), kp(K, (-3, 0)), True)
    assert K.cmp(G.sq_dist_arc_arc(K, inner, outer), K.num(4)) == 0      # concentric, ranges touch at 90°
    far = Arc(kp(K, (0, 0)), kp(K, (0, -3)), kp(K, (3, 0)), True)
    assert K.cmp(G.sq_dist_arc_arc(K, far, inner), K.num(4)) == 0        # concentric, touch at 0°


def test_arc_arc_tangent_radical_exact(exact_kernel):
    """Circles of radius √2 round (0, 0) and (2, 2) touch at (1, 1): arcs through it are at distance 0; moved
    apart by 10⁻¹⁸ they are not."""
    K = exact_kernel
    s2 = K.sqrt(K.num(2))
    a1 = Arc((K.num(0), K.num(0)), (s2, K.num(0)), (K.num(0), s2), True)
    a2 = Arc((K.num(2), K.num(2)), (K.num(2) - s2, K.num(2)), (K.num(2), K.num(2) - s2), True)
    assert K.sign(G.sq_dist_arc_arc(K, a1, a2)) == 0
    d = K.num("1e-18")
    a3 = Arc((K.num(2) + d, K.num(2)), (K.num(2) + d - s2, K.num(2)), (K.num(2) + d, K.num(2) - s2), True)
    assert K.sign(G.sq_dist_arc_arc(K, a1, a3)) > 0
