"""Trace decision re-check: hand-computed traces agree; planted wrong decisions are caught.  Ground truth: the
hand derivations in helpers.py, and sympy for the float-packed instance."""

import json

import pytest
import sympy

from amapf_verify.certify import recheck_trace
from amapf_verify.errors import MalformedInput
from amapf_verify.jsonio import loads_exact

from .helpers import edited, instance, line, trace_6a, trace_6b


def decisions(report):
    return sorted({d["decision"] for d in report.disagreements})


@pytest.mark.parametrize("make", [trace_6a, trace_6b])
def test_hand_traces_agree(make, exact_kernel):
    inst, t = make()
    rep = recheck_trace(inst, t, kernel=exact_kernel)
    assert rep.agrees, rep.disagreements
    assert rep.checked["junction"] == 1


def test_trace_round_trips_through_json():
    inst, t = trace_6a()
    rep = recheck_trace(inst, loads_exact(json.dumps(t)))
    assert rep.agrees


@pytest.mark.parametrize("edit, expected", [
    (lambda t: t["iterations"][0].update(branch="6b"), "branch"),
    (lambda t: t["iterations"][0].update(blocker=0), "blocker"),
    (lambda t: t["iterations"][0].update(junction=["5 + sqrt(3) + 1/10000000000000", 0]), "junction"),
    (lambda t: t["iterations"][0].update(blocking_point=["5 + sqrt(3)/2", 0]), "blocking_point"),
    (lambda t: t["paths"].__setitem__(2, {"start": [5, 1], "pieces": [line(7, 0), line(10, 0)]}), "move_path"),
    (lambda t: t["iterations"][0]["move"].update(agent=0), "move"),
    (lambda t: t["iterations"][0].update(standing=[[1, 1]]), "standing"),
])
def test_planted_errors_caught_6a(edit, expected):
    inst, t = trace_6a()
    rep = recheck_trace(inst, edited(t, edit))
    assert expected in decisions(rep), rep.disagreements
    assert all(d["trace_kernel"] == "exact" for d in rep.disagreements)


def test_planted_errors_caught_6b():
    inst, t = trace_6b()
    assert "branch" in decisions(recheck_trace(inst, edited(t, lambda t: t["iterations"][0].update(branch="6a"))))
    moved = edited(t, lambda t: t["iterations"][0].update(junction=[8, "1/10000000000000"]))
    assert "junction" in decisions(recheck_trace(inst, moved))


def test_non_standalone_goal_caught():
    # goal 1 = (3, 1.9) lies within 2 of γ_0 (the x axis): picking it as standalone is wrong
    inst = instance([(0, 0), (7, 5)], [(10, 0), (3, "1.9")])
    t = {"format": "amapf-verify-trace/1", "algorithm": "relaxed", "kernel": "exact", "radius": 1,
         "paths": [{"start": [0, 0], "pieces": [line(10, 0)]}, {"start": [7, 5], "pieces": [line(3, "1.9")]}],
         "iterations": [{"index": 0, "remaining_starts": [0, 1], "remaining_goals": [0, 1], "filled_goals": [],
                         "assignment": [{"agent": 0, "goal": 0, "path": 0, "length": 10},
                                        {"agent": 1, "goal": 1, "path": 1, "length": 5}],
                         "standalone_goal": 1, "standalone_agent": 1, "blocker": None, "blocking_point": None,
                         "blocking_piece": None, "blocking_ties": [], "branch": "5", "junction": None,
                         "junction_piece": None, "move": {"agent": 1, "goal": 1, "path": 1}}]}
    assert decisions(recheck_trace(inst, t)) == ["standalone"]
    ok = edited(t, lambda t: t["iterations"][0].update(standalone_goal=0, standalone_agent=0,
                                                       move={"agent": 0, "goal": 0, "path": 0}))
    assert recheck_trace(inst, ok).agrees


# ----- float traces from an instance packed within 1e-12 of 2√3 ----------------------------------------------
def packed_float_trace():
    """s_i = (7 − 10⁻¹², fl(√3)) is 2√3 + O(10⁻¹²) from τ = (10, 0); γ_j runs along the x axis and leaves s_i's
    2-disc at x = x_i + √(4 − y_i²) ≈ 8 − 10⁻¹², which is 2 + O(10⁻¹²) from τ: step 6(a), decided by 10⁻¹².
    Numbers are the doubles a float planner would write; the exact exit point comes from sympy."""
    xi, yi = 7 - 1e-12, float(sympy.sqrt(3))
    # a float planner writes the shortest decimal of each double, which is read back exactly as that decimal
    X, Y = sympy.Rational(repr(xi)), sympy.Rational(repr(yi))
    exit_x = X + sympy.sqrt(4 - Y ** 2)
    assert 10 - exit_x > 2  # ground truth: 6(a)
    jx = float(sympy.N(exit_x, 30))
    inst = instance([(0, 0), (repr(xi), repr(yi))], [(10, 0), (3, "1.9")])
    t = {"format": "amapf-verify-trace/1", "algorithm": "relaxed", "kernel": "float", "radius": 1,
         "paths": [{"start": [0, 0], "pieces": [line(10, 0)]},
                   {"start": [xi, yi], "pieces": [line(3, 1.9)]},
                   {"start": [xi, yi], "pieces": [line(jx, 0.0), line(10, 0)]}],
         "iterations": [{"index": 0, "remaining_starts": [0, 1], "remaining_goals": [0, 1], "filled_goals": [],
                         "assignment": [{"agent": 0, "goal": 0, "path": 0, "length": 10.0},
                                        {"agent": 1, "goal": 1, "path": 1, "length": 4.0}],
                         "standalone_goal": 0, "standalone_agent": 0, "blocker": 1, "blocking_point": [jx, 0.0],
                         "blocking_piece": 0, "blocking_ties": [], "branch": "6a", "junction": [jx, 0.0],
                         "junction_piece": 0, "move": {"agent": 1, "goal": 0, "path": 2},
                         "lemma2": {"A": [jx, 0.0], "B": [xi, yi]}, "standing": [[0, 0]]}]}
    return inst, t


def as_read(t):
    """The trace as `check --trace` reads it: JSON text, numbers exact decimals."""
    return loads_exact(json.dumps(t))


def test_packed_float_trace_agrees():
    inst, t = packed_float_trace()
    rep = recheck_trace(inst, as_read(t))
    assert rep.agrees, rep.disagreements
    assert rep.trace_kernel == "float"


@pytest.mark.parametrize("edit, expected", [
    (lambda t: t["iterations"][0].update(branch="6b"), "branch"),  # flip a branch
    (lambda t: t["iterations"][0]["junction"].__setitem__(0, t["iterations"][0]["junction"][0] + 1e-13),
     "junction"),  # move the junction by 1e-13
    (lambda t: t["iterations"][0].update(standalone_goal=1, standalone_agent=1), "standalone"),  # not standalone
])
def test_packed_float_planted_errors_caught(edit, expected):
    inst, t = packed_float_trace()
    rep = recheck_trace(inst, as_read(edited(t, edit)))
    assert expected in decisions(rep), rep.disagreements
    assert all(d["trace_kernel"] == "float" for d in rep.disagreements)


def test_malformed_trace():
    inst, t = trace_6a()
    with pytest.raises(MalformedInput):
        recheck_trace(inst, {"format": "nope"})
    with pytest.raises(MalformedInput):
        recheck_trace(inst, edited(t, lambda t: t["iterations"][0].update(standalone_goal=7)))
