"""`check` on timed plans as CCBS-like logs write them (issue 20.4, 20.7): printed precision is not a collision —
the exact verdict stays strict, `--snap[=TOL]` makes durations exact, `--tolerance TOL` is a labelled verdict, every
violation carries its depth in r; and `--batch` / `--junit-xml` take such pairs.  Ground truth by construction
(distances along one line are differences of rationals)."""

import json
import xml.etree.ElementTree as ET
from fractions import Fraction

import pytest

from amapf_verify.cli import main

R = "1/2"  # grid agents of CCBS's default size: adjacent cell centres are exactly 2r apart
ROUNDED = "0.99999999999999911"  # a length-1 section's duration as a 17-digit log prints it


def follow(duration):
    """Agent 0 leaves (1, 0) for (2, 0) on t ∈ [0, 1]; agent 1 follows from (0, 0) into (1, 0), exactly 2r behind,
    in ``duration`` (then waits there until t = 2).  Labeled, as CCBS's agents are."""
    inst = {"radius": R, "starts": [[1, 0], [0, 0]], "goals": [[2, 0], [1, 0]]}
    plan = {"radius": R, "kind": "timed", "agents": "labeled", "moves": [
        {"agent": 0, "goal": 0, "times": [0, 1], "path": {"start": [1, 0], "pieces": [{"line": [2, 0]}]}},
        {"agent": 1, "goal": 1, "times": [0, duration, 2],
         "path": {"start": [0, 0], "pieces": [{"line": [1, 0]}, {"wait": [1, 0]}]}}]}
    return inst, plan


def write_pair(folder, name, inst, plan):
    folder.mkdir(parents=True, exist_ok=True)
    (folder / f"{name}.json").write_text(json.dumps(inst))
    (folder / f"{name}.plan.json").write_text(json.dumps(plan))
    return str(folder / f"{name}.json"), str(folder / f"{name}.plan.json")


def run(tmp_path, capsys, duration, *flags):
    inst, plan = write_pair(tmp_path, "follow", *follow(duration))
    code = main(["check", inst, plan, "--json", *flags])
    return code, json.loads(capsys.readouterr().out)


def test_exact_touch_at_2r_certifies(tmp_path, capsys):
    code, out = run(tmp_path, capsys, 1)
    assert code == 0 and out["certified"] and out["min_agent_gap"]["distance"] == "1"
    # cost: arrival times 1 + 2 (agent 1 waits until t = 2); each agent alone needs 1 (labeled, speed 1)
    c = out["cost_bound"]
    assert c["cost"] == "3" and c["agents"] == "labeled" and 2 - 1e-15 <= c["lower_bound_float"] <= 2
    assert c["gap_float"] == pytest.approx(1, rel=1e-12)


def test_printed_duration_is_a_strict_violation_with_its_depth(tmp_path, capsys):
    code, out = run(tmp_path, capsys, ROUNDED)
    assert code == 1 and not out["certified"]
    by_check = {v["check"]: v for v in out["violations"]}
    assert set(by_check) == {"agent_gap", "speed"}
    # at t = 0.99999999999999911 agent 1 is at (1, 0) and agent 0 at (0.99999999999999911 + 1, 0): the distance
    # is exactly 0.99999999999999911, short of 2r = 1 by 8.9e-16 = 1.78e-15 r
    short = 1 - Fraction(ROUNDED)
    gap = by_check["agent_gap"]
    assert Fraction(gap["distance"]) == Fraction(ROUNDED)
    assert gap["depth_r"] == pytest.approx(float(short / Fraction(R)), rel=1e-12, abs=0)
    assert gap["time"] == [float(Fraction(ROUNDED))] * 2
    assert {gap["agent"], gap["other_agent"]} == {0, 1}
    centres = {0: [str(1 + Fraction(ROUNDED)), "0"], 1: ["1", "0"]}  # point: agent's centre; other_point: the other's
    assert [str(Fraction(x)) for x in gap["point"]["exact"]] == centres[gap["agent"]]
    assert [str(Fraction(x)) for x in gap["other_point"]["exact"]] == centres[gap["other_agent"]]
    assert by_check["speed"]["depth_r"] == pytest.approx(float(short / Fraction(R)), rel=1e-9, abs=0)


def test_snap_makes_durations_exact(tmp_path, capsys):
    code, out = run(tmp_path, capsys, ROUNDED, "--snap")
    assert code == 0 and out["certified"] and "1 duration(s)" in out["snap"]
    # a tolerance below the rounding snaps nothing: strict again
    code, out = run(tmp_path, capsys, ROUNDED, "--snap=1e-16")
    assert code == 1 and "duration" not in out.get("snap", "")


def test_snap_leaves_a_real_lag_alone(tmp_path, capsys):
    # a section 10⁻³ short of its length (2·10⁻³ r) is not printed precision (default TOL 10⁻⁶ r): kept, strict
    code, out = run(tmp_path, capsys, "0.999", "--snap")
    assert code == 1 and {v["check"] for v in out["violations"]} == {"agent_gap", "speed"}


def test_tolerance_is_a_labelled_verdict(tmp_path, capsys):
    code, out = run(tmp_path, capsys, ROUNDED, "--tolerance", "1e-9")
    assert code == 0 and out["certified"] is False
    assert out["verdict"] == "certified_within_tolerance" and out["tolerance"] == "1/1000000000"
    assert out["violations"]  # the exact violations are still all there
    code, out = run(tmp_path, capsys, "0.999", "--tolerance", "1e-9")  # 2·10⁻³ r deep: not within 10⁻⁹ r
    assert code == 1 and out["verdict"] == "not_certified"
    inst, plan = write_pair(tmp_path, "follow", *follow(ROUNDED))
    assert main(["check", inst, plan, "--tolerance", "1e-9"]) == 0
    text = capsys.readouterr().out
    assert "CERTIFIED WITHIN 1e-09·r (not exactly)" in text and "CERTIFIED (" not in text


@pytest.mark.parametrize("flag", [["--tolerance", "0"], ["--tolerance", "1"], ["--tolerance", "x"],
                                  ["--snap=-1"], ["--snap=2"]])
def test_bad_tolerances_exit_2(tmp_path, capsys, flag):
    inst, plan = write_pair(tmp_path, "follow", *follow(1))
    try:  # argparse rejects --tolerance's value; --snap's is read by model.snap (one line, exit 2 either way)
        code = main(["check", inst, plan, *flag])
    except SystemExit as exc:
        code = exc.code
    assert code == 2


def test_moving_overlap_of_1e9_r_is_caught_with_its_depth(tmp_path, capsys):
    # agent 1's section lasts 1 − 5·10⁻¹⁰ (r = 1/2): both move while they overlap; the closest instant is agent 1's
    # arrival, when they are 2r − 5·10⁻¹⁰ apart: 10⁻⁹ r short
    code, out = run(tmp_path, capsys, "0.9999999995")
    gap = next(v for v in out["violations"] if v["check"] == "agent_gap")
    assert code == 1 and gap["depth_r"] == pytest.approx(1e-9, rel=1e-9, abs=0)
    assert "1e-09 r" in gap["message"]


def test_batch_and_junit_take_timed_pairs(tmp_path, capsys):
    folder = tmp_path / "runs"
    write_pair(folder, "exact", *follow(1))
    write_pair(folder, "printed", *follow(ROUNDED))
    junit = tmp_path / "junit.xml"
    assert main(["check", "--batch", str(folder), "--junit-xml", str(junit)]) == 1
    lines = capsys.readouterr().out.splitlines()
    assert any(line.startswith("CERTIFIED  exact.plan.json") for line in lines)
    assert any(line.startswith("NOT CERTIFIED  printed.plan.json") for line in lines)
    cases = {c.get("name"): c for c in ET.parse(junit).getroot().iter("testcase")}
    assert cases["exact.plan.json"].find("failure") is None and cases["printed.plan.json"].find("failure") is not None
    assert main(["check", "--batch", str(folder), "--snap", "--junit-xml", str(junit)]) == 0
    capsys.readouterr()
    assert main(["check", "--batch", str(folder), "--tolerance", "1e-9", "--junit-xml", str(junit)]) == 0
    assert "CERTIFIED WITHIN" in capsys.readouterr().out
    out = ET.parse(junit).getroot()
    printed = next(c for c in out.iter("testcase") if c.get("name") == "printed.plan.json")
    assert printed.find("failure") is None and "not exactly" in printed.find("system-out").text
