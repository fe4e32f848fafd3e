"""The certifier's exact distances against sympy (ground truth), and against the geometry package (two
independent implementations must agree exactly)."""

from fractions import Fraction

import sympy
from hypothesis import given, settings
from hypothesis import strategies as st

from amapf_verify import geometry
from amapf_verify.certify.distance import (point_in_polygon, sq_dist_point_arc, sq_dist_point_segment,
                                           sq_dist_segment_arc, sq_dist_segment_segment)
from amapf_verify.certify.motion import ArcP, sq
from amapf_verify.numbers import get_kernel

K = get_kernel("exact")
coord = st.fractions(-6, 6, max_denominator=7)
point = st.tuples(coord, coord)


def kp(p):
    return (K.num(p[0]), K.num(p[1]))


def sp(p):
    return sympy.Point2D(sympy.Rational(p[0].numerator, p[0].denominator),
                         sympy.Rational(p[1].numerator, p[1].denominator))


def same(truth, got):
    """sympy's exact value equals the certifier's (read through its exact text)."""
    return sympy.simplify(truth - sympy.sympify(K.to_str(got))) == 0


@settings(max_examples=60)
@given(p=point, a=point, b=point)
def test_point_segment_matches_sympy(p, a, b):
    got = sq_dist_point_segment(K, kp(p), kp(a), kp(b))
    truth = sp(p).distance(sp(a)) ** 2 if a == b else sympy.Segment2D(sp(a), sp(b)).distance(sp(p)) ** 2
    assert same(truth, got)


@settings(max_examples=30)
@given(a=point, b=point, c=point, d=point)
def test_segment_segment_matches_sympy(a, b, c, d):
    got = sq_dist_segment_segment(K, kp(a), kp(b), kp(c), kp(d))
    if a == b or c == d:
        return
    s1, s2 = sympy.Segment2D(sp(a), sp(b)), sympy.Segment2D(sp(c), sp(d))
    if s1.intersection(s2):
        truth = 0
    else:
        truth = min((s2.distance(sp(a)) ** 2, s2.distance(sp(b)) ** 2, s1.distance(sp(c)) ** 2,
                     s1.distance(sp(d)) ** 2), key=lambda e: sympy.N(e, 50))
    assert same(truth, got)


def arc_of(c, t1, t2, rho, ccw):
    """An arc round c of radius rho between two rational points of its circle."""
    def on(t):
        den = 1 + t * t
        return (c[0] + rho * (1 - t * t) / den, c[1] + rho * 2 * t / den)
    return ArcP(kp(c), kp(on(t1)), kp(on(t2)), ccw, sq(K, kp(on(t1)), kp(c)))


params = st.fractions(-3, 3, max_denominator=5)


@settings(max_examples=60)
@given(c=point, p=point, t1=params, t2=params, rho=st.fractions(Fraction(1, 2), 4, max_denominator=4),
       ccw=st.booleans())
def test_point_arc_agrees_with_geometry(c, p, t1, t2, rho, ccw):
    arc = arc_of(c, t1, t2, rho, ccw)
    mine = sq_dist_point_arc(K, kp(p), arc)
    theirs = geometry.sq_dist_point_arc(K, kp(p), geometry.ArcPiece(arc.c, arc.a, arc.b, arc.ccw))
    assert K.sign(mine - theirs) == 0


@settings(max_examples=40)
@given(c=point, a=point, b=point, t1=params, t2=params, rho=st.fractions(Fraction(1, 2), 4, max_denominator=4),
       ccw=st.booleans())
def test_segment_arc_agrees_with_geometry(c, a, b, t1, t2, rho, ccw):
    arc = arc_of(c, t1, t2, rho, ccw)
    mine = sq_dist_segment_arc(K, kp(a), kp(b), arc)
    theirs = geometry.sq_dist_segment_arc(K, kp(a), kp(b), geometry.ArcPiece(arc.c, arc.a, arc.b, arc.ccw))
    assert K.sign(mine - theirs) == 0


@settings(max_examples=30)
@given(p=point)
def test_point_in_polygon_matches_sympy(p):
    poly = [(0, 0), (4, 0), (4, 4), (2, 1), (0, 4)]  # not convex
    got = point_in_polygon(K, kp(p), [kp((Fraction(x), Fraction(y))) for x, y in poly])
    P = sympy.Polygon(*[sympy.Point2D(x, y) for x, y in poly])
    on_boundary = any(s.contains(sp(p)) for s in P.sides)
    truth = 0 if on_boundary else (-1 if P.encloses_point(sp(p)) else 1)
    assert got == truth
