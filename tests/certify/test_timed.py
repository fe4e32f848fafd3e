"""Timed plans: exact quadratic minima for straight motion, sound branch-and-bound for arcs.  Ground truth by
construction (closed-form minima) and sympy."""

from fractions import Fraction

import numpy as np
import sympy
from hypothesis import given, settings
from hypothesis import strategies as st

from amapf_verify.certify import certify

from .helpers import arc, instance, line, move
from .helpers import plan as make_plan


def plan(moves, kind="timed", **fields):
    """The timed plans of the tests below move up to 10 units per time unit: their speed bound is 100 (the speed
    check itself is tested in test_timed_model.py)."""
    return make_plan(moves, kind, **{"max_speed": 100, **fields})

EPS30 = Fraction(1, 10 ** 30)


def checks(cert):
    return sorted({v.check for v in cert.violations})


def parallel(gap, kernel, t_other=(0, 1)):
    """Agents 0 and 1 move in parallel along y = 0 and y = gap, same speed, same time."""
    inst = instance([(0, 0), (0, str(gap))], [(10, 0), (10, str(gap))])
    p = plan([move(0, 0, (0, 0), [line(10, 0)], times=[0, 1]),
              move(1, 1, (0, str(gap)), [line(10, str(gap))], times=list(t_other))], kind="timed")
    return certify(inst, p, kernel=kernel)


def test_parallel_touching_is_safe(kernel):
    cert = parallel(2, kernel)
    assert cert.certified and cert.min_agent_gap["distance"] == "2"


def test_parallel_just_inside(exact_kernel):
    assert checks(parallel(2 - EPS30, exact_kernel)) == ["agent_gap"]


def test_head_on_minimum_at_an_interior_instant(exact_kernel):
    # agent 0 (0,0)→(10,0) on [0,1]; agent 1 (10,3)→(0,3) on [0,1]: they pass 3 apart at t = 1/2
    inst = instance([(0, 0), (10, 3)], [(10, 0), (0, 3)])
    p = plan([move(0, 0, (0, 0), [line(10, 0)], times=[0, 1]),
              move(1, 1, (10, 3), [line(0, 3)], times=[0, 1])], kind="timed")
    cert = certify(inst, p, kernel=exact_kernel)
    assert cert.certified and cert.min_agent_gap["distance"] == "3"
    # the same paths one after the other in time: agent 0 waits at (10, 0) while agent 1 passes 3 above it
    p2 = plan([move(0, 0, (0, 0), [line(10, 0)], times=[0, 1]),
               move(1, 1, (10, 3), [line(0, 3)], times=[1, 2])], kind="timed")
    assert certify(inst, p2, kernel=exact_kernel).certified


def test_crossing_at_the_same_time_collides(kernel):
    # both cross (5, 5) at t = 1/2; a half-time delay of agent 1 keeps them ≥ 2 apart? sympy decides
    inst = instance([(0, 5), (5, 0)], [(10, 5), (5, 10)])

    def run(t0, t1):
        p = plan([move(0, 0, (0, 5), [line(10, 5)], times=[0, 1]),
                  move(1, 1, (5, 0), [line(5, 10)], times=[t0, t1])], kind="timed")
        return certify(inst, p, kernel=kernel)

    assert checks(run(0, 1)) == ["agent_gap"]
    # agent 1 starting at t0 = 1/2: positions (10t, 5) and (5, 10(t − 1/2)); true min of the squared distance
    t = sympy.symbols("t", real=True)
    f = (10 * t - 5) ** 2 + (5 - 10 * (t - sympy.Rational(1, 2))) ** 2
    tmin = sympy.solve(sympy.diff(f, t), t)[0]
    truth = f.subs(t, tmin) >= 4
    assert run("0.5", "1.5").certified == bool(truth)


def test_positive_length_in_no_time(kernel):
    inst = instance([(0, 0), (20, 0)], [(10, 0), (20, 10)])
    p = plan([move(0, 0, (0, 0), [line(10, 0)], times=[1, 1])], kind="timed")
    assert "timing" in checks(certify(inst, p, kernel=kernel))


def test_arc_mover_against_a_standing_agent(kernel):
    # agent 0 turns round (0, 0) radius 3 from (3, 0) to (0, 3) on [0, 1]; agent 1 stands at (3, 4): exactly 2
    inst = instance([(3, 0), (3, 4)], [(0, 3), (3, 4)])
    p = plan([move(0, 0, (3, 0), [arc(0, 0, 0, 3)], times=[0, 1])], kind="timed")
    assert certify(inst, p, kernel=kernel).certified  # decided by the exact static distance


def test_rigid_rotation_branch_and_bound(exact_kernel):
    # two agents on the circle of radius 5 round (0,0), a quarter turn each in the same time, 90° apart:
    # the chord stays 5√2 at every instant — only the timed check can see it (the point sets cross)
    inst = instance([(5, 0), (0, 5)], [(0, 5), (-5, 0)])
    p = plan([move(0, 0, (5, 0), [arc(0, 0, 0, 5)], times=[0, 1]),
              move(1, 1, (0, 5), [arc(0, 0, -5, 0)], times=[0, 1])], kind="timed")
    cert = certify(inst, p, kernel=exact_kernel)
    assert cert.certified, cert.violations
    lo, hi = cert.min_agent_gap["distance_bounds_float"]
    assert lo <= float(5 * sympy.sqrt(2)) <= hi + 1e-9
    # agent 1 twice as fast catches agent 0 up? no — it runs away; agent 0 twice as fast catches agent 1 up:
    p_fast = plan([move(0, 0, (5, 0), [arc(0, 0, 0, 5)], times=[0, "0.25"]),
                   move(1, 1, (0, 5), [arc(0, 0, -5, 0)], times=[0, 1])], kind="timed")
    # at t = 1/4 agent 0 is at (0, 5) while agent 1 has turned 1/4 of its quarter: distance 2·5·sin(π/16) < 2
    assert float(2 * 5 * sympy.sin(sympy.pi / 16)) < 2
    assert checks(certify(inst, p_fast, kernel=exact_kernel)) == ["agent_gap"]


def test_opposite_rotation_certified(exact_kernel):
    inst = instance([(3, 0), (-3, 0)], [(0, 3), (0, -3)])
    # both turn round (0,0) radius 3, agent 0 ccw (3,0)→(0,3), agent 1 ccw (−3,0)→(0,−3): always 6 apart
    p = plan([move(0, 0, (3, 0), [arc(0, 0, 0, 3)], times=[0, 1]),
              move(1, 1, (-3, 0), [arc(0, 0, 0, -3)], times=[0, 1])], kind="timed")
    assert certify(inst, p, kernel=exact_kernel).certified


def test_exact_touching_rigid_rotation_certifies(exact_kernel):
    # rigid rotation round (0, 0) of two points of the circle of radius 5/3 whose chord is exactly 2 — (5/3, 0) and
    # (7/15, 8/5) — by the angle with cos 3/5, sin 4/5: the discs touch at every instant, which is safe (open
    # discs).  The constant distance is decided exactly from the common start; sympy confirms it is 2 throughout.
    a0, a1 = ("5/3", 0), ("7/15", "8/5")
    b0, b1 = (1, "4/3"), (-1, "4/3")
    t = sympy.symbols("t", real=True)
    phi = sympy.acos(sympy.Rational(3, 5)) * t

    def rot(x, y):
        return (x * sympy.cos(phi) - y * sympy.sin(phi), x * sympy.sin(phi) + y * sympy.cos(phi))

    pa, pb = rot(sympy.Rational(5, 3), 0), rot(sympy.Rational(7, 15), sympy.Rational(8, 5))
    d2 = sympy.expand((pa[0] - pb[0]) ** 2 + (pa[1] - pb[1]) ** 2).subs(sympy.sin(phi) ** 2,
                                                                       1 - sympy.cos(phi) ** 2)
    assert sympy.expand(d2) == 4  # ground truth: touching at every instant (sin² = 1 − cos²)
    # and at t = 1 the rotation brings each agent exactly onto its goal
    ends = rot(sympy.Rational(5, 3), 0) + rot(sympy.Rational(7, 15), sympy.Rational(8, 5))
    assert [sympy.simplify(c.subs(t, 1) - e) for c, e in zip(ends, (1, sympy.Rational(4, 3), -1,
                                                                  sympy.Rational(4, 3)))] == [0, 0, 0, 0]
    inst = instance([a0, a1], [b0, b1])
    p = plan([move(0, 0, a0, [arc(0, 0, *b0)], times=[0, 1]),
              move(1, 1, a1, [arc(0, 0, *b1)], times=[0, 1])], kind="timed")
    cert = certify(inst, p, kernel=exact_kernel)
    assert cert.certified, cert.violations
    assert cert.min_agent_gap["exact"] and cert.min_agent_gap["distance"] == "2"
    # agent 1 starting half a time unit late: agent 0 closes in on it (at t = 1/2 the angle between them is
    # acos(7/25) − acos(3/5)/2 ≈ 47°, chord 2·(5/3)·sin 23.5° ≈ 1.33 < 2): a violation, found by bisection
    late = plan([move(0, 0, a0, [arc(0, 0, *b0)], times=[0, 1]),
                move(1, 1, a1, [arc(0, 0, *b1)], times=["0.5", "1.5"])], kind="timed")
    assert checks(certify(inst, late, kernel=exact_kernel)) == ["agent_gap"]


# ----- exact contacts of moving arcs (issue 13): safe, certified, and 10⁻³⁰ closer is a violation --------------
def _above_on_samples(f, t, bound, ts) -> bool:
    """sympy's f (in t) evaluated at 30 digits (mpmath, via lambdify) is above ``bound`` at every sample."""
    import mpmath

    mpmath.mp.dps = 30
    g = sympy.lambdify(t, f, "mpmath")
    return all(g(mpmath.mpf(int(x.p)) / int(x.q)) > bound for x in ts)


def test_arc_arc_tangent_sweeps_touch_at_an_interior_instant(exact_kernel):
    # A turns ccw round (0, 0), radius 3, from (0, −3) to (0, 3); B ccw round (d, 0) from (d, 3) to (d, −3); both
    # in [0, 1].  At t = 1/2 they are at (3, 0) and (d − 3, 0).  d = 8: the discs touch there, and only there.
    t = sympy.symbols("t", real=True)

    def run(d):
        inst = instance([(0, -3), (d, 3)], [(0, 3), (d, -3)])
        p = plan([move(0, 0, (0, -3), [arc(0, 0, 0, 3)], times=[0, 1]),
                  move(1, 1, (d, 3), [arc(d, 0, d, -3)], times=[0, 1])], kind="timed")
        return certify(inst, p, kernel=exact_kernel)

    A = (3 * sympy.sin(sympy.pi * t), -3 * sympy.cos(sympy.pi * t))
    B = (8 - 3 * sympy.sin(sympy.pi * t), 3 * sympy.cos(sympy.pi * t))
    f = sympy.simplify((A[0] - B[0]) ** 2 + (A[1] - B[1]) ** 2)
    assert f.subs(t, sympy.Rational(1, 2)) == 4 and sympy.diff(f, t).subs(t, sympy.Rational(1, 2)) == 0
    assert _above_on_samples(f, t, 4, [sympy.Rational(k, 50) for k in range(51) if k != 25])
    cert = run(8)
    assert cert.certified, cert.violations
    # 10⁻³⁰ closer: the balls carry the data at 128 bits (numbers.arb.to_arb evaluates the exact kernel's DAG and
    # the symbolic kernel's sympy tree) and find the overlap at t = 1/2
    assert checks(run(8 - EPS30)) == ["agent_gap"]


def test_segment_meets_arc_exactly_at_the_end_of_their_motion(exact_kernel):
    # A turns ccw round (0, 0) from (3, 0) to P = (0, 3) in [0, 1]; B runs straight from (4, 8) to Q = (6/5, 23/5).
    # |P − Q| = 2 exactly at t = 1, approaching; earlier the two are farther apart, though their point sets come
    # within 1.76 of each other (Q is 1.754 from the arc): only the contact at the end decides it.
    t = sympy.symbols("t", real=True)
    A = (3 * sympy.cos(sympy.pi * t / 2), 3 * sympy.sin(sympy.pi * t / 2))
    B = (4 + (sympy.Rational(6, 5) - 4) * t, 8 + (sympy.Rational(23, 5) - 8) * t)
    f = (A[0] - B[0]) ** 2 + (A[1] - B[1]) ** 2
    assert sympy.simplify(f.subs(t, 1)) == 4
    assert sympy.diff(f, t).subs(t, 1).evalf(40) < 0
    assert _above_on_samples(f, t, 4, [sympy.Rational(k, 100) for k in range(100)])

    def run(qx):
        inst = instance([(3, 0), (4, 8)], [(0, 3), (qx, "23/5")])
        p = plan([move(0, 0, (3, 0), [arc(0, 0, 0, 3)], times=[0, 1]),
                  move(1, 1, (4, 8), [line(qx, "23/5")], times=[0, 1])], kind="timed")
        return certify(inst, p, kernel=exact_kernel)

    cert = run("6/5")
    assert cert.certified, cert.violations
    assert cert.min_agent_gap["distance"] == "2" or cert.min_agent_gap["exact"] is False
    assert checks(run(Fraction(6, 5) - EPS30)) == ["agent_gap"]


def test_two_arcs_meet_exactly_at_the_end_of_their_motion(exact_kernel):
    # the same contact with B on an arc: B turns a quarter ccw round (12/5, 3), radius 2, from (4, 21/5) to
    # Q = (6/5, 23/5), chasing A a little faster than A leaves
    t = sympy.symbols("t", real=True)
    A = (3 * sympy.cos(sympy.pi * t / 2), 3 * sympy.sin(sympy.pi * t / 2))
    c, u = (sympy.Rational(12, 5), 3), (sympy.Rational(8, 5), sympy.Rational(6, 5))
    phi = sympy.pi * t / 2
    B = (c[0] + u[0] * sympy.cos(phi) - u[1] * sympy.sin(phi), c[1] + u[0] * sympy.sin(phi) + u[1] * sympy.cos(phi))
    f = (A[0] - B[0]) ** 2 + (A[1] - B[1]) ** 2
    assert sympy.simplify(f.subs(t, 1)) == 4
    assert sympy.diff(f, t).subs(t, 1).evalf(40) < 0
    assert _above_on_samples(f, t, 4, [sympy.Rational(k, 100) for k in range(100)])
    inst = instance([(3, 0), (4, "21/5")], [(0, 3), ("6/5", "23/5")])
    p = plan([move(0, 0, (3, 0), [arc(0, 0, 0, 3)], times=[0, 1]),
              move(1, 1, (4, "21/5"), [arc("12/5", 3, "6/5", "23/5")], times=[0, 1])], kind="timed")
    cert = certify(inst, p, kernel=exact_kernel)
    assert cert.certified, cert.violations
    # the planted schedule bug: agent 1 starts 10⁻¹⁵ earlier — it reaches Q while agent 0 is still short of P,
    # closer to Q than 2 (agent 0 moves away from Q as it arrives).  Late by as much is safe: B is still behind.
    def shifted(dt):
        return plan([move(0, 0, (3, 0), [arc(0, 0, 0, 3)], times=[0, 1]),
                     move(1, 1, (4, "21/5"), [arc("12/5", 3, "6/5", "23/5")], times=[dt, 1 + dt])], kind="timed")

    assert checks(certify(inst, shifted(-Fraction(1, 10 ** 15)), kernel=exact_kernel)) == ["agent_gap"]
    assert certify(inst, shifted(Fraction(1, 10 ** 15)), kernel=exact_kernel).certified


# ----- the exact distance between two arcs (the static test of two turning agents) ------------------------------
def _arc(K, c, t1, t2, rho, ccw):
    """An arc round c of radius rho between two rational points of its circle (rational parametrisation)."""
    from amapf_verify.geometry.pieces import Arc

    def on(t):
        den = 1 + t * t
        return (K.num(c[0] + rho * (1 - t * t) / den), K.num(c[1] + rho * 2 * t / den))

    cc = (K.num(c[0]), K.num(c[1]))
    return Arc(cc, on(t1), on(t2), ccw)


def _sampled_min_distance(K, A, B, n=200):
    """min over n × n points of the two arcs of their distance (numpy doubles; the arcs have rational data) —
    the ground truth the exact value must lie below (soundness) and within the sampling step of (tightness)."""
    def pts(arc):
        c, a, b = (np.array([float(v) for v in p]) for p in (arc.center, arc.start, arc.end))
        rho = float(np.hypot(*(a - c)))
        a0, a1 = np.arctan2(*(a - c)[::-1]), np.arctan2(*(b - c)[::-1])
        turn = (a1 - a0) % (2 * np.pi) if arc.ccw else -((a0 - a1) % (2 * np.pi))
        ang = a0 + turn * np.arange(n + 1) / n
        return np.stack([c[0] + rho * np.cos(ang), c[1] + rho * np.sin(ang)], 1), rho * abs(turn) / n

    pa, step_a = pts(A)
    pb, step_b = pts(B)
    d = np.hypot(pa[:, None, 0] - pb[None, :, 0], pa[:, None, 1] - pb[None, :, 1])
    return float(d.min()), step_a + step_b


def test_arc_arc_distance_closed_forms(exact_kernel):
    K = exact_kernel
    from amapf_verify.geometry.distances import sq_dist_arc_arc

    def value(x):
        return sympy.nsimplify(sympy.sympify(K.to_str(x))) if K.name == "exact" else sympy.simplify(x)

    # external circles, both arcs spanning the centre line: (d − ρ_A − ρ_B)²
    A = _arc(K, (0, 0), Fraction(-1), Fraction(1), 3, True)   # (0, −3) → (3, 0) → (0, 3)
    B = _arc(K, (8, 0), Fraction(1), Fraction(-1), 3, True)    # (8, 3) → (5, 0) → (8, −3)
    assert sympy.simplify(value(sq_dist_arc_arc(K, A, B)) - 4) == 0
    # the same circles, B only on its far side (x > 8): the nearest pair is B's end (8, ±3) and the point of A
    # in its direction, radially: (√73 − 3)²
    B_far = _arc(K, (8, 0), Fraction(-1), Fraction(1), 3, True)  # (8, −3) → (11, 0) → (8, 3)
    truth = (sympy.Point2D(0, 0).distance(sympy.Point2D(8, 3)) - 3) ** 2
    assert sympy.simplify(value(sq_dist_arc_arc(K, A, B_far)) - truth) == 0
    # crossing circles whose arcs share a point: 0; concentric radii 3 and 5 over a common direction: 4
    C = _arc(K, (4, 0), Fraction(1), Fraction(-1), 3, True)    # (4, 3) → (1, 0) → (4, −3): meets A
    assert K.sign(sq_dist_arc_arc(K, A, C)) == 0
    D = _arc(K, (0, 0), Fraction(0), Fraction(1), 5, True)     # (5, 0) → (0, 5)
    assert sympy.simplify(value(sq_dist_arc_arc(K, A, D)) - 4) == 0


@settings(max_examples=60, deadline=None)
@given(c1=st.tuples(st.integers(-4, 4), st.integers(-4, 4)), c2=st.tuples(st.integers(-4, 4), st.integers(-4, 4)),
       t=st.lists(st.fractions(-3, 3, max_denominator=4), min_size=4, max_size=4),
       rho=st.tuples(st.integers(1, 4), st.integers(1, 4)), ccw=st.tuples(st.booleans(), st.booleans()))
def test_arc_arc_distance_is_sound_and_tight(c1, c2, t, rho, ccw):
    # ground truth by dense sampling: the exact distance is never above a sampled pair's (sound)
    # and at most the sampling step below the best one (tight)
    from amapf_verify.geometry.distances import sq_dist_arc_arc
    from amapf_verify.numbers import get_kernel

    K = get_kernel("exact")
    A = _arc(K, c1, t[0], t[1], rho[0], ccw[0])
    B = _arc(K, c2, t[2], t[3], rho[1], ccw[1])
    got = K.to_float(K.sqrt(sq_dist_arc_arc(K, A, B)))
    best, slack = _sampled_min_distance(K, A, B)
    assert got <= best + 1e-9
    assert got >= best - slack - 1e-9


# ----- issue 19.2: mirrored unit arcs, a real overlap of 10⁻¹⁵ at t = 1 (it used to stall at t ∈ [0, 5e-324]) -----
def mirrored(c, kernel):
    """Agent 0 turns ccw round (0, 0) from (3/5, −4/5) to (3/5, 4/5); agent 1 mirrors it clockwise round (c, 0);
    both on t ∈ [0, 2]."""
    x1 = f"{c} - 3/5"
    inst = instance([("3/5", "-4/5"), (x1, "-4/5")], [("3/5", "4/5"), (x1, "4/5")])
    p = plan([move(0, 0, ("3/5", "-4/5"), [arc(0, 0, "3/5", "4/5")], times=[0, 2]),
              move(1, 1, (x1, "-4/5"), [arc(c, 0, x1, "4/5", ccw=False)], times=[0, 2])], kind="timed",
             max_speed=1)
    return certify(inst, p, kernel=kernel)


def test_mirrored_arcs_overlap_is_found_with_its_depth(exact_kernel):
    # ground truth (sympy): with φ = acos(3/5)·(t − 1) the centres are (cos φ, sin φ) and (c − cos φ, sin φ), so the
    # distance is c − 2 cos φ, smallest at t = 1: c − 2 = 2 − 10⁻¹⁵
    t = sympy.symbols("t", real=True)
    c = 4 - sympy.Rational(1, 10 ** 15)
    phi = sympy.acos(sympy.Rational(3, 5)) * (t - 1)
    d = sympy.sqrt((2 * sympy.cos(phi) - c) ** 2)
    assert sympy.simplify(d.subs(t, 1) - (2 - sympy.Rational(1, 10 ** 15))) == 0
    assert _above_on_samples(d, t, 2 - sympy.Rational(1, 10 ** 15), [sympy.Rational(k, 50) for k in range(101)
                                                                     if k != 50])
    cert = mirrored("4 - 1/1000000000000000", exact_kernel)
    assert checks(cert) == ["agent_gap"], cert.violations
    (v,) = cert.violations
    assert {v.agent, v.other_agent} == {0, 1}
    assert abs(v.time[0] - 1) < 1e-6
    lo, hi = v.depth_r_bounds  # the depth (2r − distance)/r, r = 1, enclosed to 0.1 %
    assert lo <= 1e-15 <= hi and hi - lo <= 1e-3 * 1e-15
    assert "short by 1e-15" in v.message


def test_mirrored_arcs_touching_certify(exact_kernel):
    cert = mirrored(4, exact_kernel)
    assert cert.certified, cert.violations


def test_mirrored_arcs_exit_codes(tmp_path):
    import json

    from amapf_verify.cli import main

    for c, code in (("4 - 1/1000000000000000", 1), ("4", 0)):
        x1 = f"{c} - 3/5"
        (tmp_path / "i.json").write_text(json.dumps({"radius": 1, "starts": [["3/5", "-4/5"], [x1, "-4/5"]],
                                                     "goals": [["3/5", "4/5"], [x1, "4/5"]]}))
        (tmp_path / "p.json").write_text(json.dumps({"radius": 1, "kind": "timed", "moves": [
            {"agent": 0, "goal": 0, "times": [0, 2], "path": {"start": ["3/5", "-4/5"], "pieces": [
                {"arc": {"center": [0, 0], "to": ["3/5", "4/5"], "ccw": True}}]}},
            {"agent": 1, "goal": 1, "times": [0, 2], "path": {"start": [x1, "-4/5"], "pieces": [
                {"arc": {"center": [c, 0], "to": [x1, "4/5"], "ccw": False}}]}}]}))
        assert main(["check", str(tmp_path / "i.json"), str(tmp_path / "p.json")]) == code


def test_interior_tangential_contact_is_undecided_exit_3(tmp_path, exact_kernel):
    # agent 0 as above; agent 1 turns ccw round (1, 0), radius 2, from (1 + 4/√5, −2/√5) to (1 + 4/√5, 2/√5) in the
    # same time: half the angular speed, the same vertical speed at t = 1, when they are at (1, 0) and (3, 0).
    # Ground truth: with a = acos(3/5)(t − 1)/2 and c = cos a, the squared distance is 4(1 + c(1 − c))² +
    # 4 sin²a (1 − c)² ≥ 4, equal only at t = 1 — an exact touch at an interior instant of two turning agents
    # whose swept arcs come closer than 2: branch and bound cannot prove it, and must say undecided, not unsafe.
    a = sympy.symbols("a", real=True)  # a = acos(3/5)(t − 1)/2 ∈ [−acos(3/5)/2, acos(3/5)/2]
    A = (sympy.cos(2 * a), sympy.sin(2 * a))
    B = (1 + 2 * sympy.cos(a), 2 * sympy.sin(a))
    f = (A[0] - B[0]) ** 2 + (A[1] - B[1]) ** 2
    cs = sympy.cos(a)
    diff = sympy.expand(sympy.expand_trig(f - 4 * (1 + cs * (1 - cs)) ** 2 - 4 * sympy.sin(a) ** 2 * (1 - cs) ** 2))
    assert sympy.simplify(diff.subs(sympy.sin(a) ** 2, 1 - cs ** 2)) == 0
    assert f.subs(a, 0) == 4
    # the arcs' ends below are exact: the half angle of acos(3/5) (in (0, π/2)) has cos 2/√5, sin 1/√5
    c_half, s_half = 2 / sympy.sqrt(5), 1 / sympy.sqrt(5)
    assert 2 * c_half ** 2 - 1 == sympy.Rational(3, 5) and 2 * s_half * c_half == sympy.Rational(4, 5)
    # (instance points are rational: agent 1 comes from (3, −1) on t ∈ [−1, 0] and leaves for (3, 1) on [2, 3], all
    # the while ≥ 2.19 from agent 0, which stands then)
    ends = [("1 + 4/sqrt(5)", "-2/sqrt(5)"), ("1 + 4/sqrt(5)", "2/sqrt(5)")]
    inst = instance([("3/5", "-4/5"), (3, -1)], [("3/5", "4/5"), (3, 1)])
    p = plan([move(0, 0, ("3/5", "-4/5"), [arc(0, 0, "3/5", "4/5")], times=[0, 2]),
              move(1, 1, (3, -1), [line(*ends[0]), arc(1, 0, *ends[1]), line(3, 1)], times=[-1, 0, 2, 3])],
             kind="timed")
    cert = certify(inst, p, kernel=exact_kernel)
    assert checks(cert) == ["undecided"], cert.violations
    assert abs(cert.violations[0].time[0] - 1) < 1e-3
    import json

    from amapf_verify.cli import main

    (tmp_path / "i.json").write_text(json.dumps(inst.to_json()))
    (tmp_path / "p.json").write_text(json.dumps(p.to_json()))
    assert main(["check", str(tmp_path / "i.json"), str(tmp_path / "p.json"), "--kernel", exact_kernel.name]) == 3
