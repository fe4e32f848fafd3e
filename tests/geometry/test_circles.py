"""Circle constructions — crossings, points at a distance, tangents, bitangents — for every kernel.

Every constructed point is checked by substituting it into the defining equations in the symbolic reference
(on the circle: |x − c|² = ρ² exactly; on the segment: collinear and between; tangent: radius ⊥ tangent line),
and the counts against sympy.geometry's own intersections — independent of the construction formulas.
"""

import math
from fractions import Fraction as Fr

import pytest
import sympy
import sympy.geometry as sg
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from amapf_verify import geometry as G
from amapf_verify.geometry import Arc

coord = st.builds(Fr, st.integers(-12, 12), st.sampled_from([1, 2, 3]))
point = st.tuples(coord, coord)
radius_sq = st.sampled_from([Fr(1), Fr(4), Fr(5), Fr(12), Fr(25, 4), Fr(2)])


def examples(n):
    return settings(max_examples=n, suppress_health_check=[HealthCheck.function_scoped_fixture])


def kp(K, p):
    return (K.num(p[0]), K.num(p[1]))


def rp(K, R, p):
    """A kernel point in the reference kernel (exactly, through its text)."""
    return (R.num(K.to_str(p[0])), R.num(K.to_str(p[1])))


def rat(x):
    return sympy.Rational(x.numerator, x.denominator)


def on_circle(K, R, p, c, rho_sq):
    q = rp(K, R, p)
    val = (q[0] - rat(c[0])) ** 2 + (q[1] - rat(c[1])) ** 2 - rat(rho_sq)
    if K.exact:
        return R.sign(sympy.expand(val)) == 0
    return abs(float(val)) < 1e-9


def sympy_segment_circle_count(a, b, c, rho_sq):
    """Number of common points of the closed segment and the circle (sympy.geometry), tangency included."""
    circle = sg.Circle(sg.Point(rat(c[0]), rat(c[1])), sympy.sqrt(rat(rho_sq)))
    if a == b:
        return int(circle.encloses_point(sg.Point(*map(rat, a))) is False
                   and sympy.simplify(sg.Point(*map(rat, a)).distance(circle.center) ** 2 - rat(rho_sq)) == 0)
    return len(sg.intersection(sg.Segment(sg.Point(*map(rat, a)), sg.Point(*map(rat, b))), circle))


@examples(25)
@given(point, point, point, radius_sq)
def test_points_at_distance_on_segment(kernel, reference, a, b, c, rho_sq):
    K, R = kernel, reference
    pts = G.point_on_segment_at_distance(K, kp(K, a), kp(K, b), kp(K, c), K.num(rho_sq))
    for p in pts:
        assert on_circle(K, R, p, c, rho_sq)
    if K.exact:
        assert len(pts) == sympy_segment_circle_count(a, b, c, rho_sq)
        ts = G.segment_params_at_distance(K, kp(K, a), kp(K, b), kp(K, c), K.num(rho_sq))
        assert all(K.sign(t) >= 0 and K.cmp(t, 1) <= 0 for t in ts)
        assert all(K.cmp(ts[i], ts[i + 1]) < 0 for i in range(len(ts) - 1))


@examples(50)
@given(point, point, point, radius_sq)
def test_segment_circle_crossings(kernel, reference, a, b, c, rho_sq):
    K, R = kernel, reference
    out = G.segment_circle_crossings(K, kp(K, a), kp(K, b), kp(K, c), K.num(rho_sq))
    for t, p, kind in out:
        assert on_circle(K, R, p, c, rho_sq)
        # the label from the side a little before/after the crossing (floats, clear of the tangency case)
        tf = K.to_float(t)
        ax, ay, bx, by, cx, cy = map(float, (*a, *b, *c))
        f = lambda s: (ax + s * (bx - ax) - cx) ** 2 + (ay + s * (by - ay) - cy) ** 2 - float(rho_sq)  # noqa: E731
        h = 1e-6
        if kind == "enter":
            assert f(tf - h) > 0 or f(tf + h) < 0
        else:
            assert f(tf - h) < 0 or f(tf + h) > 0
    assert [K.to_float(t) for t, _, _ in out] == sorted(K.to_float(t) for t, _, _ in out)


def test_segment_circle_degenerate(kernel):
    K = kernel
    o = kp(K, (0, 0))
    # tangent: touches at (0, 2) but never enters the open disc → no crossing, one point at distance 2
    assert G.segment_circle_crossings(K, kp(K, (-3, 2)), kp(K, (3, 2)), o, K.num(4)) == []
    pts = G.point_on_segment_at_distance(K, kp(K, (-3, 2)), kp(K, (3, 2)), o, K.num(4))
    assert len(pts) == 1 and G.points_equal(K, pts[0], kp(K, (0, 2)))
    # starting on the circle and going in: enters at t = 0; ending on it from inside: leaves at t = 1
    out = G.segment_circle_crossings(K, kp(K, (2, 0)), kp(K, (-2, 0)), o, K.num(4))
    assert [(K.to_float(t), kind) for t, _, kind in out] == [(0.0, "enter"), (1.0, "leave")]
    # Pythagorean: from (−5, 3) to (5, 3) against radius 5 → (∓4, 3)
    out = G.segment_circle_crossings(K, kp(K, (-5, 3)), kp(K, (5, 3)), o, K.num(25))
    assert [kind for _, _, kind in out] == ["enter", "leave"]
    assert G.points_equal(K, out[0][1], kp(K, (-4, 3))) and G.points_equal(K, out[1][1], kp(K, (4, 3)))
    # zero-length segment
    assert G.segment_circle_crossings(K, o, o, o, K.num(0)) == []
    assert len(G.point_on_segment_at_distance(K, kp(K, (3, 4)), kp(K, (3, 4)), o, K.num(25))) == 1


def test_point_at_distance_2_with_radicals_exact(exact_kernel):
    """Eq. 9: the point of a segment with irrational ends at distance exactly 2 from τ; a nested radical."""
    K = exact_kernel
    s3 = K.sqrt(K.num(3))
    a, b, tau = (s3, K.num(-5)), (s3, K.num(5)), (K.num(0), K.num(0))
    pts = G.point_on_segment_at_distance(K, a, b, tau, K.num(4))
    assert len(pts) == 2
    for p in pts:
        assert K.cmp(G.squared_distance(K, p, tau), K.num(4)) == 0
        assert K.cmp(p[0], s3) == 0
    assert K.cmp(pts[0][1], K.num(-1)) == 0 and K.cmp(pts[1][1], K.num(1)) == 0


# ----- circles, arcs -------------------------------------------------------------------------------------------
RIM5 = [(3, 4), (4, 3), (-3, 4), (-4, 3), (-3, -4), (-4, -3), (3, -4), (4, -3), (5, 0), (0, 5), (-5, 0), (0, -5)]


def _angle_from(u, w, ccw):
    a = (math.atan2(w[1], w[0]) - math.atan2(u[1], u[0])) % (2 * math.pi)
    return a if ccw else (2 * math.pi - a) % (2 * math.pi)


@examples(50)
@given(st.sampled_from(RIM5), st.sampled_from(RIM5), st.booleans(), point, radius_sq)
def test_arc_circle_crossings(kernel, reference, s, e, ccw, c, rho_sq):
    K, R = kernel, reference
    arc = Arc(kp(K, (0, 0)), kp(K, s), kp(K, e), ccw)
    out = G.arc_circle_crossings(K, arc, kp(K, c), K.num(rho_sq))
    angles = []
    for t, p, kind in out:
        assert on_circle(K, R, p, c, rho_sq)
        assert on_circle(K, R, p, (0, 0), 25)
        angles.append(_angle_from(s, (K.to_float(p[0]), K.to_float(p[1])), ccw))
        # label: move a little along the arc and see which side of the circle we are
        a0 = math.atan2(K.to_float(p[1]), K.to_float(p[0]))
        h = 1e-6 * (1 if ccw else -1)
        g = lambda ang: (5 * math.cos(ang) - float(c[0])) ** 2 + (5 * math.sin(ang) - float(c[1])) ** 2 \
            - float(rho_sq)  # noqa: E731
        assert (g(a0 + h) < 0) == (kind == "enter") or abs(g(a0 + h)) < 1e-9
    assert angles == sorted(angles)
    ts = [K.to_float(t) for t, _, _ in out]
    assert ts == sorted(ts) and all(-1e-12 <= t <= 1 + 1e-12 for t in ts)


def test_circle_circle_points(kernel):
    K = kernel
    o = kp(K, (0, 0))
    pts = G.circle_circle_points(K, o, K.num(25), kp(K, (8, 0)), K.num(25))   # meet at (4, ±3)
    assert [tuple(map(K.to_float, p)) for p in pts] == [(4.0, 3.0), (4.0, -3.0)]
    assert len(G.circle_circle_points(K, o, K.num(4), kp(K, (4, 0)), K.num(4))) == 1  # externally tangent
    assert G.circle_circle_points(K, o, K.num(1), kp(K, (5, 0)), K.num(1)) == []
    assert G.circle_circle_points(K, o, K.num(1), o, K.num(1)) == []  # concentric


def test_arc_points_at_distance(kernel):
    K = kernel
    arc = Arc(kp(K, (0, 0)), kp(K, (5, 0)), kp(K, (-5, 0)), True)  # upper half of radius 5
    pts = G.arc_points_at_distance(K, arc, kp(K, (8, 0)), K.num(25))
    assert len(pts) == 1 and G.points_equal(K, pts[0], kp(K, (4, 3)))
    cw = Arc(kp(K, (0, 0)), kp(K, (-5, 0)), kp(K, (5, 0)), True)  # lower half
    pts = G.arc_points_at_distance(K, cw, kp(K, (8, 0)), K.num(25))
    assert len(pts) == 1 and G.points_equal(K, pts[0], kp(K, (4, -3)))
    with pytest.raises(ValueError):
        G.arc_points_at_distance(K, arc, kp(K, (0, 0)), K.num(25))


# ----- tangents ---------------------------------------------------------------------------------------------------
@examples(40)
@given(point, point, st.sampled_from([Fr(1), Fr(2), Fr(1, 2), Fr(3)]))
def test_tangents_point_circle(kernel, reference, p, c, rho):
    K, R = kernel, reference
    pts = G.tangents_point_circle(K, kp(K, p), kp(K, c), K.num(rho))
    d_sq = (p[0] - c[0]) ** 2 + (p[1] - c[1]) ** 2
    if d_sq < rho * rho:
        assert pts == []
        return
    assert len(pts) == 2
    for t in pts:
        assert on_circle(K, R, t, c, rho * rho)
        q = rp(K, R, t)
        perp = (q[0] - rat(c[0])) * (q[0] - rat(p[0])) + (q[1] - rat(c[1])) * (q[1] - rat(p[1]))
        if K.exact:
            assert R.sign(sympy.expand(perp)) == 0
        else:
            assert abs(float(perp)) < 1e-9
    if d_sq > rho * rho and K.exact:
        assert G.orientation(K, kp(K, c), kp(K, p), pts[0]) == 1
        assert G.orientation(K, kp(K, c), kp(K, p), pts[1]) == -1


@pytest.mark.parametrize("c2,r1,r2,outer,inner", [
    ((6, 0), 1, 2, 2, 2),   # apart: 4
    ((3, 0), 1, 2, 2, 1),   # externally tangent: 2 outer + the touching point
    ((2, 0), 1, 2, 2, 0),   # overlapping: outer only
    ((1, 0), 1, 2, 1, 0),   # internally tangent: one outer (zero length)
    ((0, 0), 1, 2, 0, 0),   # concentric
    ((5, 0), 2, 2, 2, 2),   # equal radii
])
def test_bitangents(kernel, reference, c2, r1, r2, outer, inner):
    K, R = kernel, reference
    c1 = (0, 0)
    segs = G.bitangents(K, kp(K, c1), K.num(r1), kp(K, c2), K.num(r2))
    kinds = [k for _, _, k in segs]
    assert kinds.count("outer") == outer and kinds.count("inner") == inner
    for t1, t2, kind in segs:
        assert on_circle(K, R, t1, c1, r1 * r1)
        assert on_circle(K, R, t2, c2, r2 * r2)
        q1, q2 = rp(K, R, t1), rp(K, R, t2)
        d = (q2[0] - q1[0], q2[1] - q1[1])
        for q, c in ((q1, c1), (q2, c2)):  # the segment is perpendicular to both radii
            val = d[0] * (q[0] - c[0]) + d[1] * (q[1] - c[1])
            assert (R.sign(sympy.expand(val)) == 0) if K.exact else abs(float(val)) < 1e-9


def test_bitangents_with_radical_radius_exact(exact_kernel):
    K = exact_kernel
    r = K.sqrt(K.num(2))
    segs = G.bitangents(K, (K.num(0), K.num(0)), r, (K.num(4), K.num(0)), r)
    assert len(segs) == 4
    for t1, t2, _ in segs:
        assert K.cmp(G.squared_distance(K, t1, (K.num(0), K.num(0))), K.num(2)) == 0
        assert K.cmp(G.squared_distance(K, t2, (K.num(4), K.num(0))), K.num(2)) == 0
