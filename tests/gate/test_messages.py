"""Messages in the user's words (issue 19, item 6): each names the path in the file, the key, and what was expected,
and never shows the toolkit's internal representation (``mpq(11,2)``)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import sympy

from amapf_verify.cli import main
from amapf_verify.errors import MalformedInput
from amapf_verify.numbers import get_kernel

DOCS = Path(__file__).resolve().parents[2] / "docs" / "formats.md"
INSTANCE = {"radius": 1, "starts": [[0, 0], [4, 0]], "goals": [[0, 6], [4, 6]]}


def _plan(piece, start=(4, 0), radius=1):
    return {"radius": radius, "kind": "sequential", "moves": [
        {"agent": 0, "goal": 0, "path": {"start": [0, 0], "pieces": [{"line": [0, 6]}]}},
        {"agent": 1, "goal": 1, "path": {"start": list(start) if isinstance(start, tuple) else start,
                                         "pieces": [piece]}}]}


def _error(tmp_path, capsys, plan_text, instance=INSTANCE, swap=False) -> str:
    inst, plan = tmp_path / "inst.json", tmp_path / "plan.json"
    inst.write_text(json.dumps(instance))
    plan.write_text(plan_text if isinstance(plan_text, str) else json.dumps(plan_text))
    argv = ["check", str(plan), str(inst)] if swap else ["check", str(inst), str(plan)]
    assert main(argv) == 2
    lines = capsys.readouterr().err.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in lines[0]
    assert "mpq" not in lines[0] and "MPQ" not in lines[0], lines[0]
    return lines[0]


@pytest.mark.parametrize("piece,shown", [({"line": ["5.5"]}, '["5.5"]'), ({"line": [5.5]}, "[5.5]"),
                                         ({"line": [1.0]}, "[1]"), ({"line": [0.1, 2, 3]}, "[0.1, 2, 3]")])
def test_no_internal_representation_leaks(piece, shown, tmp_path, capsys):
    line = _error(tmp_path, capsys, _plan(piece))
    assert f"moves[1].path.pieces[0].line: expected a point [x, y], got {shown}" in line


def test_a_number_where_a_point_belongs_is_shown_as_written(tmp_path, capsys):
    line = _error(tmp_path, capsys, _plan({"line": [4, 6]}, start=1.0))
    assert line.endswith("moves[1].path.start: expected a point [x, y], got 1")


@pytest.mark.parametrize("literal,where", [("NaN", "moves[1].path.pieces[0].line[0]"),
                                           ("Infinity", "moves[1].path.pieces[0].line[0]"),
                                           ("-Infinity", "moves[1].path.pieces[0].line[0]")])
def test_nan_says_where(literal, where, tmp_path, capsys):
    text = json.dumps(_plan({"line": [12345, 6]})).replace("12345", literal)
    line = _error(tmp_path, capsys, text)
    assert f"plan.json: {where}: {literal} is not a number" in line


def test_nan_in_an_instance_says_where(tmp_path, capsys):
    inst = tmp_path / "i.json"
    inst.write_text('{"radius": 1, "starts": [[0, 0], [4, 0]], "goals": [[0, 6], [NaN, 6]]}')
    assert main(["validate", str(inst)]) == 2
    assert "i.json: goals[1][0]: NaN is not a number" in capsys.readouterr().err


@pytest.mark.parametrize("piece,key", [({"segment": [4, 6]}, "segment"), ({"line": [4, 6], "speed": 1}, "speed"),
                                       ({"arc": {"center": [4, 3], "to": [4, 6], "ccw": True, "radius": 3}},
                                        "radius"),
                                       ({"arc": {"centre": [4, 3], "to": [4, 6], "ccw": True}}, "centre")])
def test_an_unknown_key_on_a_piece_is_named(piece, key, tmp_path, capsys):
    line = _error(tmp_path, capsys, _plan(piece))
    assert f"unknown key {key!r}" in line and "moves[1].path.pieces[0]" in line


def test_a_missing_arc_key_is_named(tmp_path, capsys):
    line = _error(tmp_path, capsys, _plan({"arc": {"center": [4, 3], "to": [4, 6]}}))
    assert "missing key 'ccw'" in line and "moves[1].path.pieces[0].arc" in line


@pytest.mark.parametrize("command", ["check", "schedule", "animate"])
def test_swapped_instance_and_plan_are_said(command, tmp_path, capsys):
    inst, plan = tmp_path / "inst.json", tmp_path / "plan.json"
    inst.write_text(json.dumps(INSTANCE))
    plan.write_text(json.dumps(_plan({"line": [4, 6]})))
    argv = [command, str(plan), str(inst)] + ([] if command == "check" else ["-o", str(tmp_path / "out.html")])
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "INSTANCE and PLAN are swapped" in err[0]
    assert not (tmp_path / "out.html").exists()


def test_an_instance_read_as_a_plan_says_what_it_is(tmp_path, capsys):
    line = _error(tmp_path, capsys, json.dumps(INSTANCE))
    assert "this is an instance (it has 'starts'), not a plan" in line


def test_a_radius_that_is_the_double_nearest_a_third_suggests_snap(tmp_path, capsys):
    instance = dict(INSTANCE, radius="1/3")
    line = _error(tmp_path, capsys, _plan({"line": [4, 6]}, radius=1 / 3), instance=instance)
    assert "plan radius 0.3333333333333333 differs from the instance radius 1/3" in line
    assert "--snap" in line
    plan = tmp_path / "plan.json"
    assert main(["check", str(tmp_path / "inst.json"), str(plan), "--snap"]) == 0


def test_a_radius_that_is_just_different_does_not_suggest_snap(tmp_path, capsys):
    line = _error(tmp_path, capsys, _plan({"line": [4, 6]}, radius=0.33), instance=dict(INSTANCE, radius="1/3"))
    assert "plan radius 0.33 differs" in line and "--snap" not in line


# ----- the number grammar: docs/formats.md and the reader agree ----------------------------------------------
def _number_bullet() -> str:
    text = DOCS.read_text(encoding="utf-8")
    return " ".join(text[text.index("* a string holds a decimal"):text.index("* NaN and Infinity")].split())


def test_the_docs_state_the_order_of_products_and_quotients():
    bullet = _number_bullet()
    assert '`"6/2*3"` is (6/2)·3 = 9, not 6/(2·3)' in bullet
    assert '`"7*sqrt(3)/4"` is 7·√3/4' in bullet and '`"4/1/2"` is refused' in bullet


@pytest.mark.parametrize("kernel", ["exact", "symbolic"])
@pytest.mark.parametrize("text,truth", [("6/2*3", sympy.Integer(9)), ("7*sqrt(3)/4", 7 * sympy.sqrt(3) / 4),
                                        ("(6/2)*3", sympy.Integer(9)), ("6/(2*3)", sympy.Integer(1)),
                                        ("2*3/4*5", sympy.Rational(15, 2)),
                                        ("3/2 + sqrt(3)/4", sympy.Rational(3, 2) + sympy.sqrt(3) / 4)])
def test_the_reader_computes_what_the_docs_say(kernel, text, truth):
    K = get_kernel(kernel)
    assert sympy.simplify(sympy.sympify(K.to_str(K.num(text))) - truth) == 0  # ground truth: sympy


def test_the_float_kernel_reads_left_to_right_too():
    assert get_kernel("float").num("6/2*3") == 9.0


@pytest.mark.parametrize("kernel", ["exact", "symbolic", "float"])
def test_the_reader_refuses_what_the_docs_refuse(kernel):
    with pytest.raises(ValueError, match="ambiguous"):
        get_kernel(kernel).num("4/1/2")


def test_the_writers_quotient_then_product_reads_back():
    """The exact kernel writes terms like X/2089*Y; read left to right they are the number written."""
    K = get_kernel("exact")
    x = K.num("18576/2089") * (K.num("3") - K.sqrt(K.num("2064/25")) / K.num("2089")) / K.num("7")
    y = K.sqrt(K.num(2)) * x
    for v in (x, y, x * y):
        assert K.sign(K.num(K.to_str(v)) - v) == 0


def test_reading_errors_are_malformed_input():
    from amapf_verify.numbers.reading import read_exact_number

    with pytest.raises(MalformedInput, match="ambiguous"):
        read_exact_number("4/1/2", "here")
