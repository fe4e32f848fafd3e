"""Messages in the user's words (issue 19, item 6): each names the path in the file, the key, and what was expected,
and never shows the toolkit's internal representation (``mpq(11,2)``)."""

from __future__ import annotations

import json
import re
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
def _documented_examples() -> tuple:
    """(read as, refused) examples stated in docs/formats.md's number bullet: `"7*sqrt(3)/4"` is 7·√3/4, and the
    texts it calls refused."""
    text = DOCS.read_text(encoding="utf-8")
    bullet = text[text.index("* a string holds a decimal"):text.index("* NaN and Infinity")]
    refused = re.findall(r'`"([^"`]+)"`(?= and `"| are refused)', bullet)
    written = re.findall(r'`"([^"`]+)"` is ([^,;]+?)(?:,| while)', bullet)
    return written, refused


def test_the_docs_state_the_division_rule():
    written, refused = _documented_examples()
    assert "6/2*3" in refused and "4/1/2" in refused
    assert ("7*sqrt(3)/4", "7·√3/4") in written


@pytest.mark.parametrize("kernel", ["exact", "symbolic", "float"])
def test_the_reader_refuses_what_the_docs_refuse(kernel):
    K = get_kernel(kernel)
    _written, refused = _documented_examples()
    for text in refused:
        with pytest.raises(ValueError, match="ambiguous"):
            K.num(text)


@pytest.mark.parametrize("kernel", ["exact", "symbolic"])
@pytest.mark.parametrize("text,truth", [("7*sqrt(3)/4", 7 * sympy.sqrt(3) / 4), ("(6/2)*3", sympy.Integer(9)),
                                        ("6/(2*3)", sympy.Integer(1)), ("2*3/4", sympy.Rational(3, 2)),
                                        ("3/2 + sqrt(3)/4", sympy.Rational(3, 2) + sympy.sqrt(3) / 4)])
def test_the_reader_computes_what_the_docs_say(kernel, text, truth):
    K = get_kernel(kernel)
    assert sympy.simplify(sympy.sympify(K.to_str(K.num(text))) - truth) == 0  # ground truth: sympy


def test_a_product_after_division_in_a_file_is_exit_2_naming_it(tmp_path, capsys):
    line = _error(tmp_path, capsys, _plan({"line": ["6/2*3", 6]}))
    assert "moves[1].path.pieces[0].line[0]" in line and "ambiguous" in line and "(a/b)*c" in line


def test_reading_errors_are_malformed_input():
    with pytest.raises(MalformedInput):
        from amapf_verify.numbers.parse import read_exact_number

        read_exact_number("6/2*3", "here")
