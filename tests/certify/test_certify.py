"""The certifier on hand-made plans whose answer is known by construction (every kernel where it can see it)."""

import json
from fractions import Fraction

import pytest

from amapf_verify.certify import certify
from amapf_verify.errors import MalformedInput
from amapf_verify.jsonio import dumps

from .helpers import arc, instance, line, move, plan, row_instance, row_plan_moves

EPS30 = "0." + "0" * 29 + "1"  # 1e-30 as an exact decimal
EPS24 = "0." + "0" * 23 + "1"


def minus(x, eps):
    """x − eps as exact p/q text (instances take rationals, not expressions)."""
    return str(Fraction(str(x)) - Fraction(eps))


def checks(cert):
    return sorted({v.check for v in cert.violations})


def test_row_plan_certified(kernel):
    starts, goals = row_instance(4)
    cert = certify(instance(starts, goals), plan(row_plan_moves(4)), kernel=kernel)
    assert cert.certified, cert.violations
    assert cert.min_agent_gap["distance_float"] == 4.0
    assert cert.to_json()["certified"] is True


def test_certificate_is_deterministic():
    starts, goals = row_instance(3)
    a = dumps(certify(instance(starts, goals), plan(row_plan_moves(3))).to_json())
    b = dumps(certify(instance(starts, goals), plan(row_plan_moves(3))).to_json())
    assert a == b


# ----- sequential agent gaps: touching is safe, 1e-30 closer is not -------------------------------------------
def passing(standing_x, kernel):
    """Agent 0 goes (0, 0) → (0, 6) while agent 1 stands at (standing_x, 3); then agent 1 goes to (20, 3)."""
    inst = instance([(0, 0), (standing_x, 3)], [(0, 6), (20, 3)])
    p = plan([move(0, 0, (0, 0), [line(0, 6)]), move(1, 1, (standing_x, 3), [line(20, 3)])])
    return certify(inst, p, kernel=kernel)


def test_touching_is_safe(kernel):
    cert = passing(2, kernel)
    assert cert.certified
    assert cert.min_agent_gap["distance"] == "2" and cert.min_agent_gap["gap_float"] == 0.0


def test_just_inside_is_a_violation(exact_kernel):
    cert = passing(minus(2, EPS30), exact_kernel)
    assert not cert.certified
    (v,) = cert.violations
    assert (v.check, v.move, v.agent, v.piece, v.other_agent) == ("agent_gap", 0, 0, 0, 1)
    assert v.gap_float < 0
    assert exact_kernel.sign(exact_kernel.num(v.gap) + exact_kernel.num(EPS30)) == 0  # gap = −1e-30 exactly


def arc_past(standing_y, kernel):
    """Agent 0 turns round (0, 0) from (3, 0) to (0, 3) (radius 3); agent 1 stands at (3, y): at y = 4 it is
    exactly 5 from the centre, so exactly 2 from the arc point (9/5, 12/5)."""
    inst = instance([(3, 0), (3, standing_y)], [(0, 3), (3, 20)])
    p = plan([move(0, 0, (3, 0), [arc(0, 0, 0, 3)]), move(1, 1, (3, standing_y), [line(3, 20)])])
    return certify(inst, p, kernel=kernel)


def test_arc_touching_is_safe(kernel):
    assert arc_past(4, kernel).certified


def test_arc_just_inside_is_a_violation(exact_kernel):
    cert = arc_past(minus(4, EPS30), exact_kernel)
    assert checks(cert) == ["agent_gap"] and cert.violations[0].piece == 0


def test_clockwise_arc_goes_the_other_way(kernel):
    # the same ends clockwise sweep three quarters, through (0, −3) and (−3, 0): agent 1 at (−3, −1) is then
    # √10 − 3 < 2 from the arc, but far from the counter-clockwise quarter
    inst = instance([(3, 0), (-3, -1)], [(0, 3), (-30, -1)])
    p = plan([move(0, 0, (3, 0), [arc(0, 0, 0, 3, ccw=False)]), move(1, 1, (-3, -1), [line(-30, -1)])])
    cert = certify(inst, p, kernel=kernel)
    assert checks(cert) == ["agent_gap"]
    p_ccw = plan([move(0, 0, (3, 0), [arc(0, 0, 0, 3)]), move(1, 1, (-3, -1), [line(-30, -1)])])
    assert certify(inst, p_ccw, kernel=kernel).certified


# ----- obstacles and bounds ------------------------------------------------------------------------------------
SQUARE = [(4, 2), (6, 2), (6, 4), (4, 4)]


def near_square(x, kernel, bounds=None):
    inst = instance([(x, 0)], [(x, 6)], obstacles=[SQUARE], bounds=bounds)
    return certify(inst, plan([move(0, 0, (x, 0), [line(x, 6)])]), kernel=kernel)


def test_obstacle_touching_band_is_safe(kernel):
    cert = near_square(3, kernel)
    assert cert.certified and cert.min_clearance["distance"] == "1"


def test_obstacle_band_violation(exact_kernel):
    cert = near_square(str(3 + Fraction(EPS24)), exact_kernel)
    assert checks(cert) == ["clearance"] and cert.violations[0].obstacle == 0


def test_path_through_obstacle_interior(kernel):
    inst = instance([(0, 3)], [(10, 3)], obstacles=[[(-1, -1), (11, -1), (11, 7), (-1, 7)]])
    cert = certify(inst, plan([move(0, 0, (0, 3), [line(10, 3)])]), kernel=kernel)
    assert checks(cert) == ["clearance"]
    assert cert.violations[0].distance == "0"


def test_arc_round_a_vertex_at_exactly_r(kernel):
    # round the corner (4, 2) of the square at radius 1, from (4, 1) to (3, 2), clockwise (outside the square)
    inst = instance([(7, 1)], [(3, 6)], obstacles=[SQUARE])
    p = plan([move(0, 0, (7, 1), [line(4, 1), arc(4, 2, 3, 2, ccw=False), line(3, 6)])])
    cert = certify(inst, p, kernel=kernel)
    assert cert.certified, cert.violations
    assert cert.min_clearance["distance"] == "1"
    p_in = plan([move(0, 0, (7, 1), [line(4, 1), arc(4, 2, 3, 2, ccw=True), line(3, 6)])])  # through the square
    assert "clearance" in checks(certify(inst, p_in, kernel=kernel))


def test_bounds(kernel):
    box = [[-10, -1], [10, 7]]
    assert near_square(-9, kernel, bounds=box).certified  # exactly r from the left wall
    assert checks(near_square("-9.5", kernel, bounds=box)) == ["bounds"]
    # an arc whose ends are inside but whose bulge crosses the top wall (y = 7 − r = 6 is the limit)
    inst = instance([(-3, 4)], [(3, 4)], bounds=box)
    cert = certify(inst, plan([move(0, 0, (-3, 4), [arc(0, 4, 3, 4, ccw=False)])]), kernel=kernel)
    assert checks(cert) == ["bounds"]


def test_idle_agent_inside_obstacle(kernel):
    inst = instance([(5, 3), (0, 0)], [(5, 3), (0, 6)], obstacles=[SQUARE])
    cert = certify(inst, plan([move(1, 1, (0, 0), [line(0, 6)])]), kernel=kernel)
    assert checks(cert) == ["clearance"]


# ----- continuity and goals ---------------------------------------------------------------------------------------
def test_continuity_violations(kernel):
    starts, goals = row_instance(2)
    inst = instance(starts, goals)
    moves = row_plan_moves(2)
    moves[0]["path"]["start"] = [0, "0.000001"]
    assert "continuity" in checks(certify(inst, plan(moves), kernel=kernel))
    off = [move(0, 0, (0, 0), [arc(0, 3, 0, "6.0001")])] + row_plan_moves(2)[1:]
    assert "arc_off_circle" in checks(certify(inst, plan(off), kernel=kernel))
    wrong = [move(0, 0, (0, 0), [line(0, 5)])] + row_plan_moves(2)[1:]
    assert {"wrong_goal", "goals"} <= set(checks(certify(inst, plan(wrong), kernel=kernel)))


def test_goal_occupancy(kernel):
    starts, goals = row_instance(3)
    inst = instance(starts, goals)
    moves = row_plan_moves(3)
    assert checks(certify(inst, plan(moves[:2]), kernel=kernel)) == ["goals"]  # a dropped move
    twice = moves + [move(0, 0, (0, 6), [line(0, 8), line(0, 6)])]
    assert "moved_twice" in checks(certify(inst, plan(twice), kernel=kernel))
    # agent 2 sent to goal 1 (occupied): goal 1 holds two agents, goal 2 none
    clash = moves[:2] + [move(2, 1, (8, 0), [line(8, 3), line(4, 6)])]
    cert = certify(inst, plan(clash), kernel=kernel)
    assert {"goals", "agent_gap"} <= set(checks(cert))


def test_order_matters(kernel):
    inst = instance([(0, 0), (4, 0)], [(8, 0), (4, 8)])
    b_up, a_right = move(1, 1, (4, 0), [line(4, 8)]), move(0, 0, (0, 0), [line(8, 0)])
    assert certify(inst, plan([b_up, a_right]), kernel=kernel).certified
    assert checks(certify(inst, plan([a_right, b_up]), kernel=kernel)) == ["agent_gap"]


def test_malformed():
    starts, goals = row_instance(2)
    inst = instance(starts, goals)
    with pytest.raises(MalformedInput, match="agent 5 out of range"):
        certify(inst, plan([move(5, 0, (0, 0), [line(0, 6)])]))
    with pytest.raises(MalformedInput, match="goal 9 out of range"):
        certify(inst, plan([move(0, 9, (0, 0), [line(0, 6)])]))
    with pytest.raises(MalformedInput, match="radius"):
        certify(inst, plan(row_plan_moves(2), radius=2))
    with pytest.raises(MalformedInput, match="non-decreasing"):
        certify(inst, plan([move(0, 0, (0, 0), [line(0, 6)], times=[2, 1])], kind="timed"))


def test_violation_json_fields():
    cert = passing(minus(2, EPS30), "exact")
    v = cert.to_json()["violations"][0]
    assert set(v) >= {"check", "move", "agent", "piece", "other_agent", "distance", "distance_float", "gap",
                      "gap_float", "required"}
    json.dumps(cert.to_json())
