"""The certified lower bound on a timed plan's cost (issue 20.5).  Ground truth: sympy's exact square roots and a
brute-force minimum over every assignment."""

import itertools

import pytest
import sympy
from hypothesis import given, settings
from hypothesis import strategies as st

from amapf_verify.certify.cost import cost_bound

from .helpers import instance, line, move, plan


def exact_distance(p, q):
    return sympy.sqrt((sympy.Rational(p[0]) - sympy.Rational(q[0])) ** 2 + (sympy.Rational(p[1]) - sympy.Rational(q[1])) ** 2)


def straight_plan(starts, goals, assignment, times, **fields):
    return plan([move(i, g, starts[i], [line(*goals[g])], times=list(times[i])) for i, g in enumerate(assignment)],
                kind="timed", **fields)


def test_labeled_bound_is_the_sum_of_straight_durations():
    starts, goals = [(0, 0), (10, 0), (0, 7)], [(3, 4), (10, 5), ("1/2", "1/3")]
    truth = sum(exact_distance(s, g) for s, g in zip(starts, goals)) / sympy.Rational(3, 2)
    # every agent takes 10 time units from t = 2 on: cost Σ (12 − 2) = 30
    p = straight_plan(starts, goals, [0, 1, 2], [(2, 12)] * 3, agents="labeled", max_speed="3/2")
    c = cost_bound(instance(starts, goals), p)
    assert c["cost"] == "30" and c["counted_from"] == "2"
    assert c["lower_bound_float"] <= float(truth) <= c["lower_bound_float"] + 1e-12
    assert c["gap_float"] >= float(30 - truth) and c["gap_float"] == pytest.approx(float(30 - truth), rel=1e-12)


def test_anonymous_bound_is_the_optimal_assignment():
    # agents on a line, goals shifted: the optimal matching is not the plan's (which crosses)
    starts, goals = [(0, 0), (4, 0), (8, 0)], [(9, 3), (1, 3), (5, 3)]
    best = min(sum(exact_distance(starts[i], goals[s]) for i, s in enumerate(sigma))
               for sigma in itertools.permutations(range(3)))
    p = straight_plan(starts, goals, [0, 1, 2], [(0, 20)] * 3)
    c = cost_bound(instance(starts, goals), p)
    assert c["lower_bound_float"] <= float(best) <= c["lower_bound_float"] + 1e-9
    assert c["cost_float"] == 60


@settings(max_examples=25, deadline=None)
@given(pts=st.lists(st.tuples(st.integers(-6, 6), st.integers(-6, 6)), min_size=8, max_size=8, unique=True))
def test_anonymous_bound_is_sound_and_tight(pts):
    starts, goals = pts[:4], pts[4:]
    best = min(sum(exact_distance(starts[i], goals[s]) for i, s in enumerate(sigma))
               for sigma in itertools.permutations(range(4)))
    p = plan([], kind="timed")  # the bound does not depend on the plan's moves; a plan without moves costs 0
    c = cost_bound(instance(starts, goals, radius="1/100"), p)
    assert c["lower_bound_float"] <= float(best) + 1e-12  # sound (never above the true optimum)
    assert c["lower_bound_float"] >= float(best) - 1e-6  # and tight: the LP's duals are optimal


def test_sequential_plans_have_no_cost_bound():
    starts, goals = [(0, 0)], [(0, 5)]
    assert cost_bound(instance(starts, goals), plan([move(0, 0, (0, 0), [line(0, 5)])])) is None
