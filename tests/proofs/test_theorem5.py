"""Theorem 5: the lemma chain, the hexagram counterexample, the instance check (every optimal assignment) and the
commands.  Ground truth comes from sympy (exact symbolic distances, brute force over permutations), never from
the code under test."""

import itertools
import json
import subprocess
import sys

import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from amapf_verify.certify.theorem5 import check_free_space
from amapf_verify.model import load_instance
from proofs.engine import prove
from proofs.lemmas import value_text
from proofs.theorem5 import (SIGMA_FREE, SIGMA_OBSTACLES, T5_ENTRY, T5_KEY, T5_TANGENT, check_instance,
                             filled_counterexample, hexagram, key_counterexample, prove_theorem5)

BNB = ("bnb",)


def _sym_point(p):
    return sp.Matrix([sp.Rational(str(p[0])), sp.Rational(str(p[1]))])


def _sym_seg_dist2(p, a, b):
    d, w = b - a, p - a
    t = (w.dot(d)) / d.dot(d)
    t = min(max(t, 0), 1)
    q = a + t * d - p
    return sp.nsimplify(q.dot(q))


def _brute_force(inst_json):
    """Exact (sympy) optimal assignments and, for each, whether some goal is standalone."""
    S = [_sym_point(p) for p in inst_json["starts"]]
    T = [_sym_point(p) for p in inst_json["goals"]]
    m = len(S)
    cost = {pi: sum(sp.sqrt((S[i] - T[pi[i]]).dot(S[i] - T[pi[i]])) for i in range(m))
            for pi in itertools.permutations(range(m))}
    best = min(cost.values(), key=lambda c: float(c))
    opt = [pi for pi, c in cost.items() if sp.simplify(c - best) == 0 or abs(sp.N(c - best, 80)) < sp.Float(1, 80) / 10**60]
    out = {}
    for pi in opt:
        owner = {pi[a]: a for a in range(m)}
        out[pi] = any(all(_sym_seg_dist2(T[g], S[b], T[pi[b]]) >= 4 for b in range(m) if b != owner[g])
                      for g in range(m))
    return out


# ----- the lemma chain ---------------------------------------------------------------------------------------------
def test_key_lemma_sharp_at_4_over_sqrt3():
    # independent closed form: the height σ√3/2 of an equilateral triangle equals the blocking distance 2
    s = sp.Symbol("s", positive=True)
    assert sp.solve(sp.Eq(s * sp.sqrt(3) / 2, 2), s) == [SIGMA_FREE]
    r = prove(T5_KEY, {"sep": SIGMA_FREE, "block": sp.Integer(2)}, engines=BNB, search=False)
    assert r["status"] == "certified"
    below = sp.Rational(2309400, 10**6)
    ce = key_counterexample(below)
    assert ce is not None
    # re-check the counterexample with sympy: |st| ≥ σ, |tt'| ≥ σ, height < 2 over the segment, |st'| ≥ |st|
    s_, t_, tp = (_sym_point(ce[k]) for k in ("s", "t", "tp"))
    assert (t_ - s_).norm() >= below and (tp - t_).norm() >= below and _sym_seg_dist2(tp, s_, t_) < 4
    assert (tp - s_).norm() >= (t_ - s_).norm()


def test_key_lemma_refuted_by_search_well_below():
    r = prove(T5_KEY, {"sep": sp.Rational(22, 10), "block": sp.Integer(2)}, engines=BNB)
    assert r["status"] == "refuted" and r["counterexample"]["tp"]


@pytest.mark.parametrize("lemma,params,holds", [
    (T5_ENTRY, {"sep": SIGMA_OBSTACLES, "block": 2}, True),
    (T5_ENTRY, {"sep": sp.Rational(27, 10), "block": 2}, False),
    (T5_TANGENT, {"clearance": sp.sqrt(5), "radius": 1, "reach": 2}, True),
    (T5_TANGENT, {"clearance": sp.Rational(22, 10), "radius": 1, "reach": 2}, False),
    (T5_TANGENT, {"clearance": SIGMA_OBSTACLES, "radius": 2, "reach": 2}, True),
])
def test_obstacle_lemmas(lemma, params, holds):
    params = {k: sp.sympify(v) for k, v in params.items()}
    r = prove(lemma, params, engines=BNB)
    assert r["status"] == ("certified" if holds else "refuted"), r["method"]


def test_theorem_scopes():
    at_free = prove_theorem5(SIGMA_FREE, engines=BNB, scopes=("free_space",))
    assert at_free["status"] == "certified"
    both = prove_theorem5(SIGMA_FREE, engines=BNB, search=False)
    assert both["status"] == "unknown" and both["scopes"] == {"free_space": "certified", "obstacles": "not proved"}
    # with the search, the two-disc state refutes the obstacle form at 4/√3 (and up to SIGMA_FILLED_REFUTED)
    known = {(lem.name, tuple(sorted((k, value_text(sp.sympify(v))) for k, v in P.items()))): r
             for lem, P, r in both["_raw"]}  # the chain's lemmas are already proved: only the state is new
    state = prove_theorem5(SIGMA_FREE, engines=BNB, known=known)
    assert state["status"] == "refuted" and state["scopes"] == {"free_space": "certified", "obstacles": "refuted"}
    assert state["counterexample"]["filled_goals"] == [2, 3] and state["counterexample"]["check"]["refutes"]
    assert filled_counterexample(sp.Rational(5, 2)) is None  # above the certified state: nothing claimed
    paper = prove_theorem5(2 * sp.sqrt(3), engines=BNB, search=False)
    assert paper["status"] == "certified"
    below = prove_theorem5(sp.Rational(23, 10), engines=BNB, search=False, scopes=("free_space",))
    assert below["status"] == "refuted" and below["counterexample"]["check"]["refutes"]


# ----- the hexagram and the instance check --------------------------------------------------------------------------
@pytest.mark.parametrize("side", [sp.Rational(2), sp.Rational(23, 10), sp.Rational(2309400, 10**6)])
def test_hexagram_refutes_below_bound(side):
    inst = hexagram(side)
    chk = check_instance(inst, side)
    assert chk["refutes"] and chk["valid_at_sep"]
    truth = _brute_force(inst)  # sympy: optimal assignments and whether each has a standalone goal
    assert truth and not any(truth.values())
    assert {tuple(a["assignment"]) for a in chk["optimal_assignments"]} == set(truth)


@settings(max_examples=12, deadline=None)
@given(st.lists(st.tuples(st.integers(-6, 6), st.integers(-6, 6)), min_size=4, max_size=6, unique=True),
       st.sampled_from([sp.Rational(3, 2), sp.Rational(5, 2)]), st.randoms(use_true_random=False))
def test_free_space_check_matches_brute_force(cells, spacing, rnd):
    """Random small free-space instances: the optimal set and the standalone answer agree with sympy brute force,
    and at separation ≥ 4/√3 (certified) every optimal assignment has a standalone goal."""
    pts = [[spacing * x, spacing * y] for x, y in cells]  # a lattice: separation ≥ spacing
    if len(pts) % 2:
        pts = pts[:-1]
    rnd.shuffle(pts)
    m = len(pts) // 2
    data = {"radius": 1, "starts": [[str(x), str(y)] for x, y in pts[:m]],
            "goals": [[str(x), str(y)] for x, y in pts[m:]]}
    res = check_free_space(load_instance(data))
    truth = _brute_force(data)
    assert {tuple(a["assignment"]) for a in res["assignments"]} == set(truth)
    assert res["verdict"] == ("standalone" if all(truth.values()) else "no-standalone-goal")
    sep2 = min((a[0] - b[0]) ** 2 + (a[1] - b[1]) ** 2 for a, b in itertools.combinations(pts, 2))
    if sep2 >= sp.Rational(16, 3):
        assert res["verdict"] == "standalone"


# ----- commands ----------------------------------------------------------------------------------------------------
def _cli(*args):
    p = subprocess.run([sys.executable, "-m", "amapf_verify.cli", *args], capture_output=True, text=True, timeout=300)
    return p.returncode, p.stdout, p.stderr


def test_check_theorem5_exit_codes(tmp_path):
    bad = tmp_path / "hex.json"
    bad.write_text(json.dumps(hexagram(sp.Rational(23, 10), 6)))
    rc, out, _ = _cli("check-theorem5", str(bad), "--json")
    res = json.loads(out)
    assert rc == 1 and res["verdict"] == "no-standalone-goal" and res["instance"]["goals"]
    rc, out, _ = _cli("check-theorem5", "embedded:corridor")
    assert rc == 0 and "standalone goal" in out
    broken = tmp_path / "broken.json"
    broken.write_text('{"starts": [[0, 0]], "goals": []}')
    rc, _, err = _cli("check-theorem5", str(broken))
    assert rc == 2 and len(err.strip().splitlines()) == 1


def test_plan_allow_below_bound(tmp_path):
    inst = tmp_path / "hex.json"
    inst.write_text(json.dumps(hexagram(sp.Rational(23, 10), 6)))
    out = tmp_path / "plan.json"
    rc, _, err = _cli("plan", str(inst), "-o", str(out))
    assert rc == 1 and "requirements" in err and not out.exists()
    rc, js, err = _cli("plan", str(inst), "-o", str(out), "--allow-below-bound", "--json")
    summary = json.loads(js)
    assert rc == 1 and not out.exists() and summary["certified"] and summary["below_bound"]["violations"] > 0
    state = json.loads((tmp_path / "plan.counterexample.json").read_text())
    assert state["theorem5_check"]["verdict"] == "no-standalone-goal" and "no goal filled" in state["scope"]
    # a valid instance: the flag changes nothing but the report
    rc, js, _ = _cli("plan", "embedded:corridor", "-o", str(out), "--allow-below-bound", "--json", "--trace",
                     str(tmp_path / "t.json"))
    assert rc == 0 and json.loads(js)["below_bound"]["valid"] is True
    assert json.loads((tmp_path / "t.json").read_text())["below_bound"]["valid"] is True


def test_prove_theorem5_cli():
    rc, out, _ = _cli("prove", "theorem5", "--engines", "bnb", "--free-space", "--set", "sep=2.3", "--json")
    r = json.loads(out)["results"][0]
    assert rc == 1 and r["lemma"] == "theorem5" and r["status"] == "refuted" and r["counterexample"]["instance"]
    rc, out, _ = _cli("prove", "theorem5", "--engines", "bnb", "--json")
    r = json.loads(out)["results"][0]
    assert rc == 0 and r["scopes"] == {"free_space": "certified", "obstacles": "certified"}


def test_key_lemma_certificate_round_trip():
    from proofs.certificate import check_certificate, make_certificate

    P = {"sep": SIGMA_FREE, "block": sp.Integer(2)}
    cert = make_certificate(T5_KEY, P, prove(T5_KEY, P, engines=BNB, search=False))
    ok, msgs = check_certificate(json.loads(json.dumps(cert)))
    assert ok, msgs
    cert["params"]["sep"] = "23/10"  # the same proof tree does not prove the lemma at a smaller separation
    assert not check_certificate(cert)[0]


def _seg(a, b):
    return {"start": list(a), "pieces": [{"line": list(b)}]}


def test_examine_balls_undecided_and_decided():
    """Lengths given only as balls: a tie the balls cannot separate is undecided when the two possibly optimal
    assignments disagree, and decided when they agree or when the balls separate them."""
    import flint

    from amapf_verify.certify.theorem5 import PairCost, examine

    # agent 0 → goal 0 passes within 2 of goal 1; agent 1 → goal 1 is far from goal 0; the swap has no blocking
    starts, goals = [(0, 0), (20, 0)], [(10, 0), (10, 1)]
    paths = [[_seg(starts[0], goals[0]), _seg(starts[0], goals[1])], [_seg(starts[1], goals[0]), _seg(starts[1], goals[1])]]

    def ball(mid, rad):
        return PairCost(ball=flint.arb(mid, rad))

    tie = [[ball(10, 1e-6), ball(10, 1e-6)], [ball(10, 1e-6), ball(10, 1e-6)]]
    res = examine(goals, 1, paths, tie)
    # identity: goal 1 is 1 from path 0 and goal 0 is 1 from path 1 (both blocked); swap: the same points — so
    # both possibly optimal assignments have no standalone goal: decided despite the tie
    assert res["verdict"] == "no-standalone-goal" and res["optimal_assignments"] == 2
    assert all(a["optimal"] == "possible" for a in res["assignments"])
    # separated balls: the identity is certainly optimal
    sep = [[ball(10, 1e-6), ball(12, 1e-6)], [ball(12, 1e-6), ball(10, 1e-6)]]
    res = examine(goals, 1, paths, sep)
    assert res["optimal_assignments"] == 1 and res["assignments"][0]["optimal"] == "certain"
    # a tie between an assignment with a standalone goal and one without: undecided
    goals2 = [(10, 0), (10, 30)]
    paths2 = [[_seg(starts[0], goals2[0]), _seg(starts[0], goals2[1])],
              [_seg(starts[1], goals2[0]), _seg(starts[1], goals2[1])]]
    # the swap's paths detour past the other goal (the lengths are the balls, whatever the pieces)
    paths2[0][1] = {"start": [0, 0], "pieces": [{"line": [10, 1]}, {"line": [10, 30]}]}  # passes goal 0
    paths2[1][0] = {"start": [20, 0], "pieces": [{"line": [10, 29]}, {"line": [10, 0]}]}  # passes goal 1
    res = examine(goals2, 1, paths2, tie)
    kinds = {tuple(a["assignment"]): bool(a["standalone_goals"]) for a in res["assignments"]}
    assert set(kinds.values()) == {True, False} and res["verdict"] == "undecided"


# ----- with filled goals: the two-disc 2-cycle state ---------------------------------------------------------------
def _arb(v):
    from fractions import Fraction

    from flint import arb

    f = Fraction(str(v))
    return arb(f.numerator) / f.denominator


def _seg_dist2(p, a, b):
    """arb: squared distance from p to [a, b] (the clamping decided with certainty)."""
    dx, dy = b[0] - a[0], b[1] - a[1]
    u = ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / (dx * dx + dy * dy)
    if u <= 0:
        return (p[0] - a[0]) ** 2 + (p[1] - a[1]) ** 2
    if u >= 1:
        return (p[0] - b[0]) ** 2 + (p[1] - b[1]) ** 2
    assert u > 0 and u < 1
    qx, qy = a[0] + u * dx - p[0], a[1] + u * dy - p[1]
    return qx * qx + qy * qy


def _wraps(P, Q, o):
    """arb: the two ways round the disc B(o, 2) from P to Q: (length, departure point, arrival point)."""
    from flint import arb

    two_pi = 2 * arb.pi()
    out = []
    for sg in (1, -1):
        (px, py), (qx, qy) = ((P[0] - o[0], P[1] - o[1]), (Q[0] - o[0], Q[1] - o[1]))
        dp, dq = (px * px + py * py).sqrt(), (qx * qx + qy * qy).sqrt()
        a_p = arb.atan2(py, px) + sg * (2 / dp).acos()
        a_q = arb.atan2(qy, qx) - sg * (2 / dq).acos()
        span = (a_q - a_p) * sg
        while span < 0:
            span += two_pi
        while span >= two_pi:
            span -= two_pi
        assert span > 0, "undecided arc"
        out.append(((dp * dp - 4).sqrt() + (dq * dq - 4).sqrt() + 2 * span,
                    (o[0] + 2 * a_p.cos(), o[1] + 2 * a_p.sin()), (o[0] + 2 * a_q.cos(), o[1] + 2 * a_q.sin())))
    return out


def test_two_disc_state_refutes_the_obstacle_form_above_4_over_sqrt3():
    """The 2-cycle with two filled goals at σ = 12/5 > 4/√3: proved here without the planner.  Each agent's path is
    its one-disc geodesic round its own filled goal (it misses the other disc, so it is shortest in F, where more
    obstacles only lengthen paths); the other goal lies within 2 of the point where it leaves the circle; and the
    swap, bounded below by one-disc geodesics, costs more (arb balls, decided with certainty)."""
    from proofs.theorem5 import check_state, two_disc_state

    sep = sp.Rational(12, 5)
    assert sep > SIGMA_FREE
    inst = two_disc_state(sep)
    pts = [_sym_point(p) for p in inst["starts"] + inst["goals"]]
    assert all((a - b).dot(a - b) >= sep**2 for a, b in itertools.combinations(pts, 2))
    sA, sB, _, _ = [tuple(_arb(c) for c in p) for p in inst["starts"]]
    tA, tB, o1, o2 = [tuple(_arb(c) for c in p) for p in inst["goals"]]
    q1, q2 = _sym_point(inst["goals"][2]), _sym_point(inst["goals"][3])
    assert (q1 - q2).dot(q1 - q2) >= 16  # the circles lie outside each other's discs
    total_id = 0
    for s, t, own, other, t_other in ((sA, tA, o1, o2, tB), (sB, tB, o2, o1, tA)):
        assert _seg_dist2(own, s, t) < 4  # the straight segment is blocked: the path wraps
        (la, qa, pa), (lb, qb, pb) = _wraps(s, t, own)
        (length, q, p) = (la, qa, pa) if la < lb else (lb, qb, pb)
        assert la < lb or lb < la
        assert _seg_dist2(other, s, q) > 4 and _seg_dist2(other, p, t) > 4  # in F: it misses the other disc
        assert (t_other[0] - p[0]) ** 2 + (t_other[1] - p[1]) ** 2 < 4  # the other goal is blocked
        total_id += length
    swap_lower = 0
    for s, t, own in ((sA, tB, o1), (sB, tA, o2)):
        assert _seg_dist2(own, s, t) < 4
        (la, _, _), (lb, _, _) = _wraps(s, t, own)
        swap_lower += la if la < lb else lb
    assert swap_lower > total_id  # the identity is the unique optimum, and no goal of it is standalone
    chk = check_state(inst, (2, 3), sep)
    assert chk["refutes"] and [a["assignment"] for a in chk["optimal_assignments"]] == [[0, 1]]
    assert all(not a["standalone_goals"] for a in chk["optimal_assignments"])


def test_two_disc_state_is_decided_not_assumed():
    """Moved apart (ρ ≥ 4: each goal more than 2r from the other path's circle) the same construction has a
    standalone goal: the check can say no."""
    from proofs.theorem5 import check_state, two_disc_state

    chk = check_state(two_disc_state(sp.Rational(12, 5), rho=4.3), (2, 3), sp.Rational(12, 5))
    assert not chk["refutes"] and chk["verdict"] == "standalone"
