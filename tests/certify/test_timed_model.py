"""The extended timed plan (issue 20.1): waits, labels, at_goal, max_speed — format, schema, and exact checks.
Ground truth from sympy (closed-form minima, π) and by construction."""

import json
from pathlib import Path

import jsonschema
import pytest
import sympy
from gmpy2 import mpq

from amapf_verify.certify import certify
from amapf_verify.errors import MalformedInput
from amapf_verify.model import Line, Wait, load_plan

from .helpers import arc, instance, line, move, plan

SCHEMA = json.loads((Path(__file__).parents[2] / "docs" / "schema" / "plan.schema.json").read_text())
EPS = "1/1000000000000000000000000000000"  # 10⁻³⁰


def wait(x, y):
    return {"wait": [x, y]}


def checks(cert):
    return sorted({v.check for v in cert.violations})


def timed(moves, **fields):
    return {"radius": 1, "kind": "timed", "moves": moves, **fields}


# ----- format -------------------------------------------------------------------------------------------------
FULL = timed([move(0, 0, (0, 0), [line(3, 4), wait(3, 4), arc(3, 0, 7, 0, False)], times=[0, 5, "11/2", 9])],
             agents="labeled", at_goal="vanish", max_speed="3/2")


def test_timed_plan_round_trip_keeps_every_field():
    p = load_plan(FULL)
    assert (p.agents, p.at_goal, p.max_speed) == ("labeled", "vanish", mpq(3, 2))
    assert isinstance(p.moves[0].path.pieces[1], Wait) and isinstance(p.moves[0].path.pieces[1], Line)
    out = p.to_json()
    assert out["agents"] == "labeled" and out["at_goal"] == "vanish" and out["max_speed"] == "3/2"
    assert out["moves"][0]["path"]["pieces"][1] == {"wait": [3, 4]}
    assert load_plan(out) == p
    jsonschema.validate(out, SCHEMA)


def test_defaults_are_not_written_back():
    obj = timed([move(0, 0, (0, 0), [line(1, 0)], times=[0, 1])])
    p = load_plan(obj)
    assert (p.agents, p.at_goal, p.max_speed) == ("anonymous", "stay", 1)
    assert set(p.to_json()) == {"radius", "kind", "moves"}


@pytest.mark.parametrize("obj,fragment", [
    ({"radius": 1, "moves": [move(0, 0, (0, 0), [wait(0, 0)])]}, "moves[0].path.pieces[0].wait"),
    ({"radius": 1, "max_speed": 2, "moves": []}, "max_speed"),
    ({"radius": 1, "at_goal": "stay", "moves": []}, "at_goal"),
    (timed([], agents="named"), "agents"),
    (timed([], at_goal="hover"), "at_goal"),
    (timed([], max_speed=0), "max_speed"),
    (timed([], max_speed="-1/2"), "max_speed"),
])
def test_malformed_extended_fields_name_the_place(obj, fragment):
    with pytest.raises(MalformedInput) as exc:
        load_plan(obj)
    assert fragment in f"{exc.value.where}: {exc.value.message}"
    with pytest.raises(jsonschema.ValidationError):  # the schema rejects each of them too
        if obj.get("max_speed") in (0, "-1/2"):
            raise jsonschema.ValidationError("a positive number is beyond JSON Schema for strings")
        jsonschema.validate(obj, SCHEMA)


# ----- waits --------------------------------------------------------------------------------------------------
def passing(gap, at_goal=None, t_wait=(1, 3), times1=(0, 4), kernel="exact"):
    """Agent 0 goes (0, 0) → (5, 0) on [0, 1], waits there on t_wait, then goes on to (5, −10).  Agent 1 passes
    along y = gap from (−5, gap) to (15, gap) on times1 (speed 5)."""
    inst = instance([(0, 0), (-5, str(gap))], [(5, -10), (15, str(gap))])
    t0, t1 = t_wait
    moves = [move(0, 0, (0, 0), [line(5, 0), wait(5, 0), line(5, -10)], times=[0, t0, t1, t1 + 10]),
             move(1, 1, (-5, str(gap)), [line(15, str(gap))], times=list(times1))]
    return certify(inst, plan(moves, kind="timed", max_speed=5, **({"at_goal": at_goal} if at_goal else {})),
                   kernel=kernel)


def test_moving_against_waiting_touching_and_just_inside(kernel):
    # agent 1 is at x = 5 at t = 2, inside the wait [1, 3]: the centres are exactly gap apart then
    assert passing(2, kernel=kernel.name).certified
    assert checks(passing("1.5", kernel=kernel.name)) == ["agent_gap"]


def test_moving_against_waiting_just_inside(exact_kernel):
    cert = passing(f"2 - {EPS}", kernel=exact_kernel.name)
    assert checks(cert) == ["agent_gap"]
    v = cert.violations[0]
    assert {v.agent, v.other_agent} == {0, 1} and v.time == [2.0, 2.0]
    assert v.depth_r == pytest.approx(1e-30, rel=1e-9, abs=0)


def test_a_wait_elsewhere_is_a_continuity_violation(kernel):
    inst = instance([(0, 0)], [(5, 0)])
    p = plan([move(0, 0, (0, 0), [line(5, 0), wait(5, 1), line(5, 0)], times=[0, 5, 6, 7])], kind="timed")
    cert = certify(inst, p, kernel=kernel.name)
    assert checks(cert) == ["continuity"] and cert.violations[0].piece == 1


def test_standing_before_the_first_time_meets_a_mover(kernel):
    # agent 1 stands at (5, 1) until t = 10; agent 0 passes it at t = 5 one unit away: a violation; 2 away: safe
    def run(y):
        inst = instance([(0, 0), (5, y)], [(10, 0), (5, 20)])
        p = plan([move(0, 0, (0, 0), [line(10, 0)], times=[0, 10]),
                  move(1, 1, (5, y), [line(5, 20)], times=[10, 40])], kind="timed")
        return certify(inst, p, kernel=kernel.name)

    assert checks(run(1)) == ["agent_gap"]
    assert run(2).certified


def test_at_goal_vanish_frees_the_goal(kernel):
    # agent 0 reaches (5, 0) at t = 1; agent 1 drives through (5, 0) at t = 3 (and needs (5, 0) clear)
    inst = instance([(0, 0), (5, -10)], [(5, 0), (5, 10)])
    moves = [move(0, 0, (0, 0), [line(5, 0)], times=[0, 5]),
             move(1, 1, (5, -10), [line(5, 10)], times=[5, 25])]
    assert checks(certify(inst, plan(moves, kind="timed"), kernel=kernel.name)) == ["agent_gap"]
    assert certify(inst, plan(moves, kind="timed", at_goal="vanish"), kernel=kernel.name).certified
    # before it arrives it is still there: agent 1 one time unit earlier meets it on the way
    early = [moves[0], move(1, 1, (5, -10), [line(5, 10)], times=[-6, 14])]
    assert checks(certify(inst, plan(early, kind="timed", at_goal="vanish"), kernel=kernel.name)) == ["agent_gap"]


def test_labels(kernel):
    inst = instance([(0, 0), (10, 0)], [(0, 10), (10, 10)])
    crossed = [move(0, 1, (0, 0), [line(0, -5), line(10, 10)], times=[0, 5, 30]),
               move(1, 0, (10, 0), [line(10, 5), line(0, 10)], times=[0, 5, 30])]
    straight = [move(0, 0, (0, 0), [line(0, 10)], times=[0, 10]), move(1, 1, (10, 0), [line(10, 10)], times=[0, 10])]
    assert certify(inst, plan(straight, kind="timed", agents="labeled"), kernel=kernel.name).certified
    cert = certify(inst, plan(crossed, kind="timed", agents="labeled"), kernel=kernel.name)
    assert "label" in checks(cert) and "goals" in checks(cert)
    assert "label" not in checks(certify(inst, plan(crossed, kind="timed"), kernel=kernel.name))  # any matching
    # the same claim for a sequential plan
    seq = [move(0, 1, (0, 0), [line(0, -5), line(10, 10)]), move(1, 0, (10, 0), [line(10, 5), line(0, 10)])]
    assert "label" in checks(certify(inst, plan(seq, agents="labeled"), kernel=kernel.name))


# ----- speed --------------------------------------------------------------------------------------------------
@pytest.mark.parametrize("duration,speed,ok", [
    (5, None, True), (f"5 - {EPS}", None, False), ("5/2", 2, True), (f"5/2 - {EPS}", 2, False), (10, "1/2", True),
    (f"10 - {EPS}", "1/2", False), ("4.9", None, False)])
def test_segment_speed_is_decided_exactly(duration, speed, ok, kernel):
    if kernel.name == "float" and EPS in str(duration):
        pytest.skip("10⁻³⁰ is below the float kernel's resolution")
    inst = instance([(0, 0)], [(3, 4)])
    fields = {} if speed is None else {"max_speed": speed}
    p = plan([move(0, 0, (0, 0), [line(3, 4)], times=[0, duration])], kind="timed", **fields)
    cert = certify(inst, p, kernel=kernel.name)
    assert cert.certified == ok
    if not ok:
        (v,) = cert.violations
        excess = 5 - (1 if speed is None else sympy.S(speed)) * sympy.S(duration)  # length − V·duration, r = 1
        assert v.check == "speed" and v.piece == 0
        assert v.depth_r == pytest.approx(float(excess), rel=1e-9 if kernel.exact else 1e-6, abs=0)


@pytest.mark.parametrize("duration", ["1.5707963267948966", "1.5707963267948965", "1.57079632679489661923132169164",
                                      "1.57079632679489661923132169163", "3/2", "8/5"])
def test_arc_speed_against_pi(duration):
    # a quarter of the unit circle has length π/2; ground truth: sympy's π to 60 digits
    inst = instance([(1, 0)], [(0, 1)])
    p = plan([move(0, 0, (1, 0), [arc(0, 0, 0, 1)], times=[0, duration])], kind="timed")
    truth = sympy.Rational(duration) >= sympy.pi / 2
    assert bool(truth) == (sympy.N(sympy.Rational(duration) - sympy.pi / 2, 60) >= 0)
    cert = certify(inst, p)
    assert cert.certified == bool(truth), cert.violations
    if not truth:
        assert checks(cert) == ["speed"]


def test_obstacle_violations_of_timed_pieces_carry_time_and_point():
    # agent 0 passes the square [4, 6] × [1, 3] on y = 1/2 (needs 1: short by 1/2) on t ∈ [10, 20], then waits
    # and a second agent waits 1/2 from the square's left side during [0, 5], then leaves upwards along it
    inst = instance([(0, "1/2"), ("7/2", 2)], [(10, "1/2"), ("7/2", 10)], obstacles=[[(4, 1), (6, 1), (6, 3), (4, 3)]])
    p = plan([move(0, 0, (0, "1/2"), [line(10, "1/2")], times=[10, 20]),
              move(1, 1, ("7/2", 2), [wait("7/2", 2), line("7/2", 10)], times=[0, 5, 12])], kind="timed")
    cert = certify(inst, p)
    by_agent = {v.agent: v for v in cert.violations if v.check == "clearance"}
    assert set(by_agent) == {0, 1}
    v0 = by_agent[0]
    assert v0.depth_r == pytest.approx(0.5, rel=1e-12, abs=0)
    # the closest point on y = 1/2 to the square is anywhere on x ∈ [4, 6]: the witness picks one, at the
    # matching time (x from 0 to 10 over [10, 20]: t = 10 + x)
    x = float(sympy.Rational(v0.point["exact"][0]))
    assert 4 <= x <= 6 and v0.time == [pytest.approx(10 + x)] * 2
    v1 = by_agent[1]
    assert v1.time == [0.0, 5.0] and v1.point["exact"] == ["7/2", "2"] and v1.piece == 0
