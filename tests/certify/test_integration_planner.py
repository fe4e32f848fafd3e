"""Integration with the planner (marked ``integration``): float-kernel runs on instances packed within 10⁻¹² of
2√3, their traces re-checked exactly, and planted wrong float decisions caught.  The certifier itself never
imports ``planner``; only this test does."""

import copy
import random
from fractions import Fraction

import pytest
import sympy

from amapf_verify.certify import certify, recheck_trace
from amapf_verify.jsonio import dumps, loads_exact
from amapf_verify.model import load_instance, load_plan

import planner
pytestmark = pytest.mark.integration

TWO_SQRT3 = 2 * sympy.sqrt(3)
#: 2√3 rounded up at the 13th decimal: 0 < d − 2√3 < 10⁻¹²
D = Fraction(int(sympy.ceiling(TWO_SQRT3 * 10 ** 13)), 10 ** 13)


def packed_instance(seed):
    """12 of the 16 points of a 4 × 4 hex lattice of spacing D (rows 3 apart, so diagonal neighbours are
    √(D²/4 + 9) ≥ D apart): 6 starts, 6 goals, chosen by the seed."""
    assert 0 < sympy.Rational(D.numerator, D.denominator) - TWO_SQRT3 < sympy.Rational(1, 10 ** 12)
    lattice = [[str(D * i + (D / 2 if j % 2 else 0)), str(3 * j)] for j in range(4) for i in range(4)]
    pts = random.Random(seed).sample(lattice, 12)
    return load_instance({"radius": 1, "starts": pts[:6], "goals": pts[6:]})


def float_run(seed):
    inst = packed_instance(seed)
    res = planner.plan(inst, algorithm="relaxed", kernel="float")
    assert res.solved, res.error
    # as files: JSON text, numbers read back exactly
    return inst, loads_exact(dumps(res.trace)), load_plan(loads_exact(dumps(res.plan.to_json("float"))))


def decisions(report):
    return {d["decision"] for d in report.disagreements}


@pytest.mark.parametrize("seed", [6, 112])
def test_float_runs_recheck_and_certify(seed):
    inst, trace, plan = float_run(seed)
    branches = [it["branch"] for it in trace["iterations"]]
    assert "6a" in branches
    rep = recheck_trace(inst, trace)
    assert rep.agrees, rep.disagreements
    cert = certify(inst, plan)
    # straight-line plans are exact in floats; arcs written by a float planner end off their circles
    assert cert.certified or {v.check for v in cert.violations} <= {"arc_off_circle"}, cert.violations


def _first(trace, branch):
    return next(i for i, it in enumerate(trace["iterations"]) if it["branch"] == branch)


@pytest.mark.parametrize("seed, branch", [(6, "6a"), (112, "6a"), (112, "6b")])
def test_planted_flip_and_moved_junction_caught(seed, branch):
    inst, trace, _ = float_run(seed)
    k = _first(trace, branch)
    flipped = copy.deepcopy(trace)
    flipped["iterations"][k]["branch"] = "6b" if branch == "6a" else "6a"
    assert "branch" in decisions(recheck_trace(inst, flipped))
    moved = copy.deepcopy(trace)
    x = float(moved["iterations"][k]["junction"][0])
    moved["iterations"][k]["junction"][0] = repr(x + 1e-13)  # the double a float planner would have written
    assert "junction" in decisions(recheck_trace(inst, moved))


def test_planted_non_standalone_goal_caught():
    inst, trace, _ = float_run(112)
    # find an iteration and a goal whose other assigned paths pass within 2 of it — ground truth from sympy
    # (the paths of a packed instance without obstacles are straight segments, or arcs round filled goals)
    for k, it in enumerate(trace["iterations"]):
        for entry in it["assignment"]:
            g = entry["goal"]
            if g == it["standalone_goal"]:
                continue
            tau = sympy.Point2D(*(sympy.Rational(str(c)) for c in inst.goals[g]))
            close = False
            for other in it["assignment"]:
                if other["agent"] == entry["agent"]:
                    continue
                path = trace["paths"][other["path"]]
                pts = [path["start"]] + [pc["line"] for pc in path["pieces"] if "line" in pc]
                if len(pts) != len(path["pieces"]) + 1:
                    continue  # an arc: skip this path for the ground truth
                for a, b in zip(pts, pts[1:]):
                    seg = sympy.Segment2D(sympy.Point2D(*map(lambda c: sympy.Rational(str(c)), a)),
                                          sympy.Point2D(*map(lambda c: sympy.Rational(str(c)), b)))
                    if sympy.N(seg.distance(tau) - 2, 50) < 0:
                        close = True
            if close:
                planted = copy.deepcopy(trace)
                planted["iterations"][k]["standalone_goal"] = g
                planted["iterations"][k]["standalone_agent"] = entry["agent"]
                assert "standalone" in decisions(recheck_trace(inst, planted))
                return
    pytest.fail("no non-standalone goal to plant in this run")
