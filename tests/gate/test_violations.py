"""Violations you can see the size of, merged per contact; float plans from other planners (``check --snap``)."""

from __future__ import annotations

import json

import pytest

from amapf_verify.certify import certify
from amapf_verify.cli import main
from amapf_verify.model import Instance, Plan, snap_to_exact


def _write(tmp_path, name, obj):
    p = tmp_path / name
    p.write_text(json.dumps(obj))
    return str(p)


def test_a_rounding_sized_violation_says_how_short(tmp_path, capsys):
    """The distance prints as 1 (a double cannot tell 1 − 10⁻³⁰ from 1): the shortfall says what is wrong."""
    inst = {"starts": [[0, 0]], "goals": [[0, 6]], "obstacles": [[["1 - 1e-30", 2], [5, 2], [5, 4], ["1 - 1e-30", 4]]]}
    plan = {"moves": [{"agent": 0, "goal": 0, "path": {"start": [0, 0], "pieces": [{"line": [0, 6]}]}}]}
    assert main(["check", _write(tmp_path, "i.json", inst), _write(tmp_path, "p.json", plan)]) == 1
    out = capsys.readouterr().out
    assert "within 1 of obstacle 0" in out and "short by 1e-30" in out


def test_one_contact_is_one_violation(tmp_path, kernel):
    """A closest approach at the joint of two pieces is reported once (the second piece listed beside it)."""
    if kernel.name == "float":
        pytest.skip("the float kernel's distances at the joint need not be equal")
    inst = Instance.from_json({"starts": [[0, 0], [4, 3]], "goals": [[0, 6], [8, 3]]})
    plan = Plan.from_json({"moves": [
        {"agent": 0, "goal": 0, "path": {"start": [0, 0], "pieces": [{"line": ["5/2", 3]}, {"line": [0, 6]}]}},
        {"agent": 1, "goal": 1, "path": {"start": [4, 3], "pieces": [{"line": [8, 3]}]}}]})
    cert = certify(inst, plan, kernel=kernel.name)
    gaps = [v for v in cert.violations if v.check == "agent_gap"]
    assert len(gaps) == 1 and gaps[0].also_pieces == [1] and gaps[0].piece == 0
    assert "short by 0.5" in gaps[0].message


def _float_plan(tmp_path, name="corridor"):
    import planner

    from amapf_verify.model import embedded
    inst = embedded.load(name)
    res = planner.plan(inst, algorithm="relaxed", kernel="float")
    return inst, res.plan, _write(tmp_path, "i.json", inst.to_json()), _write(tmp_path, "p.json",
                                                                             res.plan.to_json("float"))


def test_check_says_snap_exists_and_snap_certifies_the_snapped_plan(tmp_path, capsys):
    inst, plan, ipath, ppath = _float_plan(tmp_path)
    raw = certify(inst, plan, kernel="exact")
    assert any(v.check == "arc_off_circle" for v in raw.violations)  # the float planner's arcs end off-circle
    assert main(["check", ipath, ppath]) == 1
    out = capsys.readouterr().out
    assert "rerun with --snap" in out and "by up to" in out
    expected = certify(inst, snap_to_exact(plan, inst), kernel="exact")
    code = main(["check", ipath, ppath, "--snap", "--json"])
    result = json.loads(capsys.readouterr().out)
    assert code == (0 if expected.certified else 1)
    assert not any(v["check"] == "arc_off_circle" for v in result["violations"])
    moved = float(result["snap"].split("at most ")[1].split()[0])
    assert result["snap"].startswith("--snap (tolerance 0.001 r) moved") and 0 < moved < 1e-12


@pytest.mark.parametrize("moves,standing,point,t", [
    ([{"line": [0, 6]}], [["3/2", 3], [9, 3]], ["0", "3"], 0.5),  # interior of a segment
    ([{"line": ["5/2", 3]}, {"line": [0, 6]}], [[4, 3], [8, 3]], ["5/2", "3"], 1.0),  # a joint
    ([{"arc": {"center": [0, 3], "to": [0, 6], "ccw": True}}], [["9/2", 3], [9, 3]], ["3", "3"], 0.5),  # an arc
])
def test_a_violation_says_where(moves, standing, point, t, exact_kernel):
    """The closest approach on the offending piece, exactly (ground truth: the geometry of each case)."""
    inst = Instance.from_json({"starts": [[0, 0], standing[0]], "goals": [[0, 6], standing[1]]})
    plan = Plan.from_json({"moves": [
        {"agent": 0, "goal": 0, "path": {"start": [0, 0], "pieces": moves}},
        {"agent": 1, "goal": 1, "path": {"start": standing[0], "pieces": [{"line": standing[1]}]}}]})
    cert = certify(inst, plan, kernel=exact_kernel.name)
    v = [v for v in cert.violations if v.check == "agent_gap"][0]
    assert [exact_kernel.cmp(exact_kernel.num(a), exact_kernel.num(b)) for a, b in zip(v.point["exact"], point)] == [0, 0]
    assert v.parameter == pytest.approx(t) and v.move == 0


def test_a_clearance_violation_says_where(tmp_path):
    inst = Instance.from_json({"starts": [[0, 0]], "goals": [[0, 6]],
                               "obstacles": [[["1 - 1e-30", 2], [5, 2], [5, 4], ["1 - 1e-30", 4]]]})
    plan = Plan.from_json({"moves": [{"agent": 0, "goal": 0, "path": {"start": [0, 0], "pieces": [{"line": [0, 6]}]}}]})
    v = certify(inst, plan).violations[0]
    assert v.check == "clearance" and v.point["exact"][0] == "0" and v.point["exact"][1] in ("2", "4")


def test_check_figure_draws_the_violations(tmp_path, capsys):
    inst = {"starts": [[0, 0], [4, 3]], "goals": [[0, 6], [8, 3]]}
    plan = {"moves": [
        {"agent": 0, "goal": 0, "path": {"start": [0, 0], "pieces": [{"line": ["5/2", 3]}, {"line": [0, 6]}]}},
        {"agent": 1, "goal": 1, "path": {"start": [4, 3], "pieces": [{"line": [8, 3]}]}}]}
    png = tmp_path / "v.png"
    assert main(["check", _write(tmp_path, "i.json", inst), _write(tmp_path, "p.json", plan), "--figure", str(png)]) == 1
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    out = capsys.readouterr().out
    assert "move 0, piece 0 at t = 1 (also piece 1), at (2.5, 3)" in out


def test_report_draws_a_certificates_violations(tmp_path, capsys):
    folder = tmp_path / "run"
    folder.mkdir()
    inst = {"starts": [[0, 0], [4, 3]], "goals": [[0, 6], [8, 3]]}
    plan = {"moves": [
        {"agent": 0, "goal": 0, "path": {"start": [0, 0], "pieces": [{"line": ["5/2", 3]}, {"line": [0, 6]}]}},
        {"agent": 1, "goal": 1, "path": {"start": [4, 3], "pieces": [{"line": [8, 3]}]}}]}
    i, p = _write(folder, "instance.json", inst), _write(folder, "plan.json", plan)
    assert main(["check", i, p, "-o", str(folder / "cert.json")]) == 1
    assert main(["report", str(folder), "--out", str(tmp_path / "rep")]) == 1
    figures = json.loads((tmp_path / "rep" / "report.json").read_text())["figures"]
    assert any(f["file"].startswith("violations-") for f in figures)
