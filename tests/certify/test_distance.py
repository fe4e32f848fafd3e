"""The exact distances the certifier uses (the one module, :mod:`amapf_verify.geometry.distances`, and
:mod:`amapf_verify.geometry.containment`) against sympy: exact values where sympy has the set (points, segments,
polygons, angles of an arc), dense sampling bounds (sound and tight) for segment–arc pairs."""

from fractions import Fraction

import sympy
from hypothesis import given, settings
from hypothesis import strategies as st

import numpy as np

from amapf_verify.geometry.containment import point_in_polygon
from amapf_verify.geometry.distances import (sq_dist_point_arc, sq_dist_point_segment, sq_dist_segment_arc,
                                             sq_dist_segment_segment)
from amapf_verify.geometry.pieces import Arc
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
    return Arc(kp(c), kp(on(t1)), kp(on(t2)), ccw)


params = st.fractions(-3, 3, max_denominator=5)


def _rational(x):
    return sympy.Rational(int(x.numerator), int(x.denominator))


def _turn(u, v, ccw):
    """sympy's exact angle turned from direction u to direction v, the arc's way, in [0, 2π)."""
    d = sympy.atan2(v[1], v[0]) - sympy.atan2(u[1], u[0])
    if not ccw:
        d = -d
    return sympy.Mod(d, 2 * sympy.pi)


@settings(max_examples=40, deadline=None)
@given(c=point, p=point, t1=params, t2=params, rho=st.fractions(Fraction(1, 2), 4, max_denominator=4),
       ccw=st.booleans())
def test_point_arc_matches_sympy(c, p, t1, t2, rho, ccw):
    # ground truth with angles (sympy's exact atan2), not the orientation tests of the code under test: the radial
    # point when p's direction is within the arc's turn, else the nearer end
    arc = arc_of(c, t1, t2, rho, ccw)
    got = sq_dist_point_arc(K, kp(p), arc)
    cs, ps = sp(c), sp(p)
    a, b = (sympy.Point2D(_rational(arc.start[0]), _rational(arc.start[1])),
            sympy.Point2D(_rational(arc.end[0]), _rational(arc.end[1])))
    ends = min((ps.distance(a) ** 2, ps.distance(b) ** 2), key=lambda e: sympy.N(e, 50))
    if ps == cs:
        truth = _rational(rho) ** 2
    else:
        within = sympy.N(_turn(a - cs, ps - cs, ccw) - _turn(a - cs, b - cs, ccw), 50) <= 1e-40
        truth = (ps.distance(cs) - _rational(rho)) ** 2 if within else ends
    assert same(truth, got)


@settings(max_examples=40, deadline=None)
@given(c=point, a=point, b=point, t1=params, t2=params, rho=st.fractions(Fraction(1, 2), 4, max_denominator=4),
       ccw=st.booleans())
def test_segment_arc_is_sound_and_tight(c, a, b, t1, t2, rho, ccw):
    # ground truth by dense sampling of both sets: the exact distance is never above a sampled pair's (sound) and
    # at most the sampling steps below the best one (tight)
    arc = arc_of(c, t1, t2, rho, ccw)
    got = K.to_float(K.sqrt(sq_dist_segment_arc(K, kp(a), kp(b), arc)))
    n = 400
    cf = np.array([float(c[0]), float(c[1])])
    sf = np.array([K.to_float(v) for v in arc.start]) - cf
    ef = np.array([K.to_float(v) for v in arc.end]) - cf
    a0, a1 = np.arctan2(sf[1], sf[0]), np.arctan2(ef[1], ef[0])
    turn = (a1 - a0) % (2 * np.pi) if ccw else -((a0 - a1) % (2 * np.pi))
    ang = a0 + turn * np.arange(n + 1) / n
    arc_pts = np.stack([cf[0] + float(rho) * np.cos(ang), cf[1] + float(rho) * np.sin(ang)], 1)
    af, bf = np.array([float(v) for v in a]), np.array([float(v) for v in b])
    seg_pts = af + (bf - af) * (np.arange(n + 1) / n)[:, None]
    d = np.hypot(arc_pts[:, None, 0] - seg_pts[None, :, 0], arc_pts[:, None, 1] - seg_pts[None, :, 1])
    slack = float(rho) * abs(turn) / n + float(np.hypot(*(bf - af))) / n
    assert got <= d.min() + 1e-9
    assert got >= d.min() - slack - 1e-9


@settings(max_examples=30)
@given(p=point)
def test_point_in_polygon_matches_sympy(p):
    poly = [(0, 0), (4, 0), (4, 4), (2, 1), (0, 4)]  # not convex
    got = point_in_polygon(K, kp(p), [kp((Fraction(x), Fraction(y))) for x, y in poly])
    P = sympy.Polygon(*[sympy.Point2D(x, y) for x, y in poly])
    on_boundary = any(s.contains(sp(p)) for s in P.sides)
    truth = 0 if on_boundary else (-1 if P.encloses_point(sp(p)) else 1)
    assert got == truth
