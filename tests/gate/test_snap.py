"""``check --snap[=TOL]`` tells the truth and snaps what users write (issue 19, item 5).

The plans here are printed with 6 significant digits, as a C++ stream does by default.  Ground truth for how far
each end is off comes from Python's ``fractions`` and sympy, not from the code under test.
"""

from __future__ import annotations

import json
from fractions import Fraction

import pytest
import sympy

from amapf_verify.cli import main
from amapf_verify.errors import MalformedInput
from amapf_verify.model.snap import DEFAULT_TOLERANCE, parse_tolerance

R = Fraction(1, 3)
STARTS = [(Fraction(1, 3), Fraction(2, 3)), (Fraction(13, 3), Fraction(0))]
GOALS = [(Fraction(1, 3), Fraction(20, 3)), (Fraction(13, 3), Fraction(6))]
#: agent 1 turns a quarter circle round (13/3, 3) — radius 3 — then goes straight to its goal
ARC_CENTER, ARC_TO = (Fraction(13, 3), Fraction(3)), (Fraction(22, 3), Fraction(3))


def _text(q: Fraction) -> str:
    return f"{q.numerator}/{q.denominator}" if q.denominator != 1 else str(q.numerator)


def _instance() -> dict:
    return {"radius": _text(R), "starts": [[_text(x), _text(y)] for x, y in STARTS],
            "goals": [[_text(x), _text(y)] for x, y in GOALS]}


def _plan(digits: "int | None", radius=None) -> dict:
    """The plan exactly (digits None) or with every number printed with ``digits`` significant digits."""
    def num(q):
        return _text(q) if digits is None else float(f"{float(q):.{digits}g}")

    def pt(p):
        return [num(p[0]), num(p[1])]

    return {"radius": num(R) if radius is None else radius, "kind": "sequential", "moves": [
        {"agent": 0, "goal": 0, "path": {"start": pt(STARTS[0]), "pieces": [{"line": pt(GOALS[0])}]}},
        {"agent": 1, "goal": 1, "path": {"start": pt(STARTS[1]), "pieces": [
            {"arc": {"center": pt(ARC_CENTER), "to": pt(ARC_TO), "ccw": True}},
            {"line": [num(Fraction(22, 3)), num(Fraction(6))]}, {"line": pt(GOALS[1])}]}}]}


def _offsets(plan: dict) -> dict:
    """Ground truth: how far each written end is from its exact point, in units of r (sympy, from the text)."""
    out = {}
    for m, mv in enumerate(plan["moves"]):
        for what, p, t in (("start", mv["path"]["start"], STARTS[mv["agent"]]),
                           ("end", mv["path"]["pieces"][-1]["line"], GOALS[mv["goal"]])):
            d = sympy.sqrt(sum((sympy.Rational(str(a)) - sympy.Rational(b.numerator, b.denominator)) ** 2
                               for a, b in zip(p, t)))
            out[(m, what)] = float(d / sympy.Rational(1, 3))
    return out


@pytest.fixture
def files(tmp_path):
    def write(plan, name="plan.json"):
        (tmp_path / "inst.json").write_text(json.dumps(_instance()))
        (tmp_path / name).write_text(json.dumps(plan))
        return str(tmp_path / "inst.json"), str(tmp_path / name)

    return write


def _run(argv, capsys) -> tuple:
    code = main(argv + ["--json"])
    return code, json.loads(capsys.readouterr().out)


def test_the_exact_plan_certifies(files, capsys):
    inst, plan = files(_plan(None))
    assert main(["check", inst, plan]) == 0


def test_six_digits_without_snap_say_how_far_and_hint(files, capsys):
    written = _plan(6, radius=_text(R))
    inst, plan = files(written)
    code, cert = _run(["check", inst, plan], capsys)
    assert code == 1
    truth = _offsets(written)
    ends = [v for v in cert["violations"] if v["check"] in ("continuity", "wrong_goal")]
    assert ends and all("distance_float" in v and "away from" in v["message"] for v in ends)
    for v in ends:  # each violation carries its distance (ground truth: sympy)
        key = (v["move"], "start" if v["check"] == "continuity" else "end")
        assert v["distance_float"] / float(R) == pytest.approx(truth[key], rel=1e-9)
    assert "--snap" in cert["snap"] and f"{max(truth.values()):.3g} r" in cert["snap"]


def test_six_digits_with_snap_certify_and_say_the_largest_move(files, capsys):
    written = _plan(6)
    inst, plan = files(written)
    code, cert = _run(["check", inst, plan, "--snap"], capsys)
    assert code == 0, cert["violations"]
    largest = max(_offsets(written).values())  # the ends; the arc end and the radius move less (checked below)
    note = cert["snap"]
    assert note.startswith(f"--snap (tolerance {float(DEFAULT_TOLERANCE):.3g} r) moved ")
    assert f"at most {largest:.3g} r" in note and "exact" not in note.split(";")[0].replace("exactly", "")
    radius_move = abs(Fraction("0.333333") - R) / R
    assert radius_move < Fraction(largest)


def test_a_tolerance_below_the_rounding_moves_nothing_and_claims_no_exactness(files, capsys):
    written = _plan(6, radius=_text(R))
    inst, plan = files(written)
    code, cert = _run(["check", inst, plan, "--snap=1e-7"], capsys)
    assert code == 1
    assert "moved nothing" in cert["snap"] and "exactly" not in cert["snap"]
    assert "4 path end(s) lie beyond the tolerance" in cert["snap"]
    assert f"the farthest {max(_offsets(written).values()):.3g} r" in cert["snap"]


def test_exact_ends_are_said_exact_only_when_checked(files, capsys):
    inst, plan = files(_plan(None))
    code, cert = _run(["check", inst, plan, "--snap=0"], capsys)
    assert code == 0 and "every path end is exactly its start or goal" in cert["snap"]


def test_ends_beyond_the_default_get_the_tolerance_that_reaches_them(files, capsys):
    written = _plan(None)
    off = Fraction(2, 1000) * R  # 2·10⁻³ r: beyond the default
    written["moves"][0]["path"]["start"][0] = _text(STARTS[0][0] + off)
    inst, plan = files(written)
    code, cert = _run(["check", inst, plan], capsys)
    assert code == 1 and "by up to 0.002 r" in cert["snap"] and "--snap=3e-3" in cert["snap"]
    code, cert = _run(["check", inst, plan, "--snap"], capsys)
    assert code == 1 and "1 path end(s) lie beyond the tolerance" in cert["snap"]
    code, cert = _run(["check", inst, plan, "--snap=3e-3"], capsys)
    assert code == 0 and "at most 0.002 r (move 0 start)" in cert["snap"]


def test_an_arc_end_beyond_the_tolerance_stays_off_its_circle(files, capsys):
    written = _plan(None)
    written["moves"][1]["path"]["pieces"][0]["arc"]["to"][0] = _text(ARC_TO[0] + Fraction(1, 100))  # 0.03 r off
    written["moves"][1]["path"]["pieces"][1]["line"][0] = _text(ARC_TO[0] + Fraction(1, 100))
    inst, plan = files(written)
    code, cert = _run(["check", inst, plan, "--snap"], capsys)
    assert code == 1 and any(v["check"] == "arc_off_circle" for v in cert["violations"])
    code, cert = _run(["check", inst, plan, "--snap=0.05"], capsys)
    assert not any(v["check"] == "arc_off_circle" for v in cert["violations"])
    assert "at most 0.03 r (move 1 piece 0 arc end)" in cert["snap"]


def test_snap_before_the_arguments_is_said(files, capsys):
    inst, plan = files(_plan(6))
    assert main(["check", "--snap", inst, plan]) == 2
    err = capsys.readouterr().err
    assert "--snap took" in err and "--snap=TOL" in err


def test_snap_in_a_batch(files, tmp_path, capsys):
    inst, plan = files(_plan(6))
    listing = tmp_path / "pairs.txt"
    listing.write_text(f"{inst} {plan}\n")
    assert main(["check", "--batch", str(listing)]) == 2  # the 6-digit radius: malformed until snapped
    assert main(["check", "--batch", str(listing), "--snap"]) == 0


@pytest.mark.parametrize("text,value", [(None, Fraction(1, 1000)), ("1e-6", Fraction(1, 10 ** 6)),
                                        ("1/1000", Fraction(1, 1000)), ("0", Fraction(0))])
def test_the_tolerance_is_read_exactly(text, value):
    assert Fraction(int(parse_tolerance(text).numerator), int(parse_tolerance(text).denominator)) == value


@pytest.mark.parametrize("text", ["-1e-3", "1", "2", "nan", "sqrt(2)/1000", "1e-3 r"])
def test_a_bad_tolerance_is_refused(text):
    with pytest.raises(MalformedInput):
        parse_tolerance(text)
