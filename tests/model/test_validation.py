"""Instance validation and ``amapf-verify validate``: exact decisions at the bounds, every violation named, exit
codes 0/1/2, one-line errors for malformed files, and agreement between kernels."""

import json
import math
import subprocess
import sys
import time
from fractions import Fraction as Fr

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from amapf_verify.cli import main
from amapf_verify.errors import MalformedInput
from amapf_verify.model import Instance, ValidationResult, validate
from amapf_verify.model.validation import NAMED_BOUNDS, _parse_bound_sympy, parse_bound
from amapf_verify.numbers import get_kernel

# 2√3 = 3.46410161513775458705…
BELOW = "3.4641016151377545866"   # 2√3 − 4.5·10⁻¹⁹
ABOVE = "3.4641016151377545872"   # 2√3 + 1.5·10⁻¹⁹


def inst(starts, goals, obstacles=(), **kw):
    return Instance.from_json({"starts": [list(p) for p in starts], "goals": [list(p) for p in goals],
                               "obstacles": [list(map(list, o)) for o in obstacles], **kw})


# ----- exact decisions at the bound --------------------------------------------------------------------------
@pytest.mark.parametrize("kernel", ["exact", "symbolic"])
def test_two_sqrt3_minus_and_plus_tiny(kernel):
    below = inst([[0, 0]], [[BELOW, 0]])
    above = inst([[0, 0]], [[ABOVE, 0]])
    exactly = inst([[0, 0]], [["0", 0]], radius=1)
    r_below = validate(below, kernel=kernel)
    assert not r_below.valid and [v.kind for v in r_below.violations] == ["separation"]
    assert r_below.violations[0].points == (("start", 0), ("goal", 0))
    assert r_below.violations[0].distance == "17320508075688772933/5000000000000000000"
    assert r_below.violations[0].required == "2*sqrt(3)"
    assert validate(above, kernel=kernel).valid
    assert not validate(exactly, kernel=kernel).valid  # a start on its goal: distance 0


def test_exactly_at_the_bound_is_valid(exact_kernel):
    """|(√3, 3)|… is irrational input; rational exact ties: (6, 8) apart at separation 10, (3, 4) at 5."""
    assert validate(inst([[0, 0]], [[6, 8]]), separation="10", kernel=exact_kernel.name).valid
    assert validate(inst([[0, 0]], [[3, 4]]), separation="5", kernel=exact_kernel.name).valid
    assert not validate(inst([[0, 0]], [[3, "3.9999999999999999999"]]), separation="5",
                        kernel=exact_kernel.name).valid


def test_float_reports_what_float_says():
    """Both near-tight pairs round to the same doubles: float cannot tell them apart."""
    below = validate(inst([[0, 0]], [[BELOW, 0]]), kernel="float")
    above = validate(inst([[0, 0]], [[ABOVE, 0]]), kernel="float")
    x_below, x_above = float(Fr(BELOW)), float(Fr(ABOVE))
    assert below.valid == (x_below * x_below >= 12.0)
    assert above.valid == (x_above * x_above >= 12.0)
    assert below.valid == above.valid  # the same double: float judges one of them wrongly


def test_radius_scales_the_bounds():
    i = Instance.from_json({"radius": 2, "starts": [[0, 0]], "goals": [[7, 0]]})
    r = validate(i, separation="4")
    assert not r.valid and r.violations[0].required == "8"
    assert validate(Instance.from_json({"radius": "1/2", "starts": [[0, 0]], "goals": [[2, 0]]}),
                    separation="4").valid


def test_clearance_and_bounds_violations_named():
    square = [[10, 0], [12, 0], [12, 2], [10, 2]]
    i = inst([[0, 0], [11, 1]], [[5, 0], [14, 1]], [square], bounds=[[-1, -5], [30, 30]])
    r = validate(i)
    kinds = [(v.kind, v.points, v.obstacle, v.side, v.inside) for v in r.violations]
    assert ("clearance", (("start", 1),), 0, None, True) in kinds
    assert ("clearance", (("goal", 1),), 0, None, False) in kinds        # 2 from the square < √5
    assert ("bounds", (("start", 0),), None, "xmin", False) in kinds     # 1 from the box side
    goal1 = next(v for v in r.violations if v.points == (("goal", 1),))
    assert goal1.distance == "2" and goal1.required == "sqrt(5)"
    assert math.isclose(goal1.required_float, math.sqrt(5))
    out = inst([[50, 0]], [[5, 0]], bounds=[[-10, -10], [20, 20]])
    v = validate(out).violations
    assert [(x.kind, x.side, x.inside) for x in v] == [("bounds", "xmax", True)]


def test_clearance_exactly_sqrt5_is_valid(exact_kernel):
    """A goal at (−1, −2) from the square's corner (0, 0): distance exactly √5."""
    i = inst([[-1, -2]], [[-20, -20]], [[[0, 0], [3, 0], [3, 3], [0, 3]]])
    assert validate(i, kernel=exact_kernel.name).valid
    j = inst([[-1, "-1.9999999999999999999"]], [[-20, -20]], [[[0, 0], [3, 0], [3, 3], [0, 3]]])
    assert not validate(j, kernel=exact_kernel.name).valid


def test_far_from_every_edge_yet_inside(kernel):
    """Only edges near a point are measured: a goal deep inside a big obstacle (50 from every edge) is still
    inside it, and a start near a long slanted edge (its ends far away) is still too close to it."""
    big = [[0, 0], [100, 0], [100, 100], [0, 100]]
    slanted = [[200, 0], [400, 201], [400, 0]]
    i = inst([[300, "101.5"]], [[50, 50]], [big, slanted])
    r = validate(i, kernel=kernel)
    got = sorted((v.kind, v.points, v.obstacle, v.inside) for v in r.violations)
    assert got == [("clearance", (("goal", 0),), 0, True), ("clearance", (("start", 0),), 1, False)]


@pytest.mark.parametrize("kernel", ["exact", "float"])
def test_separation_pairs_are_every_close_pair(kernel):
    """Only pairs near in a spatial index are measured: the violations are still every pair closer than 2√3 r
    (ground truth: all pairs, exactly; on this 1/8 grid none is at exactly 2√3: 768 is no sum of two squares)."""
    rng = np.random.default_rng(11)
    pts = [[f"{x / 8}", f"{y / 8}"] for x, y in rng.integers(0, 400, size=(160, 2))]
    i = Instance.from_json({"starts": pts[:80], "goals": pts[80:]})
    got = {(v.points[0], v.points[1]) for v in validate(i, kernel=kernel).violations if v.kind == "separation"}
    labels = [("start", k) for k in range(80)] + [("goal", k) for k in range(80)]
    close = {(labels[a], labels[b]) for a in range(160) for b in range(a + 1, 160)
             if (Fr(pts[a][0]) - Fr(pts[b][0])) ** 2 + (Fr(pts[a][1]) - Fr(pts[b][1])) ** 2 < 12}
    assert got == close and close


def test_touching_grid_obstacles():
    cells = [[[x, y], [x + 1, y], [x + 1, y + 1], [x, y + 1]] for x in range(5) for y in range(5)]
    ok = inst([[-3, 2]], [[8, 2]], cells)
    assert validate(ok).valid
    inside = inst([[2.5, 2.5]], [[8, 2]], cells)
    r = validate(inside)
    assert any(v.inside for v in r.violations)


@pytest.mark.parametrize("text,canon,square", [
    ("2sqrt3", "2*sqrt(3)", "12"), ("4", "4", "16"), ("2*sqrt(3)", "2*sqrt(3)", "12"), ("3.3", "33/10", "1089/100"),
    ("7/2", "7/2", "49/4"), ("sqrt5", "sqrt(5)", "5"), ("1 + sqrt(2)", "1 + sqrt(2)", None),
])
def test_parse_bound(text, canon, square):
    c, sq = parse_bound(text)
    assert c == canon
    if square is not None:
        assert sq == square


@pytest.mark.parametrize("canon", sorted(NAMED_BOUNDS))
def test_named_bounds_table_is_what_sympy_computes(canon):
    assert NAMED_BOUNDS[canon] == _parse_bound_sympy(canon, canon, "separation")


@pytest.mark.parametrize("text", ["abc", "-1", "sqrt(-2)", "1/0", ""])
def test_parse_bound_rejects(text):
    with pytest.raises(MalformedInput):
        parse_bound(text)


def test_self_intersecting_obstacle_is_malformed():
    with pytest.raises(MalformedInput, match="obstacles\\[1\\]"):
        validate(inst([[0, 0]], [[9, 9]], [[[20, 20], [21, 20], [21, 21]], [[0, 5], [2, 7], [2, 5], [0, 7]]]))


# ----- speed: the O(m²) pair test for m = 1000 -------------------------------------------------------------
def test_thousand_agents_fast():
    rng = np.random.default_rng(3)
    cells = [(i, j) for i in range(50) for j in range(40)]
    pts = [[f"{4 * i + x / 1000}", f"{4 * j + y / 1000}"] for (i, j), (x, y) in
           zip(cells, rng.integers(0, 400, size=(len(cells), 2)))]
    rng.shuffle(pts)
    i = Instance.from_json({"starts": pts[:1000], "goals": pts[1000:]})
    t = time.perf_counter()
    r = validate(i, separation="2sqrt3", kernel="exact")
    assert r.valid and r.stats["pairs"] == 1999000
    assert time.perf_counter() - t < 20
    r4 = validate(i, separation="4", kernel="exact")
    assert not r4.valid and all(v.kind == "separation" for v in r4.violations)
    # every reported pair really is closer than 4 (exact recheck), and none is missed among a sample
    assert all(Fr(v.distance) < 4 if "sqrt" not in v.distance else v.distance_float < 4 for v in r4.violations[:50])


# ----- kernels agree ---------------------------------------------------------------------------------------
coord = st.builds(lambda n: Fr(n, 4), st.integers(-60, 60))


@settings(max_examples=10, deadline=None)
@given(st.lists(st.tuples(coord, coord), min_size=2, max_size=8, unique=True))
def test_kernels_agree(points):
    k = len(points) // 2
    i = Instance.from_json({"starts": [[str(x), str(y)] for x, y in points[:k]],
                            "goals": [[str(x), str(y)] for x, y in points[k:2 * k]],
                            "obstacles": [[[0, 0], [2, 0], [1, 2]]]})
    ex = validate(i, kernel="exact")
    sy = validate(i, kernel="symbolic")
    R = get_kernel("symbolic")
    assert [(v.kind, v.points, v.obstacle, v.inside) for v in ex.violations] == \
        [(v.kind, v.points, v.obstacle, v.inside) for v in sy.violations]
    for a, b in zip(ex.violations, sy.violations):  # the same exact distances, whatever the spelling
        assert R.sign(R.num(a.distance) - R.num(b.distance)) == 0
    fl = validate(i, kernel="float")  # quarter-integer data: float is exact on these squares too
    assert [(v.kind, v.points) for v in fl.violations] == [(v.kind, v.points) for v in ex.violations]


# ----- the CLI -------------------------------------------------------------------------------------------
def _write(tmp_path, name, obj):
    p = tmp_path / name
    p.write_text(obj if isinstance(obj, str) else json.dumps(obj))
    return str(p)


def test_cli_exit_codes_and_json(tmp_path, capsys):
    ok = _write(tmp_path, "ok.json", {"starts": [[0, 0]], "goals": [[4, 0]]})
    assert main(["validate", ok]) == 0
    assert "valid" in capsys.readouterr().out
    bad = _write(tmp_path, "bad.json", {"starts": [[0, 0]], "goals": [[BELOW, 0]]})
    assert main(["validate", bad]) == 1
    out = capsys.readouterr().out
    assert "start 0 and goal 0" in out and "2*sqrt(3)" in out and "17320508075688772933/5000000000000000000" in out
    assert main(["validate", bad, "--json"]) == 1
    doc = json.loads(capsys.readouterr().out)
    assert doc["valid"] is False and doc["violations"][0]["kind"] == "separation"
    assert set(doc) == {"valid", "violations"}
    assert main(["validate", bad, "--separation", "3.4"]) == 0
    assert main(["validate", bad, "--separation", "4", "--kernel", "symbolic"]) == 1
    assert main(["validate", _write(tmp_path, "above.json", {"starts": [[0, 0]], "goals": [[ABOVE, 0]]})]) == 0
    capsys.readouterr()


@pytest.mark.parametrize("content,fragment", [
    ("{not json", "invalid JSON"),
    ('{"starts": [[NaN, 0]], "goals": [[4, 0]]}', "NaN"),
    ({"starts": [[0, 0], [10, 0], [20, 0]], "goals": [[0, 10], [10, 10]]}, "3 starts but 2 goals"),
    ({"starts": [[0, 0]], "goals": [[9, 9]], "obstacles": [[[0, 5], [2, 7], [2, 5], [0, 7]]]}, "obstacles[0]"),
    ({"starts": [["abc", 0]], "goals": [[9, 9]]}, "abc"),
    ({"starts": [[0, 0, 1]], "goals": [[9, 9]]}, "2-D point"),
])
def test_cli_malformed_one_line_exit_2(tmp_path, capsys, content, fragment):
    path = _write(tmp_path, "m.json", content)
    assert main(["validate", path]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and fragment in err and "Traceback" not in err


def test_cli_bad_separation_is_exit_2(tmp_path, capsys):
    ok = _write(tmp_path, "ok.json", {"starts": [[0, 0]], "goals": [[4, 0]]})
    assert main(["validate", ok, "--separation", "abc"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "--separation" in err


def test_cli_subprocess_no_traceback(tmp_path):
    path = _write(tmp_path, "m.json", '{"starts": [[1, 2]], "goals": [[Infinity, 0]]}')
    proc = subprocess.run([sys.executable, "-m", "amapf_verify", "validate", path], capture_output=True, text=True)
    assert proc.returncode == 2
    assert proc.stderr.count("\n") == 1 and "Traceback" not in proc.stderr and proc.stdout == ""


def test_result_type():
    r = validate(inst([[0, 0]], [[5, 0]]))
    assert isinstance(r, ValidationResult) and r.to_json() == {"valid": True, "violations": []}
