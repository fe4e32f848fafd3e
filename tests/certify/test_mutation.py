"""Soundness by mutation (hypothesis): bend certified plans through points 10⁻³ … 10⁻²⁴ inside or outside a
standing agent's forbidden disc (segments and arcs), drop moves, send two agents to one goal, move a start by a
hair.  Every mutant that violates must be rejected and every valid one accepted.  Ground truth: sympy — the true
minimum gap of every mutated piece computed symbolically, independently of the certifier's code."""

from fractions import Fraction

import sympy
from hypothesis import event, given, settings
from hypothesis import strategies as st

from amapf_verify.certify import certify

from .helpers import arc, instance, line, move, plan

N, SPACING, HEIGHT = 4, 4, 6
Pt, Seg = sympy.Point2D, sympy.Segment2D


def q(x):
    return sympy.Rational(str(Fraction(x).numerator), str(Fraction(x).denominator))


def text(x):
    x = Fraction(x)
    return str(x.numerator) if x.denominator == 1 else f"{x.numerator}/{x.denominator}"


def standing_positions(k):
    """Where every other agent stands while agent k moves (agents move in index order, straight up)."""
    return {b: ((SPACING * b, HEIGHT) if b < k else (SPACING * b, 0)) for b in range(N) if b != k}


def circle_point(s, rho, t):
    """s + ρ·((1 − t²)/(1 + t²), 2t/(1 + t²)): a rational point exactly ρ from s."""
    d = 1 + t * t
    return (s[0] + rho * (1 - t * t) / d, s[1] + rho * 2 * t / d)


def truth_segment_sq(p, a, b):
    if a == b:
        return (q(p[0]) - q(a[0])) ** 2 + (q(p[1]) - q(a[1])) ** 2
    return Seg(Pt(q(a[0]), q(a[1])), Pt(q(b[0]), q(b[1]))).distance(Pt(q(p[0]), q(p[1]))) ** 2


def truth_arc_sq(p, c, a, b, ccw):
    """Squared distance from p to the arc, from angles evaluated by sympy to 60 digits."""
    P, C, A, B = (sympy.Matrix([q(v[0]), q(v[1])]) for v in (p, c, a, b))
    rho = sympy.sqrt((A - C).dot(A - C))

    def ang(v):
        return sympy.atan2(v[1], v[0])

    two_pi = 2 * sympy.pi
    start, end = (ang(A - C), ang(B - C)) if ccw else (ang(B - C), ang(A - C))
    sweep = sympy.N(sympy.Mod(end - start, two_pi), 60)
    u = P - C
    ends = min((P - A).dot(P - A), (P - B).dot(P - B), key=lambda e: sympy.N(e, 60))
    if u.dot(u) == 0:
        return rho ** 2
    if sympy.N(sympy.Mod(ang(u) - start, two_pi), 60) <= sweep:
        return (sympy.sqrt(u.dot(u)) - rho) ** 2
    return ends


def truth_safe(k, pieces):
    """pieces: ("line", a, b) | ("arc", c, a, b, ccw).  True when every point is ≥ 2 from every standing centre."""
    for s in standing_positions(k).values():
        for pc in pieces:
            d = truth_segment_sq(s, pc[1], pc[2]) if pc[0] == "line" else truth_arc_sq(s, *pc[1:])
            v = sympy.N(d - 4, 100)
            if abs(v) < sympy.Float("1e-70", 100):  # too close to call numerically: decide exactly
                if (d - 4).equals(0):
                    continue
            if v < 0:
                return False
    return True


def base_moves():
    return [move(i, i, (SPACING * i, 0), [line(SPACING * i, HEIGHT)]) for i in range(N)]


def row():
    return instance([(SPACING * i, 0) for i in range(N)], [(SPACING * i, HEIGHT) for i in range(N)])


depth = st.integers(3, 24).map(lambda e: Fraction(1, 10 ** e))
param = st.fractions(Fraction(-3, 2), Fraction(3, 2), max_denominator=20)
mover = st.integers(0, N - 1)


@settings(max_examples=40)
@given(k=mover, side=st.sampled_from([-1, 1]), inside=st.booleans(), delta=depth, t=param)
def test_bend_segment_through_a_near_point(k, side, inside, delta, t):
    b = k + side
    if not 0 <= b < N:
        b = k - side
    s = standing_positions(k)[b]
    rho = 2 - delta if inside else 2 + delta
    qx, qy = circle_point((Fraction(s[0]), Fraction(s[1])), rho, t)
    if (qx - s[0]) * (SPACING * k - s[0]) < 0:  # put the bend point on the mover's side
        qx = 2 * s[0] - qx
    a, goal = (SPACING * k, 0), (SPACING * k, HEIGHT)
    moves = base_moves()
    moves[k] = move(k, k, a, [line(text(qx), text(qy)), line(*goal)])
    cert = certify(row(), plan(moves))
    truth = truth_safe(k, [("line", a, (qx, qy)), ("line", (qx, qy), goal)])
    event(f"truth={truth}")
    if inside:
        assert not truth  # the path passes through a point 2 − δ from s
    assert cert.certified == truth, (cert.violations, truth)


@settings(max_examples=25)
@given(k=mover, side=st.sampled_from([-1, 1]), inside=st.booleans(), delta=depth, t1=param, t2=param,
       ccw=st.booleans())
def test_bend_arc_round_a_standing_agent(k, side, inside, delta, t1, t2, ccw):
    b = k + side
    if not 0 <= b < N:
        b = k - side
    s = (Fraction(standing_positions(k)[b][0]), Fraction(standing_positions(k)[b][1]))
    rho = 2 - delta if inside else 2 + delta
    p1, p2 = circle_point(s, rho, t1), circle_point(s, rho, t2)
    a, goal = (SPACING * k, 0), (SPACING * k, HEIGHT)
    moves = base_moves()
    moves[k] = move(k, k, a, [line(text(p1[0]), text(p1[1])),
                              arc(text(s[0]), text(s[1]), text(p2[0]), text(p2[1]), ccw),
                              line(*goal)])
    cert = certify(row(), plan(moves))
    truth = truth_safe(k, [("line", a, p1), ("arc", s, p1, p2, ccw), ("line", p2, goal)])
    event(f"truth={truth}")
    if inside:
        assert not truth
    assert cert.certified == truth, (cert.violations, truth)


def test_unmutated_row_is_certified():
    assert certify(row(), plan(base_moves())).certified


@settings(max_examples=15)
@given(k=mover)
def test_dropped_move_is_rejected(k):
    moves = base_moves()
    del moves[k]
    cert = certify(row(), plan(moves))
    assert not cert.certified and {v.check for v in cert.violations} == {"goals"}


@settings(max_examples=15)
@given(k=st.integers(0, N - 2))
def test_two_agents_to_one_goal_is_rejected(k):
    moves = base_moves()
    moves[k] = move(k, k + 1, (SPACING * k, 0), [line(SPACING * k, -HEIGHT)])  # far from everyone…
    moves[k]["path"]["pieces"] = [line(SPACING * k, -HEIGHT), line(SPACING * k + 2, -HEIGHT),
                                  line(SPACING * (k + 1), HEIGHT)]
    cert = certify(row(), plan(moves))
    assert not cert.certified and "goals" in {v.check for v in cert.violations}


@settings(max_examples=20)
@given(k=mover, delta=depth, dx=st.sampled_from([(1, 0), (0, 1), (-1, 0), (0, -1)]))
def test_start_moved_by_a_hair_is_rejected(k, delta, dx):
    starts = [(SPACING * i, 0) for i in range(N)]
    starts[k] = (text(starts[k][0] + dx[0] * delta), text(starts[k][1] + dx[1] * delta))
    inst = instance(starts, [(SPACING * i, HEIGHT) for i in range(N)])
    cert = certify(inst, plan(base_moves()))
    assert not cert.certified and "continuity" in {v.check for v in cert.violations}


# ----- obstacle bands -----------------------------------------------------------------------------------------
SQUARE = [(4, 2), (6, 2), (6, 4), (4, 4)]


def truth_segment_polygon_sq(a, b, poly):
    """Squared distance from [a, b] to the polygon's boundary (sympy; a piece outside a convex polygon)."""
    A, B = sympy.Point2D(q(a[0]), q(a[1])), sympy.Point2D(q(b[0]), q(b[1]))
    best = None
    for k in range(len(poly)):
        C, D = (sympy.Point2D(*poly[k]), sympy.Point2D(*poly[(k + 1) % len(poly)]))
        e, s = sympy.Segment2D(C, D), (sympy.Segment2D(A, B) if A != B else None)
        if s is not None and s.intersection(e):
            return sympy.Integer(0)
        cands = [e.distance(A) ** 2, e.distance(B) ** 2]
        if s is not None:
            cands += [s.distance(C) ** 2, s.distance(D) ** 2]
        for c in cands:
            if best is None or sympy.N(c - best, 60) < 0:
                best = c
    return best


def inside_convex(p, poly):
    P = sympy.Polygon(*[sympy.Point2D(*v) for v in poly])
    return P.encloses_point(sympy.Point2D(q(p[0]), q(p[1])))


@settings(max_examples=15)
@given(inside=st.booleans(), delta=depth, y=st.fractions(2, 4, max_denominator=16))
def test_bend_segment_into_an_obstacle_band(inside, delta, y):
    # agent from (2, 0) to (2, 6) bent through q = (3 ± δ, y), whose distance to the square's left edge is 1 ∓ δ
    qx = 3 + delta if inside else 3 - delta
    inst = instance([(2, 0)], [(2, 6)], obstacles=[SQUARE])
    p = plan([move(0, 0, (2, 0), [line(text(qx), text(y)), line(2, 6)])])
    cert = certify(inst, p)
    pieces = [((2, 0), (qx, y)), ((qx, y), (2, 6))]
    truth = all(not inside_convex(a, SQUARE) and sympy.N(truth_segment_polygon_sq(a, b, SQUARE) - 1, 80) >= 0
                for a, b in pieces)
    assert truth == (not inside)
    assert cert.certified == truth, cert.violations


@settings(max_examples=15)
@given(inside=st.booleans(), delta=depth, t1=st.fractions(0, 1, max_denominator=8),
       t2=st.fractions(0, 1, max_denominator=8))
def test_bend_arc_round_an_obstacle_corner(inside, delta, t1, t2):
    # an arc round the corner (4, 2) of radius 1 ∓ δ, inside the corner's normal cone (x ≤ 4, y ≤ 2), where the
    # square's nearest point is the corner itself: the arc's clearance is exactly its radius
    rho = 1 - delta if inside else 1 + delta
    corner = (Fraction(4), Fraction(2))
    def on(t):
        den = 1 + t * t
        return (corner[0] - rho * (1 - t * t) / den, corner[1] - rho * 2 * t / den)
    p1, p2 = on(t1), on(t2)
    ccw = t2 >= t1  # from the left (t = 0, direction (−1, 0)) towards below (t = 1, direction (0, −1)) is ccw
    start, goal = (Fraction(1), Fraction(2)), (Fraction(4), Fraction(-1))
    inst = instance([(1, 2)], [(4, -1)], obstacles=[SQUARE])
    p = plan([move(0, 0, (1, 2), [line(text(p1[0]), text(p1[1])),
                                  arc(4, 2, text(p2[0]), text(p2[1]), ccw), line(4, -1)])])
    cert = certify(inst, p)
    lines_ok = all(sympy.N(truth_segment_polygon_sq(a, b, SQUARE) - 1, 80) >= 0
                   for a, b in ((start, p1), (p2, goal)))
    truth = (not inside) and lines_ok
    event(f"truth={truth}")
    assert cert.certified == truth, cert.violations
