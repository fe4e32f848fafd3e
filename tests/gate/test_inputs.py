"""One strict number grammar and one reader; scale invariance; values beyond the double range (issue 14, item 7)."""

from __future__ import annotations

import json
import subprocess
import sys
from fractions import Fraction

import pytest
from gmpy2 import mpq
from hypothesis import given
from hypothesis import strategies as st

from amapf_verify.cli import main
from amapf_verify.errors import MalformedInput
from amapf_verify.jsonio import loads_exact
from amapf_verify.model import Instance, Plan
from amapf_verify.numbers import NumberSyntaxError, get_kernel
from amapf_verify.numbers import parse as P


@pytest.mark.parametrize("text", ["4/1/2", "1_0", "١", "10 # comment", "1e100000000", "1e-100000000", "4/0",
                                  "sqrt(-1)", "nan", "inf", "x", "2**3", "1 2", "", "()", "sqrt 4", "1/2*3/4"])
def test_the_grammar_refuses(text, kernel):
    with pytest.raises(NumberSyntaxError):
        kernel.num(text)


def test_every_reader_refuses_chained_division_the_same_way():
    """The instance reader and the plan reader used to read "4/1/2" as 8 and 2: now both refuse it."""
    inst = {"starts": [[0, 0]], "goals": [["4/1/2", 0]]}
    with pytest.raises(MalformedInput, match="second '/'"):
        Instance.from_json(inst)
    plan = {"moves": [{"agent": 0, "goal": 0, "path": {"start": [0, 0], "pieces": [{"line": ["4/1/2", 0]}]}}]}
    with pytest.raises(MalformedInput, match="second '/'"):
        Plan.from_json(plan)
    assert Instance.from_json({"starts": [[0, 0]], "goals": [["(4/1)/2", "4/(1/2)"]]}).goals == [(2, 8)]


@pytest.mark.parametrize("text,limit", [("1e4001", "4000"), ("1" * 4001, "4000"), ("(" * 101 + "1" + ")" * 101, "100"),
                                        ("+".join(["1"] * 2001), "2000")])
def test_bounds_are_named(text, limit):
    with pytest.raises(NumberSyntaxError, match=limit):
        get_kernel("exact").num(text)


def test_values_just_inside_the_bounds_are_exact():
    E = get_kernel("exact")
    assert E.num("1e4000") == mpq(10) ** 4000 and E.num("1e-4000") == 1 / mpq(10) ** 4000
    assert E.num("(" * 100 + "3" + ")" * 100) == 3
    assert E.num("+".join(["1"] * 2000)) == 2000


@given(st.fractions(), st.fractions(), st.fractions(min_value=Fraction(0)))
def test_printed_numbers_read_back(a, b, c):
    """Whatever the exact kernel writes, the strict grammar reads back to the same value (one '/' per term)."""
    E = get_kernel("exact")
    x = (E.num(mpq(a.numerator, a.denominator)) * E.sqrt(E.num(mpq(c.numerator, c.denominator) + 2))
         / (E.num(mpq(b.numerator, b.denominator)) + E.sqrt(E.num(3))) / 7)
    assert E.cmp(E.num(E.to_str(x)), x) == 0


def test_json_is_bounded_and_strict():
    with pytest.raises(MalformedInput, match="duplicate key 'a'"):
        loads_exact('{"a": 1, "a": 2}')
    with pytest.raises(MalformedInput, match="64 levels"):
        loads_exact("[" * 10_000 + "]" * 10_000)
    with pytest.raises(MalformedInput, match="4000"):
        loads_exact("[" + "9" * 5000 + "]")
    assert loads_exact('["[[[[", 1.5]') == ["[[[[", mpq(3, 2)]  # brackets inside strings do not count


def _scaled(instance: dict, exponent: int) -> dict:
    def sc(v):
        return f"({v})*1e{exponent}"

    out = dict(instance)
    out["radius"] = sc(instance.get("radius", 1))
    for key in ("starts", "goals"):
        out[key] = [[sc(x) for x in p] for p in instance[key]]
    out["obstacles"] = [[[sc(x) for x in v] for v in poly] for poly in instance.get("obstacles", [])]
    if instance.get("bounds"):
        out["bounds"] = [[sc(x) for x in p] for p in instance["bounds"]]
    return out


@pytest.mark.parametrize("exponent", [-150, 150])
def test_the_planner_is_scale_invariant(exponent, tmp_path, capsys):
    from amapf_verify.model import embedded

    from amapf_verify.certify import certify
    from amapf_verify.model import load_instance, load_plan

    base = embedded.load("fig3_step6b").to_json()
    path = tmp_path / "scaled.json"
    path.write_text(json.dumps(_scaled(base, exponent)))
    out = tmp_path / "plan.json"
    assert main(["plan", str(path), "-o", str(out)]) == 0
    inst, plan = load_instance(str(path)), load_plan(str(out))
    assert certify(inst, plan, kernel="exact").certified
    unscaled = Plan.from_json(json.loads(out.read_text()))
    E = get_kernel("exact")
    factor = mpq(10) ** exponent
    start = unscaled.moves[0].path.start
    assert E.cmp(start[0] / factor, E.num(base["starts"][unscaled.moves[0].agent][0])) == 0


def test_a_spread_beyond_the_planners_range_is_exit_2(tmp_path, capsys):
    path = tmp_path / "far.json"
    path.write_text('{"starts": [[0, 0], [4, 0]], "goals": [[0, 6], [1e400, 6]]}')
    assert main(["validate", str(path)]) == 0  # the exact kernel decides it
    capsys.readouterr()
    assert main(["plan", str(path), "-o", str(tmp_path / "p.json")]) == 2
    err = capsys.readouterr().err
    assert "representable range" in err and "2^40" in err and len(err.strip().splitlines()) == 1
    assert main(["validate", str(path), "--kernel", "float"]) == 2
    assert "beyond the double range" in capsys.readouterr().err


def test_a_closed_pipe_ends_quietly(tmp_path, monkeypatch, capsys):
    """Output to a reader that went away (``| head``) ends with 141 and nothing on stderr, not a traceback."""
    def run(args):
        raise BrokenPipeError(32, "Broken pipe")

    monkeypatch.setattr("amapf_verify.commands.validate.run", run)
    monkeypatch.setattr("os.dup2", lambda *a: None)  # the handler points stdout at /dev/null; not under pytest
    path = tmp_path / "i.json"
    path.write_text('{"starts": [[0, 0]], "goals": [[0, 9]]}')
    assert main(["validate", str(path)]) == 141
    assert capsys.readouterr().err == ""


def test_a_closed_pipe_in_a_real_shell(tmp_path):
    path = tmp_path / "i.json"
    pts = [[i, 0] for i in range(400)]  # ~650 kB of violations: more than a pipe holds
    path.write_text(json.dumps({"starts": pts, "goals": [[x, 20] for x, _ in pts]}))
    proc = subprocess.run(f"{sys.executable} -m amapf_verify validate {path} --json | head -c 1",
                          shell=True, capture_output=True, text=True, timeout=120)
    assert "Traceback" not in proc.stderr and "BrokenPipe" not in proc.stderr
