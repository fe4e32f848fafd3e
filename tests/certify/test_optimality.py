"""The assignment optimality certificate: valid duals certify, a corrupted dual is rejected (decided exactly where
floats cannot), ties that the bounds cannot separate are reported as undecided; planner traces carry
certificates that ``recheck_trace`` confirms and rejects once tampered with.  Ground truth: hand-computed duals
on rational instances (distances 1, 5, √101)."""

import copy
from fractions import Fraction as F

import flint
import pytest

import planner
from amapf_verify.model import embedded
from amapf_verify.certify import recheck_trace
from amapf_verify.certify.optimality import check_assignment, check_trace_certificates

SQRT101_ABOVE = F("10.0498756211208902703")  # √101 = 10.04987562112089027021926…
SQRT101_BELOW = F("10.0498756211208902702")


def two_by_two(v1):
    """Starts (0,0), (10,0); goals (0,1), (10,1); σ = identity with paths of length 1; u = (1, 1 − v1)."""
    starts = [(F(0), F(0)), (F(10), F(0))]
    goals = [(F(0), F(1)), (F(10), F(1))]
    u = {0: F(1), 1: 1 - v1}
    v = {0: F(0), 1: v1}
    return check_assignment(starts, goals, {0: 0, 1: 1}, {0: flint.arb(1), 1: flint.arb(1)}, u, v)


def test_valid_duals_certify_the_unique_optimum():
    rep = two_by_two(F(0))
    assert rep.verdict == "optimal" and rep.violations == [] and rep.gap[0] <= 0 <= rep.gap[1]


def test_a_dual_just_inside_its_bound_is_decided_exactly_and_accepted():
    rep = two_by_two(SQRT101_BELOW - 1)  # u_0 + v_1 = √101 − 10⁻²⁰: floats cannot tell
    assert rep.decided_exactly >= 1
    assert rep.verdict == "optimal"


def test_a_corrupted_dual_is_rejected():
    rep = two_by_two(SQRT101_ABOVE - 1)  # u_0 + v_1 = √101 + 10⁻²⁰
    assert rep.verdict == "rejected" and (0, 1) in rep.violations
    assert two_by_two(F(10)).verdict == "rejected"  # and grossly: u_0 + v_1 = 11


def test_a_tie_is_reported_not_certified():
    starts = [(F(0), F(0)), (F(6), F(0))]
    goals = [(F(3), F(4)), (F(3), F(-4))]  # every pair at distance 5: both assignments optimal
    rep = check_assignment(starts, goals, {0: 0, 1: 1}, {0: flint.arb(5), 1: flint.arb(5)},
                           {0: F(5), 1: F(5)}, {0: F(0), 1: F(0)})
    assert rep.verdict == "undecided" and set(rep.ties) == {(0, 1), (1, 0)}


def test_attested_bounds_are_used_only_where_given():
    starts = [(F(0), F(0)), (F(10), F(0))]
    goals = [(F(0), F(1)), (F(10), F(1))]
    u, v = {0: F(1), 1: F(-11)}, {0: F(0), 1: F(12)}  # u_0 + v_1 = 13 > √101: needs an attested bound ≥ 13
    lengths = {0: flint.arb(1), 1: flint.arb(1)}
    assert check_assignment(starts, goals, {0: 0, 1: 1}, lengths, u, v).verdict == "rejected"
    rep = check_assignment(starts, goals, {0: 0, 1: 1}, lengths, u, v, {(0, 1): F(14)})
    assert rep.verdict == "optimal" and rep.attested_bounds_used == 1


@pytest.fixture(scope="module")
def traced():
    inst = embedded.load("fig3_step6b")
    return inst, planner.plan(inst, "relaxed", "exact").trace


def test_planner_traces_carry_certificates_the_recheck_confirms(traced):
    inst, trace = traced
    rep = recheck_trace(inst, trace)
    assert rep.agrees
    assert rep.optimality["rejected"] == 0
    assert rep.optimality["certified"] + rep.optimality["undecided"] == len(trace["assignment_certificates"])
    assert all(isinstance(it["assignment_certificate"], int) for it in trace["iterations"])


def test_a_tampered_trace_certificate_is_rejected(traced):
    inst, trace = traced
    bad = copy.deepcopy(trace)
    cert = bad["assignment_certificates"][0]
    cert["u"][0] = repr(float(cert["u"][0]) + 1.0)
    out = check_trace_certificates(inst, bad)
    assert out["rejected"] == 1
    rep = recheck_trace(inst, bad)
    assert not rep.agrees and any(d["decision"] == "assignment_optimality" for d in rep.disagreements)
