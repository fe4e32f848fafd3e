"""Concurrent schedules (issue 13): certified, exact times, never worse than sequential, close to the exact
earliest start where sympy knows it, refused for uncertified plans."""

from __future__ import annotations

import json
from fractions import Fraction

import numpy as np
import pytest
import sympy
from hypothesis import event, given, settings
from hypothesis import strategies as st

from amapf_verify.certify import certify
from amapf_verify.cli import main
from amapf_verify.model import load_plan
from amapf_verify.numbers import exact
from amapf_verify.schedule import MARGIN, STEP, ScheduleRefused, _earliest, schedule
from tests.certify.helpers import arc, instance, line, move, plan


def crossing():
    """Agent 0 runs (0, 0) → (10, 0); agent 1 crosses its path, (5, −5) → (5, 5).  Sequentially safe."""
    inst = instance([(0, 0), (5, -5)], [(10, 0), (5, 5)])
    p = plan([move(0, 0, (0, 0), [line(10, 0)]), move(1, 1, (5, -5), [line(5, 5)])])
    return inst, p


def test_crossing_waits_just_long_enough():
    # agent 1 starting at s: relative position (x, s − x), x = t − 5, so min |·|² = s²/2 — safe iff s ≥ 2√2
    # (sympy's closed form); the schedule must be certified, at least that late, and no later than the sampling's
    # enlarged conflict reaches: sample pairs closer than 2 + h + μ forbid δ within h of a − b, and here
    # (a − 5)² + (b − 5)² < (2 + h + μ)² gives a − b < (2 + h + μ)·√2 — plus h, plus the start grid
    inst, p = crossing()
    s, x = sympy.symbols("s x", real=True)
    earliest = min(v for v in sympy.solve(sympy.Eq((x ** 2 + (s - x) ** 2).subs(x, s / 2), 4), s) if v > 0)
    assert earliest == 2 * sympy.sqrt(2)
    res = schedule(inst, p)
    assert res.certificate.certified
    s1 = res.starts[1]
    assert exact.MPQ is type(s1) and res.starts[0] == 0
    assert sympy.Rational(int(s1.numerator), int(s1.denominator)) >= earliest
    assert float(s1) <= (2 + STEP + MARGIN) * 2 ** 0.5 + STEP + 2e-6
    # the planted schedule bug: agent 1 starting at 2√2 − 10⁻⁶ (inside the exact conflict) is caught exactly
    row = res.plan.to_json("exact")
    bad = sympy.Rational(2828426, 10 ** 6)  # just below 2√2 = 2.8284271…
    assert bad < earliest
    d = sympy.Rational(10, 1)
    row["moves"][1]["times"] = [f"{bad}", f"{bad + d}"]
    assert not certify(inst, load_plan(row)).certified


def test_durations_are_rational_and_never_faster_than_unit_speed():
    # a quarter arc of radius 3 (length 3π/2) then a segment of length √2: durations ≥ lengths by < 10⁻⁹
    inst = instance([(3, 0)], [(1, 4)])
    p = plan([move(0, 0, (3, 0), [arc(0, 0, 0, 3), line(1, 4)])])
    res = schedule(inst, p)
    assert res.certificate.certified
    lengths = [3 * sympy.pi / 2, sympy.sqrt(2)]
    for d, length in zip(res.durations[0], lengths):
        q = sympy.Rational(int(d.numerator), int(d.denominator))
        assert q >= length and q - length < sympy.Rational(1, 10 ** 9)
    assert res.plan.kind == "timed" and res.plan.moves[0].times[0] == 0


def test_refused_when_the_plan_is_not_certified():
    inst = instance([(0, 0), (5, 0)], [(10, 0), (5, 10)])
    bad = plan([move(0, 0, (0, 0), [line(10, 0)])])  # passes through the standing agent 1
    with pytest.raises(ScheduleRefused) as info:
        schedule(inst, bad)
    assert "agent_gap" in str(info.value) and not info.value.certificate.certified


def test_cli_refuses_an_uncertified_plan_and_writes_nothing(tmp_path, capsys):
    i, p, out = tmp_path / "i.json", tmp_path / "p.json", tmp_path / "t.json"
    i.write_text(json.dumps({"radius": 1, "starts": [[0, 0], [5, 0]], "goals": [[10, 0], [5, 10]]}))
    p.write_text(json.dumps({"radius": 1, "kind": "sequential", "moves": [
        {"agent": 0, "goal": 0, "path": {"start": [0, 0], "pieces": [{"line": [10, 0]}]}}]}))
    assert main(["schedule", str(i), str(p), "-o", str(out)]) == 1
    assert not out.exists()
    assert "not certified" in capsys.readouterr().err


def test_cli_schedules_and_is_deterministic(tmp_path, capsys):
    i, p = tmp_path / "i.json", tmp_path / "p.json"
    i.write_text(json.dumps({"radius": 1, "starts": [[0, 0], [5, -5]], "goals": [[10, 0], [5, 5]]}))
    p.write_text(json.dumps({"radius": 1, "kind": "sequential", "moves": [
        {"agent": 0, "goal": 0, "path": {"start": [0, 0], "pieces": [{"line": [10, 0]}]}},
        {"agent": 1, "goal": 1, "path": {"start": [5, -5], "pieces": [{"line": [5, 5]}]}}]}))
    outs = []
    for k in range(2):
        out = tmp_path / f"t{k}.json"
        assert main(["schedule", str(i), str(p), "-o", str(out), "--json"]) == 0
        row = json.loads(capsys.readouterr().out)
        assert row["scheduled"] and row["certified"] and row["lower_bound"] == 10.0
        assert row["sequential_time"] == 20.0 and 10.0 <= row["makespan"] < 20.0
        outs.append(out.read_bytes())
    assert outs[0] == outs[1]
    assert main(["check", str(i), str(tmp_path / "t0.json")]) == 0
    assert main(["schedule", str(i), str(tmp_path / "t0.json"), "-o", str(tmp_path / "x.json")]) == 2  # timed


def test_a_schedule_moved_earlier_is_caught():
    # the scheduler's output with the later robot started at time 0 alongside the first: rejected exactly
    inst, p = crossing()
    row = schedule(inst, p).plan.to_json("exact")
    row["moves"][1]["times"] = [0, 10]
    cert = certify(inst, load_plan(row))
    assert not cert.certified and {v.check for v in cert.violations} == {"agent_gap"}


@pytest.mark.integration
@pytest.mark.parametrize("name", ["warehouse", "fig3_step6b"])
def test_embedded_plans_schedule_and_certify(name):
    import planner
    from amapf_verify.model import embedded

    from amapf_verify.model import plan_output_json

    inst = embedded.load(name)
    res = planner.plan(inst, kernel="exact")
    seq = load_plan(plan_output_json(res.plan, inst))
    out = schedule(inst, seq)
    row = out.summary()
    assert out.certificate.certified and row["repairs"] == 0
    assert row["lower_bound"] <= row["makespan"] <= row["sequential_time"] + 1e-6
    assert all(type(t) is exact.MPQ for mv in out.plan.moves for t in mv.times)


def test_animate_marks_violations_and_writes_html(tmp_path, capsys):
    i, p, out = tmp_path / "i.json", tmp_path / "p.json", tmp_path / "a.html"
    i.write_text(json.dumps({"radius": 1, "starts": [[0, 0], [5, 0]], "goals": [[10, 0], [5, 10]]}))
    p.write_text(json.dumps({"radius": 1, "kind": "sequential", "moves": [
        {"agent": 0, "goal": 0, "path": {"start": [0, 0], "pieces": [{"line": [10, 0]}]}},
        {"agent": 1, "goal": 1, "path": {"start": [5, 0], "pieces": [{"line": [5, 10]}]}}]}))
    assert main(["animate", str(i), str(p), "-o", str(out), "--frames", "3"]) == 1  # not certified: exit 1
    assert out.read_text().startswith("<!DOCTYPE html>") and "NOT certified" in capsys.readouterr().err
    gif = tmp_path / "a.gif"
    assert main(["animate", str(i), str(p), "-o", str(gif), "--frames", "2"]) == 1
    assert gif.read_bytes()[:6] in (b"GIF89a", b"GIF87a")


@settings(max_examples=100, deadline=None)
@given(st.lists(st.tuples(st.integers(-20, 40), st.integers(0, 12), st.booleans()), max_size=8),
       st.integers(0, 20))
def test_earliest_free_start_against_brute_force(spans, floor):
    # closed intervals [lo, lo + w] (lo = −∞ when flagged) on a grid of quarters: the answer is the least grid
    # point or interval end ≥ floor that is in no interval's interior-or-lower-end
    lo = np.array([-np.inf if unbounded else a / 4 for a, _w, unbounded in spans], dtype=float)
    hi = np.array([a / 4 + w / 4 for a, w, _u in spans], dtype=float)
    got = _earliest(lo, hi, floor / 4)

    def free(x):  # x itself may be a closed end: only lo ≤ x < hi covers it for the sweep's purpose
        return not any(a <= x < b for a, b in zip(lo, hi))

    candidates = sorted({floor / 4} | {b for b in hi if b >= floor / 4})
    truth = next(x for x in candidates if free(x) or x == max(candidates))
    assert got == truth


@pytest.mark.integration
def test_plan_with_schedule_writes_both_and_reports_the_row(tmp_path, capsys):
    seq, timed = tmp_path / "p.json", tmp_path / "t.json"
    assert main(["plan", "embedded:fig1_step6a", "-o", str(seq), "--schedule", str(timed), "--json"]) == 0
    row = json.loads(capsys.readouterr().out)
    assert row["solved"] and row["schedule"]["scheduled"] and row["schedule"]["certified"]
    assert row["schedule"]["makespan"] < row["schedule"]["sequential_time"]
    assert load_plan(str(timed)).kind == "timed" and load_plan(str(seq)).kind == "sequential"


@settings(max_examples=25, deadline=None)
@given(st.data())
def test_random_certified_plans_schedule_certified(data):
    # robots on a coarse grid, each going straight (or by a half turn round its midpoint) to a goal cell; only
    # plans `check` certifies are kept.  The schedule must then be certified, start at 0 somewhere, and sit
    # between the longest path and the sequential time.
    n = data.draw(st.integers(2, 5))
    cells = data.draw(st.lists(st.tuples(st.integers(0, 5), st.integers(0, 5)), min_size=2 * n, max_size=2 * n,
                               unique=True))
    starts, goals = [(4 * x, 4 * y) for x, y in cells[:n]], [(4 * x, 4 * y) for x, y in cells[n:]]
    order = data.draw(st.permutations(range(n)))
    moves = []
    for a in order:
        (sx, sy), (gx, gy) = starts[a], goals[a]
        if data.draw(st.booleans()):
            moves.append(move(a, a, (sx, sy), [line(gx, gy)]))
        else:  # half a turn round the midpoint (exact: the midpoint of integer points is rational)
            moves.append(move(a, a, (sx, sy), [arc(Fraction(sx + gx, 2), Fraction(sy + gy, 2), gx, gy,
                                                   ccw=data.draw(st.booleans()))]))
    inst = instance(starts, goals)
    p = plan(moves)
    certified = certify(inst, p).certified
    event(f"sequential plan certified: {certified}")
    if not certified:
        return
    res = schedule(inst, p, check_input=False)
    row = res.summary()
    assert res.certificate.certified, res.certificate.violations[:2]
    assert min(res.starts) == 0
    assert row["lower_bound"] <= row["makespan"] <= row["sequential_time"] + n * 1e-9 + 1e-6


def test_degenerate_plans():
    # no moves at all, and a move of no pieces beside a straight one of length exactly 5 (duration exactly 5)
    empty = schedule(instance([(0, 0), (10, 0)], [(0, 0), (10, 0)]), plan([]))
    assert empty.certificate.certified and empty.plan.moves == [] and empty.makespan == 0
    inst = instance([(0, 0), (10, 0)], [(0, 0), (10, 5)])
    res = schedule(inst, plan([move(0, 0, (0, 0), []), move(1, 1, (10, 0), [line(10, 5)])]))
    assert res.certificate.certified and res.makespan == 5
    assert [len(mv.times) for mv in res.plan.moves] == [1, 2]
