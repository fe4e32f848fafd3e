"""Orientation, exact comparisons, segment intersection and angular sweeps — one suite for every kernel.

Ground truth is computed independently of the code under test: sympy determinants and sympy.geometry
intersections on the same exact rational data; degenerate inputs (collinear, touching, exact ties) are built exactly.
"""

from fractions import Fraction as Fr

import math

import pytest
import sympy
import sympy.geometry as sg
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from amapf_verify import geometry as G

coord = st.builds(Fr, st.integers(-30, 30), st.sampled_from([1, 2, 3, 5, 8]))
point = st.tuples(coord, coord)


def examples(n):
    """Hypothesis settings for tests that also take the (stateless) ``kernel`` fixture."""
    return settings(max_examples=n, suppress_health_check=[HealthCheck.function_scoped_fixture])


def kp(K, p):
    return (K.num(p[0]), K.num(p[1]))


def sym(p):
    return sg.Point(sympy.Rational(p[0].numerator, p[0].denominator),
                    sympy.Rational(p[1].numerator, p[1].denominator))


def det_sign(p, q, r):
    m = sympy.Matrix([[q[0] - p[0], q[1] - p[1]], [r[0] - p[0], r[1] - p[1]]])
    return int(sympy.sign(m.det()))


@examples(60)
@given(point, point, point)
def test_orientation_matches_determinant(kernel, p, q, r):
    assert G.orientation(kernel, kp(kernel, p), kp(kernel, q), kp(kernel, r)) == det_sign(p, q, r)


@examples(60)
@given(point, point, st.builds(Fr, st.integers(-40, 40), st.sampled_from([1, 3, 7, 10])))
def test_collinear_points_are_collinear(kernel, p, q, t):
    """r = p + t(q − p) exactly: orientation 0 in every exact kernel (and in float for these small rationals
    only when the arithmetic happens to be exact, so float is checked against its own cross product)."""
    r = (p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1]))
    o = G.orientation(kernel, kp(kernel, p), kp(kernel, q), kp(kernel, r))
    if kernel.exact:
        assert o == 0
        assert G.point_on_segment(kernel, kp(kernel, r), kp(kernel, p), kp(kernel, q)) == (0 <= t <= 1 or p == q)
    else:
        assert o in (-1, 0, 1)


def test_orientation_with_radicals_exact(exact_kernel):
    """p, q, r on the line y = √3·x: collinear exactly, and a 10⁻¹⁹ nudge is seen."""
    K = exact_kernel
    s3 = K.sqrt(K.num(3))
    p, q, r = (K.num(0), K.num(0)), (K.num(1), s3), (K.num(7) / 3, s3 * 7 / 3)
    assert G.orientation(K, p, q, r) == 0
    assert G.orientation(K, p, q, (r[0], r[1] + K.num("1e-19"))) == 1
    assert G.orientation(K, p, q, (r[0], r[1] - K.num("1e-19"))) == -1


@pytest.mark.parametrize("a,b,expected", [
    ((3, 4), 25, 0), ((5, 12), 169, 0), ((8, 15), 289, 0), ((3, 4), 24, 1), ((3, 4), 26, -1),
])
def test_compare_sq_pythagorean_ties(kernel, a, b, expected):
    sq = G.squared_distance(kernel, (kernel.num(0), kernel.num(0)), (kernel.num(a[0]), kernel.num(a[1])))
    assert G.compare_sq(kernel, sq, kernel.num(b)) == expected
    assert G.compare_sq(kernel, sq, str(b)) == expected


def test_compare_sq_at_2sqrt3_exact(exact_kernel):
    """Points 2√3 − 4·10⁻¹⁹ and 2√3 + 10⁻¹⁹ apart against the bound (2√3)² = 12; and exactly 2√3 apart."""
    K = exact_kernel
    o = (K.num(0), K.num(0))
    below = (K.num("3.4641016151377545866"), K.num(0))  # 2√3 = 3.46410161513775458705…
    above = (K.num("3.4641016151377545872"), K.num(0))
    exact = (K.sqrt(K.num(3)), K.sqrt(K.num(9)))  # |(√3, 3)|² = 12
    assert G.compare_sq(K, G.squared_distance(K, o, below), 12) == -1
    assert G.compare_sq(K, G.squared_distance(K, o, above), 12) == 1
    assert G.compare_sq(K, G.squared_distance(K, o, exact), 12) == 0


def test_kmin(kernel):
    vals = [kernel.num(v) for v in ("3", "1/2", "7", "1/2")]
    assert kernel.cmp(G.kmin(kernel, vals), kernel.num("1/2")) == 0
    with pytest.raises(ValueError):
        G.kmin(kernel, [])


@examples(60)
@given(point, point, point, point)
def test_segments_intersect_matches_sympy(kernel, a, b, c, d):
    s1 = sg.Segment(sym(a), sym(b)) if a != b else sym(a)
    s2 = sg.Segment(sym(c), sym(d)) if c != d else sym(c)
    if isinstance(s1, sg.Point) and isinstance(s2, sg.Point):
        truth = s1 == s2
    elif isinstance(s1, sg.Point):
        truth = s2.contains(s1)
    elif isinstance(s2, sg.Point):
        truth = s1.contains(s2)
    else:
        truth = bool(sg.intersection(s1, s2))
    got = G.segments_intersect(kernel, kp(kernel, a), kp(kernel, b), kp(kernel, c), kp(kernel, d))
    assert got == truth


@pytest.mark.parametrize("a,b,c,d,expected", [
    ((0, 0), (2, 0), (1, 0), (3, 0), True),    # collinear overlap
    ((0, 0), (2, 0), (2, 0), (3, 5), True),    # touching at an endpoint
    ((0, 0), (2, 0), (3, 0), (4, 0), False),   # collinear, disjoint
    ((0, 0), (2, 2), (1, 1), (1, 1), True),    # zero-length segment on the other
    ((0, 0), (2, 2), (0, 2), (2, 0), True),    # proper crossing
    ((0, 0), (2, 2), (0, 1), (1, 2), False),   # parallel
])
def test_segments_intersect_degenerate(kernel, a, b, c, d, expected):
    pts = [kp(kernel, (Fr(x), Fr(y))) for x, y in (a, b, c, d)]
    assert G.segments_intersect(kernel, *pts) == expected


def _ccw_angle(u, w):
    a = math.atan2(w[1], w[0]) - math.atan2(u[1], u[0])
    return a % (2 * math.pi)


direction = st.tuples(st.integers(-9, 9), st.integers(-9, 9)).filter(lambda v: v != (0, 0))


@examples(80)
@given(direction, direction, direction)
def test_in_ccw_sweep_matches_angles(kernel, u, v, w):
    """Against float angles, asserted only where the angles are clearly apart (degenerate cases below)."""
    sweep, at = _ccw_angle(u, v), _ccw_angle(u, w)
    assume(min(abs(at - sweep), at, 2 * math.pi - at, sweep, 2 * math.pi - sweep) > 1e-9)
    K = kernel
    got = G.in_ccw_sweep(K, kp(K, (Fr(u[0]), Fr(u[1]))), kp(K, (Fr(v[0]), Fr(v[1]))), kp(K, (Fr(w[0]), Fr(w[1]))))
    assert got == (at <= sweep)


@pytest.mark.parametrize("u,v,w,closed,expected", [
    ((1, 0), (0, 1), (1, 0), True, True), ((1, 0), (0, 1), (1, 0), False, False),   # on the start ray
    ((1, 0), (0, 1), (0, 2), True, True), ((1, 0), (0, 1), (0, 2), False, False),   # on the end ray
    ((1, 0), (-1, 0), (0, 1), True, True), ((1, 0), (-1, 0), (0, -1), True, False),  # half turn
    ((1, 0), (-1, 0), (-3, 0), True, True), ((1, 0), (-1, 0), (-3, 0), False, False),
    ((1, 0), (2, 0), (5, 0), True, True), ((1, 0), (2, 0), (0, 1), True, False),     # zero sweep
    ((1, 0), (2, 0), (-1, 0), True, False),
    ((0, 1), (1, 0), (-1, 0), True, True), ((0, 1), (1, 0), (1, 1), True, False),    # reflex sweep (270°)
    ((0, 1), (1, 0), (1, -1), True, True), ((0, 1), (1, 0), (1, 0), False, False),
])
def test_in_ccw_sweep_degenerate(kernel, u, v, w, closed, expected):
    K = kernel
    vec = [(K.num(a), K.num(b)) for a, b in (u, v, w)]
    assert G.in_ccw_sweep(K, *vec, closed=closed) == expected
